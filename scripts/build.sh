#!/usr/bin/env bash
# Builds murk's Release tree (programs, tests, benchmarks) and, with --install
# PREFIX, installs the programs and example files there. Used by the test
# command, the quick start and the container image alike.
#   scripts/build.sh [BUILD_DIR] [--install PREFIX] [cmake options...]
set -euo pipefail
cd "$(dirname "$0")/.."

dir=build/release
prefix=""
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --install) prefix=$2; shift 2 ;;
    -D*) extra+=("$1"); shift ;;
    *) dir=$1; shift ;;
  esac
done
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "${extra[@]}" >/dev/null
cmake --build "$dir" -j "${MURK_JOBS:-2}"
if [ -n "$prefix" ]; then
  cmake --install "$dir" --prefix "$prefix" >/dev/null
  echo "build: installed into $prefix"
fi
