#!/usr/bin/env bash
# Builds the fuzz targets (clang, libFuzzer + ASan + UBSan, tree build/fuzz) and
# runs each for a fixed seed and number of inputs, so a run is bounded and
# repeatable. The test command runs 30 000 inputs per target; the depth run of
# issue 20 is  MURK_FUZZ_RUNS=1000000 bash scripts/fuzz.sh.
#   request_fuzzer  the server's request conversion (corpus tests/data/fuzz/request)
#   scene_fuzzer    the scene and render YAML readers and the scene archive
#                   (corpus tests/data/fuzz/scene, dictionary tests/data/fuzz/scene.dict)
# A crash leaves its input in build/fuzz/crash-*; keep it as a regression seed
# in the target's corpus folder once fixed.
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=${MURK_JOBS:-2}
runs=${MURK_FUZZ_RUNS:-30000}
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

CXX=clang++-14 cmake -S . -B build/fuzz "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DMURK_FUZZ=ON \
  -DMURK_BUILD_TESTS=OFF -DMURK_BUILD_BENCH=OFF -DMURK_BUILD_CLIENT=OFF >/dev/null
cmake --build build/fuzz -j "$jobs" --target request_fuzzer scene_fuzzer

# Undefined behaviour stops a run as a crash does.
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

fuzz() {  # fuzz TARGET CORPUS [libFuzzer flags]
  local target=$1 seeds=$2; shift 2
  local corpus
  corpus=$(mktemp -d)
  cp "$seeds"/* "$corpus"/
  echo "== $target: $runs inputs"
  # The log's last lines carry libFuzzer's totals, or the crash and its input.
  "$target" -seed=1 -runs="$runs" -max_len=4096 -timeout=10 -artifact_prefix=build/fuzz/ \
    -print_final_stats=1 "$@" "$corpus" >"$corpus.log" 2>&1 || { tail -n 60 "$corpus.log"; exit 1; }
  grep -E '^(#[0-9]+ *DONE|Done|stat::number_of_executed_units|stat::peak_rss_mb)' "$corpus.log" || tail -n 5 "$corpus.log"
  rm -rf "$corpus" "$corpus.log"
}

fuzz build/fuzz/server/request_fuzzer tests/data/fuzz/request
fuzz build/fuzz/core/scene/scene_fuzzer tests/data/fuzz/scene -dict=tests/data/fuzz/scene.dict
