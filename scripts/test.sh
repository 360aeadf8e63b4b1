#!/usr/bin/env bash
# The README's test command and exactly what CI runs (.ci/run):
# install the Debian packages, build Release and run the whole ctest suite, then build with
# AddressSanitizer + UndefinedBehaviorSanitizer and run the suite again, then build the
# libFuzzer targets with clang-14 (build/fuzz) and run each for 20 s (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

jobs=${TRAJLAB_JOBS:-2}
for kind in release asan; do
  echo "=== trajlab: $kind build ==="
  bash scripts/build.sh "$kind"
  echo "=== trajlab: $kind tests ==="
  # UBSan aborts on its first finding so a report cannot scroll by unnoticed.
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "build/$kind" --output-on-failure -j "$jobs" --timeout 600
done
echo "=== trajlab: fuzz targets, 20 s each ==="
bash scripts/fuzz.sh 20
