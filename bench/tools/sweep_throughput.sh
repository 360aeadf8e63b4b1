#!/usr/bin/env bash
# Sweep throughput in runs/s (docs/cluster.md): one suite (default the 500-run
# configs/suites/throughput_500.yaml) with --jobs 1, --jobs 2, and --mpi under
# mpirun -np 1 and -np 2 (one job per rank), on loopback; then rank 0's rows/s with stub
# workers (bench/mpi_feed_benchmark) fed with the rows of the -np 2 sweep.
#   bench/tools/sweep_throughput.sh [BUILD_DIR] [SUITE]
# Wall time is the whole command (process and MPI start, maps, report included).
# Then, with --map-size 2000, Prepare per rank against a broadcast of the prepared map.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release}
suite=${2:-configs/suites/throughput_500.yaml}
trajlab="$build/bench/trajlab"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi=(mpirun --allow-run-as-root --oversubscribe --bind-to none --mca btl self,vader
     --mca btl_vader_single_copy_mechanism none --mca oob_tcp_if_include lo)

# Runs "$@", prints "<label>: <runs> runs in <s> s = <runs/s> runs/s".
measure() {
  local label=$1 out=$2
  shift 2
  local start end
  start=$(date +%s.%N)
  "$@" > "$work/$label.log" 2>&1
  end=$(date +%s.%N)
  local runs
  runs=$(wc -l < "$out/runs.jsonl")
  awk -v l="$label" -v r="$runs" -v a="$start" -v b="$end" \
      'BEGIN { printf "%-12s %4d runs in %6.2f s = %6.1f runs/s\n", l, r, b - a, r / (b - a) }'
}

echo "load before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
# Interleaved repetitions (REPEATS, default 3), so that a change of load hits all four alike.
for rep in $(seq "${REPEATS:-3}"); do
  rm -rf "$work"/j1 "$work"/j2 "$work"/m1 "$work"/m2
  measure jobs1 "$work/j1" "$trajlab" bench "$suite" --out "$work/j1" --jobs 1 --no-progress
  measure jobs2 "$work/j2" "$trajlab" bench "$suite" --out "$work/j2" --jobs 2 --no-progress
  measure mpi_np1 "$work/m1" "${mpi[@]}" -np 1 "$trajlab" bench "$suite" --out "$work/m1" --mpi --jobs 1 --no-progress
  measure mpi_np2 "$work/m2" "${mpi[@]}" -np 2 "$trajlab" bench "$suite" --out "$work/m2" --mpi --jobs 1 --no-progress
  grep -h "rows by rank" "$work/mpi_np2.log" || true
  echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
done
if [ -x "$build/bench/mpi_feed_benchmark" ]; then
  for np in 2 3; do
    "${mpi[@]}" -np "$np" "$build/bench/mpi_feed_benchmark" --rows-from "$work/m2/runs.jsonl" \
        --rows 20000 --jobs 8
  done
  "${mpi[@]}" -np 2 "$build/bench/mpi_feed_benchmark" --map-size 2000
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
