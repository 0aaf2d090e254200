#!/usr/bin/env bash
# End to end (issue 8): the README's first command's flow on a small scene,
# with the already built tree: server up, solve, stream, track, report. Checks
# that the printed detection rate is a number and that the report files exist
# and parse.
#   tests/e2e/quickstart_test.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
port=$((30000 + $$ % 20000))
bash "$root/scripts/quickstart.sh" --no-install --no-build --build-dir "$build" --port "$port" \
  --campaign "$root/tests/data/e2e_campaign.yaml" -o "$out" | tee "$out/stdout.txt"
grep -Eq '^detection rate: (0|1)\.[0-9]{3} \(' "$out/stdout.txt" || { echo "no detection rate printed"; exit 1; }
/usr/bin/python3 - "$out/report" <<'PY'
import csv, json, os, sys
report = sys.argv[1]
summary = json.load(open(os.path.join(report, "summary.json")))
rows = list(csv.DictReader(open(os.path.join(report, "sequences.csv"))))
assert len(rows) == 1, rows
md = open(os.path.join(report, "summary.md")).read()
assert "detection" in md.lower()
for f in ("plots/detection_vs_water.png", "plots/detection_vs_altitude.png"):
    with open(os.path.join(report, f), "rb") as fh:
        assert fh.read(8) == b"\x89PNG\r\n\x1a\n", f
frames = sorted(os.listdir(os.path.join(report, "frames", os.listdir(os.path.join(report, "frames"))[0])))
assert any(n.startswith("frame_") for n in frames) and any(n.startswith("truth_") for n in frames)
print("e2e: report parses;", len(frames), "frame files")
PY
