#!/usr/bin/env bash
# A scenario mixing OMPL trials (worker processes) with thousands of
# coverage trials (threads) between them: while a worker holds a row, its
# thread runs the others, and the run must neither stall nor reorder:
# --jobs 1 and --jobs 2 finish and agree in every column but plan_time_ms.
set -u
sarbench="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
python3 - "$src" "$work/mixed.json" <<'PY'
import json, sys
src, out = sys.argv[1], sys.argv[2]
reach = json.load(open(f"{src}/scenarios/thesis_rrt.json"))["experiments"][0]
reach["planners"] = [p for p in reach["planners"] if p["name"] == "ompl_rrt_connect"]
reach["seeds"] = 3
cov = json.load(open(f"{src}/scenarios/coverage_sweep.json"))["experiments"][0]
cov["seeds"] = 4
json.dump({"format_version": 1, "name": "mixed", "seed": 3,
           "experiments": [reach, cov, dict(reach, name="again")]}, open(out, "w"))
PY
for j in 1 2; do
  timeout 120 "$sarbench" run "$work/mixed.json" --jobs "$j" -q --out "$work/o$j" >/dev/null 2>"$work/err" ||
    fail "--jobs $j exited $? (a stall ends in timeout's 124): $(cat "$work/err")"
done
python3 - "$work/o1/results.csv" "$work/o2/results.csv" <<'PY' || exit 1
import csv, sys
a, b = (list(csv.reader(open(p, newline=""))) for p in sys.argv[1:])
t = a[0].index("plan_time_ms")
strip = lambda rows: [r[:t] + r[t + 1:] for r in rows]
assert strip(a) == strip(b), "--jobs 1 and --jobs 2 differ"
assert [int(r[1]) for r in a[1:]] == list(range(len(a) - 1)), "rows out of trial order"
print(f"{len(a) - 1} rows, OMPL trials before and after the coverage sweep, --jobs 1 == --jobs 2")
PY
echo "1 passed, 0 failed"
