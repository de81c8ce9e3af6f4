#!/usr/bin/env bash
# The README's second command (and what CI runs): installs the dependencies,
# builds with warnings as errors and runs every test, then builds the suite
# with AddressSanitizer + UndefinedBehaviorSanitizer and runs it again.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs="$(nproc)"

echo "== Release build (warnings are errors)"
bash scripts/build.sh build -DCMAKE_BUILD_TYPE=Release -DCELFX_WERROR=ON
ctest --test-dir build --output-on-failure -j "$jobs"

echo "== ASan + UBSan build"
bash scripts/build.sh build-sanitize -DCMAKE_BUILD_TYPE=Sanitize -DCELFX_WERROR=ON
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" \
LSAN_OPTIONS="suppressions=$(pwd)/tests/sanitizers/lsan.supp" \
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  ctest --test-dir build-sanitize --output-on-failure -j "$jobs"
