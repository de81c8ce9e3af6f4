#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz (README, Development):
#
#   scripts/fuzz.sh [TARGET|all] [SECONDS]     default: all, 60 s each
#
# Builds the clang tree build-fuzz (-DCELFX_FUZZ=ON: the targets and the
# libraries they link, with ASan + UBSan) when needed, then fuzzes each target
# for SECONDS, one after the other, on one core. The working corpus grows in
# build-fuzz/corpus/<target>/ (seeded from tests/fuzz/corpus/<target>/ and
# the kept regression inputs); a crash, leak, timeout or failed property is
# written to build-fuzz/findings/<target>/ and ends the run with status 1.
# Keep a finding as tests/fuzz/regress/<target>/<what-it-breaks> with the fix.
# FUZZ_JOBS=N builds with N jobs (default: all cores); extra libFuzzer flags
# can follow in FUZZ_FLAGS. Exits 77 when clang-14 or libFuzzer is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
# Every tests/fuzz/fuzz_<target>.cpp that defines LLVMFuzzerTestOneInput is a
# target (found, not listed; fuzz_support.cpp is not one).
targets=()
for f in $(grep -l '^extern "C" int LLVMFuzzerTestOneInput' tests/fuzz/fuzz_*.cpp); do
  t="${f##*/fuzz_}"
  targets+=("${t%.cpp}")
done
which="${1:-all}"
seconds="${2:-60}"
if [[ "$which" != all ]]; then
  found=0
  for t in "${targets[@]}"; do [[ "$t" == "$which" ]] && found=1; done
  if [[ $found == 0 ]]; then
    echo "fuzz.sh: unknown target '$which' (targets: ${targets[*]})" >&2
    exit 2
  fi
  targets=("$which")
fi

if ! command -v clang++-14 >/dev/null 2>&1 ||
   ! ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz.sh: clang-14 with libFuzzer (libclang-rt-14-dev) not found: fuzzing skipped" >&2
  exit 77
fi

launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
if [[ ! -f build-fuzz/build.ninja ]]; then
  cmake -S . -B build-fuzz -G Ninja -DCELFX_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DCELFX_WERROR=ON "${launcher[@]}" >/dev/null
fi
cmake --build build-fuzz -j "${FUZZ_JOBS:-$(nproc)}" >/dev/null

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export OCIO=

status=0
for t in "${targets[@]}"; do
  corpus="build-fuzz/corpus/$t"
  findings="build-fuzz/findings/$t"
  mkdir -p "$corpus" "$findings"
  # -malloc_limit_mb: one allocation over 2 GB is a finding (a size taken
  # from the input unchecked) before it is an out-of-memory kill.
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -print_final_stats=1
        -artifact_prefix="$findings/")
  [[ -f "tests/fuzz/$t.dict" ]] && args+=(-dict="tests/fuzz/$t.dict")
  asan="$ASAN_OPTIONS"
  if [[ "$t" == image_read || "$t" == svg_keys ]]; then
    # Inputs up to 64 KB (the seeds are a few KB). Leaks are reported with
    # full stacks: OpenImageIO, libpng, librsvg and GLib are built without
    # frame pointers, and lsan.supp can only match their frames in a full
    # stack.
    args+=(-max_len=65536)
    asan="$asan:fast_unwind_on_malloc=0"
  fi
  inputs=("$corpus" "tests/fuzz/corpus/$t")
  [[ -d "tests/fuzz/regress/$t" ]] && inputs+=("tests/fuzz/regress/$t")
  echo "== fuzz_$t for ${seconds}s"
  # shellcheck disable=SC2086
  if ! ASAN_OPTIONS="$asan" build-fuzz/bin/fuzz_"$t" "${args[@]}" ${FUZZ_FLAGS:-} "${inputs[@]}" \
       2>"build-fuzz/fuzz_$t.log"; then
    echo "fuzz_$t: FINDING (see build-fuzz/fuzz_$t.log and $findings/)" >&2
    tail -n 40 "build-fuzz/fuzz_$t.log" >&2
    status=1
  fi
  grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::average_exec_per_sec" \
    "build-fuzz/fuzz_$t.log" | tail -n 3 || true
done
exit $status
