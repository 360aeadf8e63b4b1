#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang-14 in their own tree, build/fuzz
# (ASan + UBSan + libFuzzer instrumentation; never the release tree), and runs each one.
#   scripts/fuzz.sh [SECONDS]   (default 20: what CI runs, via scripts/test.sh)
# Each target starts from its committed seed corpus, tests/fuzz/corpus/<target>/, and adds
# what it finds to build/fuzz/corpus/<target>/ (not committed). A crash, a sanitizer report,
# a leak, a timeout (> 10 s per input) or an input above 2 GB RSS stops the target, leaves
# the input in build/fuzz/findings/ and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-20}
targets=(fuzz_pgm fuzz_ros_yaml fuzz_movingai_map fuzz_movingai_scen fuzz_qps fuzz_qp_json
         fuzz_pipeline_config fuzz_suite)

generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
cmake -S . -B build/fuzz "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DTRAJLAB_FUZZ=ON \
  -DTRAJLAB_BUILD_TESTS=OFF -DTRAJLAB_BUILD_BENCHMARKS=OFF -DTRAJLAB_MPI=OFF -DTRAJLAB_PYTHON=OFF
cmake --build build/fuzz -j "${TRAJLAB_JOBS:-2}" --target "${targets[@]}"

mkdir -p build/fuzz/findings
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
for target in "${targets[@]}"; do
  mkdir -p "build/fuzz/corpus/$target"
  echo "=== $target: ${seconds} s ==="
  if ! "build/fuzz/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 \
        -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
        -artifact_prefix="build/fuzz/findings/$target-" \
        "build/fuzz/corpus/$target" "tests/fuzz/corpus/$target" 2>"build/fuzz/$target.log"; then
    tail -n 40 "build/fuzz/$target.log"
    failed=1
  fi
  grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "build/fuzz/$target.log" | tail -n 2 || true
done
exit "$failed"
