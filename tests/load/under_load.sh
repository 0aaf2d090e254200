#!/usr/bin/env bash
# Runs the test command as issue 20 asks: three times while both cores are kept
# busy by other work, and once confined to one core. Every run must pass; a
# test that fails here depends on the machine's speed.
#   tests/load/under_load.sh                 the whole test command (scripts/test.sh:
#                                            release suite, ASan unit tests, fuzzers)
#   tests/load/under_load.sh --release DIR   only the release suite of build DIR (quicker)
# Build the trees first (one plain scripts/test.sh run) so that the loaded runs
# time tests, not compiles; a run rebuilds whatever is out of date.
set -euo pipefail
cd "$(dirname "$0")/../.."
cores=$(nproc)
log_dir=$(mktemp -d)

if [[ ${1:-} == --release ]]; then
  build=${2:-build/release}
  loaded=(ctest --test-dir "$build" -j2 --timeout 900)
  one_core=(ctest --test-dir "$build" -j1 --timeout 900)
else
  loaded=(bash scripts/test.sh)
  one_core=(env MURK_JOBS=1 bash scripts/test.sh)
fi

busy() {
  # One spinning process per core, at the tests' priority.
  for _ in $(seq "$cores"); do (while :; do :; done) & done
}

run() {
  local name=$1; shift
  local start=$SECONDS
  if "$@" > "$log_dir/$name.log" 2>&1; then
    echo "$name: passed in $((SECONDS - start)) s:" \
      "$(grep -Eo '[0-9]+% tests passed, [0-9]+ tests failed out of [0-9]+' "$log_dir/$name.log" | tr '\n' ';')" \
      "$(grep -Eo '^Done [0-9]+ runs' "$log_dir/$name.log" | tr '\n' ';')"
  else
    echo "$name: FAILED after $((SECONDS - start)) s; log: $log_dir/$name.log"
    grep -E '\*\*\*Failed|\(Failed\)|ERROR: libFuzzer|SUMMARY:' "$log_dir/$name.log" || true
    return 1
  fi
}

status=0
for i in 1 2 3; do
  busy
  run "loaded_$i" "${loaded[@]}" || status=1
  kill $(jobs -p) 2>/dev/null || true
  wait 2>/dev/null || true
done
run one_core taskset -c 0 "${one_core[@]}" || status=1
echo "logs: $log_dir"
exit $status
