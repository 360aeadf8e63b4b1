#!/usr/bin/env bash
# The installed trajlab as another project sees it (ctest installed_example):
#   scripts/check_installed_example.sh BUILD_DIR EXAMPLE_DIR
# installs BUILD_DIR into a temporary prefix, copies EXAMPLE_DIR out of the source tree,
# configures and builds it against the prefix only, runs it, and imports the installed
# Python package with Debian's python3.
set -euo pipefail
build_dir=$1
example_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cp -r "$example_dir" "$work/src"
generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
cmake -S "$work/src" -B "$work/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
mkdir "$work/run"
(cd "$work/run" && "$work/build/custom_backend")
PYTHONPATH="$work/prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
  'import trajlab; print("installed trajlab imported from", trajlab.__path__[0])'
