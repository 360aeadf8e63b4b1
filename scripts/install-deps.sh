#!/usr/bin/env bash
# Installs every Debian package trajlab needs to build, test and plot, and the dashboard's
# chart library (npm, a locked version). Idempotent: what is already installed is skipped.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libnlopt-cxx-dev libnlopt-dev coinor-libipopt-dev libsuitesparse-dev
  libceres-dev libbenchmark-dev libgtest-dev libgmock-dev googletest libyaml-cpp-dev
  nlohmann-json3-dev libcli11-dev
  libopenmpi-dev openmpi-bin
  clang-14 libclang-rt-14-dev
  python3-matplotlib python3-numpy
  # The dashboard's browser tests (tests/bench/dashboard_browser_test.py, /usr/bin/python3).
  chromium chromium-driver python3-selenium
  python3-dev pybind11-dev python3-pybind11 python3-scipy python3-pandas python3-pytest
)
# npm installs the dashboard's chart library (below); a machine with a node.js of its own
# (which ships npm) keeps it, a brand-new one gets Debian's.
command -v npm >/dev/null 2>&1 || packages+=(nodejs npm)

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
else
  echo "install-deps: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${packages[@]}"
fi

# The chart library that `trajlab report --html` inlines into its pages: Plotly's cartesian
# bundle from npm at the version locked in scripts/dashboard-js/package-lock.json, installed
# outside the sources (bench/CMakeLists.txt's TRAJLAB_PLOTLY_JS points there). Skipped when
# that lock file is already installed.
js_src="$(cd "$(dirname "$0")" && pwd)/dashboard-js"
js_dir=/usr/local/share/trajlab/dashboard-js
js_file=$js_dir/node_modules/plotly.js-cartesian-dist-min/plotly-cartesian.min.js
if [ -f "$js_file" ] && cmp -s "$js_src/package-lock.json" "$js_dir/package-lock.json"; then
  echo "install-deps: dashboard chart library already installed"
else
  echo "install-deps: installing the dashboard chart library into $js_dir"
  "${sudo_cmd[@]}" mkdir -p "$js_dir"
  "${sudo_cmd[@]}" cp "$js_src/package.json" "$js_src/package-lock.json" "$js_dir/"
  (cd "$js_dir" && "${sudo_cmd[@]}" npm ci --ignore-scripts --no-audit --no-fund)
fi
