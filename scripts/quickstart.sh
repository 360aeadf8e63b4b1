#!/usr/bin/env bash
# The README's first command: install the Debian packages, build trajlab (Release), and run
# the main job on the bundled default: `trajlab reproduce paper`.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
bash scripts/build.sh release
# The main job: reproduce the paper's figures and claims on the bundled stand-in homes
# (configs/paper/, docs/reproduction.md); data, figures and claims go to build/reproduction.
./build/release/bench/trajlab reproduce paper --out build/reproduction "$@"
