#!/bin/bash
# Optimising reach runs end to end (tests/data/anytime.json: rrt_star and
# OMPL's RRT* and Informed RRT* with an objective, thesis and urban worlds,
# bound by iterations): a progress CSV for every trial, the same results and
# curves with --jobs 1 and --jobs 2 (every column but the clock's, every
# progress column but time_s), every saved path exactly clear of the
# obstacles (tests/reach/check_reach_paths_exact.py), the OMPL log loaded by
# Debian's ompl_benchmark_statistics with its progress table filled, the
# cost-at columns in the report and the progress plot drawn.
# Usage: anytime.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
scenario="$src/tests/data/anytime.json"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$sarbench" run "$scenario" --out "$tmp/a" --jobs 1 --save-paths -q >/dev/null 2>"$tmp/a.err" || { cat "$tmp/a.err"; fail "run --jobs 1"; }
"$sarbench" run "$scenario" --out "$tmp/b" --jobs 2 --save-paths -q >/dev/null 2>"$tmp/b.err" || { cat "$tmp/b.err"; fail "run --jobs 2"; }

# Every trial optimised and wrote its curve.
/usr/bin/python3 - "$tmp/a" "$tmp/b" <<'PY' || exit 1
import csv, pathlib, sys
a, b = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
clock = {"plan_time_ms", "cost_at10", "cost_at50", "cost_at100"}
def rows(d):
    return list(csv.DictReader(open(d / "results.csv", newline="")))
ra, rb = rows(a), rows(b)
if len(ra) != len(rb) or not ra:
    sys.exit(f"FAIL: {len(ra)} and {len(rb)} rows")
for x, y in zip(ra, rb):
    for k in x:
        if k not in clock and x[k] != y[k]:
            sys.exit(f"FAIL: trial {x['trial']} column {k}: {x[k]} (--jobs 1) vs {y[k]} (--jobs 2)")
    if x["objective"] == "":
        sys.exit(f"FAIL: trial {x['trial']}: no objective column")
    for d in (a, b):
        p = d / "progress" / f"{x['trial']}.csv"
        if not p.exists():
            sys.exit(f"FAIL: {p} missing")
    ca = list(csv.reader(open(a / "progress" / f"{x['trial']}.csv")))
    cb = list(csv.reader(open(b / "progress" / f"{x['trial']}.csv")))
    if [r[1:] for r in ca] != [r[1:] for r in cb]:
        sys.exit(f"FAIL: trial {x['trial']}: progress differs between --jobs 1 and --jobs 2")
    if len(ca) < 3:
        sys.exit(f"FAIL: trial {x['trial']}: {len(ca) - 1} progress samples")
print(f"{len(ra)} trials: results and progress curves identical at --jobs 1 and 2")
PY
/usr/bin/python3 "$src/tests/reach/check_reach_paths_exact.py" "$scenario" "$tmp/a" --all-ok

# OMPL's own reader: the log's progress block fills its progress table.
"$sarbench" export ompl "$tmp/a" --out "$tmp/anytime.log" >/dev/null
[ -f "$tmp/anytime-thesis.log" ] && [ -f "$tmp/anytime-urban.log" ] || fail "export ompl wrote $(ls "$tmp")"
/usr/bin/python3 /usr/bin/ompl_benchmark_statistics "$tmp/anytime-thesis.log" "$tmp/anytime-urban.log" -d "$tmp/ompl.db" >"$tmp/stats.out" 2>&1 ||
  { cat "$tmp/stats.out"; fail "ompl_benchmark_statistics"; }
if grep -q "Ignoring duplicate" "$tmp/stats.out"; then fail "duplicate progress samples: $(head -3 "$tmp/stats.out")"; fi
/usr/bin/python3 - "$tmp/ompl.db" "$tmp/a/results.csv" <<'PY' || exit 1
import csv, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
trials = sum(1 for _ in csv.DictReader(open(sys.argv[2])))
runs = db.execute("SELECT count(*) FROM runs").fetchone()[0]
with_progress = db.execute("SELECT count(DISTINCT runid) FROM progress").fetchone()[0]
samples = db.execute("SELECT count(*) FROM progress WHERE best_cost IS NOT NULL AND best_length IS NOT NULL").fetchone()[0]
cols = [c[1] for c in db.execute("PRAGMA table_info(progress)")]
for want in ("time", "best_cost", "best_length", "best_flight_time", "iterations", "graph_states", "collision_checks"):
    if want not in cols:
        sys.exit(f"FAIL: progress table lacks {want}: {cols}")
if runs != trials or with_progress != trials or samples == 0:
    sys.exit(f"FAIL: {runs} runs, {with_progress} with progress, {samples} samples with a cost ({trials} trials)")
print(f"ompl_benchmark_statistics: {runs} runs, each with progress, {samples} samples with a cost")
PY

"$sarbench" report "$tmp/a" --metrics cost_at10,cost_at50,cost_at100,first_path_length_m,best_path_length_m >"$tmp/report.md"
grep -q "| cost at50 |" "$tmp/report.md" || fail "report lacks cost_at50: $(head "$tmp/report.md")"
"$sarbench" plot progress "$tmp/a" --out "$tmp/progress.svg"
grep -q "Best path length against planning time" "$tmp/progress.svg" || fail "progress plot"
[ "$(grep -c '<polyline' "$tmp/progress.svg")" -ge 10 ] || fail "progress plot has too few curves"
echo "1 passed, 0 failed"
