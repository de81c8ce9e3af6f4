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

# Natron is the bar (tests/README.md): where the headless Natron of
# ../shared/hosts/natron is present, it must start and render, or the natron.*
# tests would not test it. Check once, on a trivial Read -> Write graph of an
# 8x8 EXR (~10 s), and stop with Natron's own message if it cannot. Where it
# is absent (a user's clone), say so once; those tests then report skipped.
natron_dir="${CELFX_NATRON_DIR:-../shared/hosts/natron}"
if [[ -e "$natron_dir" ]]; then
  echo "== Natron preflight ($natron_dir): a Read -> Write of an 8x8 EXR"
  natron_tmp="$(mktemp -d)"
  oiiotool --pattern constant:color=0.25,0.5,0.75,1 8x8 4 -d float -o "$natron_tmp/in.exr"
  natron_rc=0
  "$natron_dir/natron-render" "$natron_tmp/in.exr" "$natron_tmp/out.exr" || natron_rc=$?
  # Its teardown race (an abort after "Rendering finished", see run_natron in
  # tests/golden/run_golden.py) leaves a complete file: the pixels decide.
  if ! oiiotool "$natron_tmp/out.exr" --pattern constant:color=0.25,0.5,0.75,1 8x8 4 --diff >/dev/null 2>&1; then
    rm -rf "$natron_tmp"
    echo "test.sh: FAIL: $natron_dir is present but its natron-render (exit $natron_rc) did not render" \
         "a Read -> Write graph of an 8x8 EXR (its message is above; install-runtime.sh beside it" \
         "installs what it links to)" >&2
    exit 1
  fi
  rm -rf "$natron_tmp"
  (( natron_rc == 0 )) || echo "note: natron-render exited $natron_rc after writing the whole frame (its teardown race)"
  echo "Natron renders"
else
  echo "== Natron: $natron_dir absent; the natron.* tests will report skipped"
fi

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
