#!/usr/bin/env bash
# The README's second command (and what CI runs): installs the dependencies,
# builds with warnings as errors and runs every test, then builds the suite
# with AddressSanitizer + UndefinedBehaviorSanitizer and runs it again, then
# builds the fuzz targets with clang's libFuzzer and runs each a few seconds
# (tests/fuzz; both builds above already ran every seed and kept crash input
# through the targets as the fuzz_regress.* tests).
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

echo "== Fuzz targets (clang-14 + libFuzzer, ASan + UBSan): 5 s each"
fuzz_status=0
bash scripts/fuzz.sh all 5 || fuzz_status=$?
if [[ $fuzz_status == 77 ]]; then
  echo "(fuzzing skipped: clang-14 / libFuzzer not installed)"
elif [[ $fuzz_status != 0 ]]; then
  exit "$fuzz_status"
else
  ctest --test-dir build-fuzz --output-on-failure -j "$jobs"
fi
