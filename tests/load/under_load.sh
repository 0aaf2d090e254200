#!/usr/bin/env bash
# Runs the release test suite as issue 20 asks: three times while both cores
# are kept busy by other work, and once confined to one core. Every run must
# pass; a test that fails here depends on the machine's speed.
#   tests/load/under_load.sh [BUILD_DIR]    (default build/release)
set -euo pipefail
build=${1:-build/release}
cores=$(nproc)
log_dir=$(mktemp -d)

busy() {
  # One spinning process per core, niced to the same priority as the tests.
  for _ in $(seq "$cores"); do (while :; do :; done) & done
}

run() {
  local name=$1; shift
  if "$@" > "$log_dir/$name.log" 2>&1; then
    echo "$name: passed ($(grep -Eo '[0-9]+ tests passed|tests passed, [0-9]+ tests failed out of [0-9]+' "$log_dir/$name.log" | tail -1))"
  else
    echo "$name: FAILED; log: $log_dir/$name.log"
    grep -E '\*\*\*Failed|\(Failed\)' "$log_dir/$name.log" || true
    return 1
  fi
}

status=0
for i in 1 2 3; do
  busy
  run "loaded_$i" ctest --test-dir "$build" -j2 --timeout 900 || status=1
  kill $(jobs -p) 2>/dev/null || true
  wait 2>/dev/null || true
done
run one_core taskset -c 0 ctest --test-dir "$build" -j1 --timeout 900 || status=1
exit $status
