#!/usr/bin/env bash
# The test command (README): install dependencies, build a Release tree and an
# ASan+UBSan tree, and run the whole test suite in both.
#   scripts/test.sh            full default suite (< 30 min on 2 cores)
#   MURK_LONG_TESTS=1 scripts/test.sh   also the long suites
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh
bash scripts/install-runtime-deps.sh

jobs=${MURK_JOBS:-2}
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

build() {  # build DIR TYPE [extra cmake args]
  local dir=$1 type=$2; shift 2
  cmake -S . -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE="$type" "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
}

MURK_JOBS=$jobs bash scripts/build.sh build/release
ctest --test-dir build/release --output-on-failure -j "$jobs"

# -O1 with line tables only: sanitizer reports keep file and line, the build stays quick.
build build/asan RelWithDebInfo -DMURK_SANITIZE=ON -DMURK_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j "$jobs" -L unit

# The fuzz targets (request conversion; scene readers with the scene keys as a
# dictionary), each for 30 000 seeded inputs.
MURK_JOBS=$jobs bash scripts/fuzz.sh
