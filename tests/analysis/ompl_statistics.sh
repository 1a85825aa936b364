#!/bin/bash
# sarbench export ompl -> ompl_benchmark_statistics -> SQLite: the database
# holds one planner configuration per planner of the CSV and one run per row.
# Usage: ompl_statistics.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
. "$src/tests/analysis/need_tool.sh"
need_tool ompl_benchmark_statistics ompl-demos python3
need_tool sqlite3 sqlite3
need_tool python3 python3

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sarbench" run "$src/scenarios/thesis_rrt.json" --out "$tmp/rrt" --force >/dev/null 2>&1
"$sarbench" export ompl "$tmp/rrt" --out "$tmp/rrt.log" 2>"$tmp/export.err"
grep -q "OMPL benchmark log $tmp/rrt.log" "$tmp/export.err"
(cd "$tmp" && ompl_benchmark_statistics rrt.log -d db.sqlite >/dev/null)

# Expected counts from the CSV itself.
read -r planners runs solved < <(/usr/bin/python3 - "$tmp/rrt/results.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
print(len({(r["algorithm"], r["params"]) for r in rows}), len(rows), sum(r["status"] == "ok" for r in rows))
PY
)
db="$tmp/db.sqlite"
got_planners=$(sqlite3 "$db" "select count(*) from plannerConfigs")
got_runs=$(sqlite3 "$db" "select count(*) from runs")
got_solved=$(sqlite3 "$db" "select count(*) from runs where solved = 1")
got_exact=$(sqlite3 "$db" "select count(*) from runs r join enums e on e.name = 'status' and e.value = r.status where e.description = 'Exact solution'")
got_experiments=$(sqlite3 "$db" "select count(*) from experiments")
got_names=$(sqlite3 "$db" "select count(distinct name) from plannerConfigs where name like 'geometric_%'")
per_planner=$(sqlite3 "$db" "select min(c) || ' ' || max(c) from (select count(*) c from runs group by plannerid)")
fail=0
check() { if [ "$2" != "$3" ]; then echo "FAIL: $1: got $2, expected $3"; fail=1; else echo "ok: $1 = $2"; fi; }
check "planner configurations" "$got_planners" "$planners"
check "distinct geometric_ planner names" "$got_names" "$planners"
check "runs" "$got_runs" "$runs"
check "solved runs" "$got_solved" "$solved"
check "runs with status Exact solution" "$got_exact" "$solved"
check "experiments" "$got_experiments" 1
check "runs per planner (min max)" "$per_planner" "$((runs / planners)) $((runs / planners))"
# Times are seconds: the sum matches plan_time_ms / 1000 from the CSV.
/usr/bin/python3 - "$tmp/rrt/results.csv" "$(sqlite3 "$db" "select sum(time) from runs")" <<'PY' || fail=1
import csv, sys
expected = sum(float(r["plan_time_ms"]) for r in csv.DictReader(open(sys.argv[1], newline=""))) / 1000
got = float(sys.argv[2])
assert abs(got - expected) <= 1e-9 * max(1, expected), (got, expected)
print("ok: total time", got, "s")
PY
exit $fail
