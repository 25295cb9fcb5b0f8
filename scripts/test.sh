#!/usr/bin/env bash
# Sets up and builds poplar (warnings are errors) and runs the whole test suite with ctest; then the robustness
# stages (docs/robustness.md): the suite again under AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/
# (without the benchmarks), and every libFuzzer target for a bounded time in build-fuzz/. Any test failure,
# sanitizer report, fuzzer crash, leak, timeout or out-of-memory fails the script.
#
# Usage: scripts/test.sh [--quick]
#   --quick, or POPLAR_QUICK=1: only the Release build and its ctest (for local runs; CI runs everything).
#   POPLAR_FUZZ_SECONDS=N: fuzzing time per target (default 45).
set -euo pipefail
cd "$(dirname "$0")/.."

quick=${POPLAR_QUICK:-0}
for arg in "$@"; do
    case $arg in
        --quick) quick=1 ;;
        *)
            echo "usage: scripts/test.sh [--quick]" >&2
            exit 2
            ;;
    esac
done
fuzz_seconds=${POPLAR_FUZZ_SECONDS:-45}
jobs=$(nproc)
started=$SECONDS
stage() { echo; echo "=== test.sh [$((SECONDS - started)) s]: $*"; }

stage "Release build and ctest (build/)"
scripts/setup.sh -DPOPLAR_WERROR=ON
ctest --test-dir build --output-on-failure -j"$jobs"
if [ "$quick" = 1 ]; then
    stage "done (quick: sanitizer and fuzz stages skipped)"
    exit 0
fi

stage "sanitizer build (ASan + UBSan) and ctest (build-asan/)"
# -O1 -g1: quick to build, with line numbers in reports. Without MPI: Open MPI's runtime leaks by design (and from
# unloaded plugins that leak reports cannot name); the distributed code runs as one process.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DPOPLAR_SANITIZE=ON -DPOPLAR_BUILD_BENCH=OFF -DPOPLAR_WITH_MPI=OFF -DPOPLAR_WERROR=ON
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs"

stage "fuzz targets, ${fuzz_seconds} s each (build-fuzz/)"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DCMAKE_CXX_COMPILER=clang++ -DPOPLAR_FUZZ=ON -DPOPLAR_BUILD_TESTS=OFF -DPOPLAR_BUILD_BENCH=OFF \
    -DPOPLAR_WITH_MPI=OFF
cmake --build build-fuzz --target fuzz -j"$jobs"
# One fuzzer per core at a time. New inputs go to build-fuzz/corpus/<target> (the seeds in tests/fuzz/corpus stay
# untouched), crash inputs to build-fuzz/artifacts/<target>/; see docs/robustness.md for turning one into a
# regression test.
fuzz() {
    local target=$1
    mkdir -p "build-fuzz/corpus/$target" "build-fuzz/artifacts/$target"
    "build-fuzz/tests/fuzz/fuzz_$target" "build-fuzz/corpus/$target" "tests/fuzz/corpus/$target" \
        -dict="tests/fuzz/dict/$target.dict" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 \
        -artifact_prefix="build-fuzz/artifacts/$target/" -print_final_stats=1 >"build-fuzz/fuzz-$target.log" 2>&1
}
targets=(scenario pdfa guard prism policy policy_csv prefs_yaml prefltlf)
pids=()
for target in "${targets[@]}"; do
    fuzz "$target" &
    pids+=($!)
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 1; done
done
failed=0
for i in "${!targets[@]}"; do
    target=${targets[$i]}
    log="build-fuzz/fuzz-$target.log"
    if wait "${pids[$i]}"; then
        echo "fuzz_$target: $(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}') executions, no crash"
    else
        failed=1
        echo "fuzz_$target FAILED (log $log; inputs in build-fuzz/artifacts/$target/):"
        grep -E -A12 '^==[0-9]+==|ERROR: libFuzzer|runtime error' "$log" | head -40
    fi
done
[ "$failed" = 0 ]
stage "done"
