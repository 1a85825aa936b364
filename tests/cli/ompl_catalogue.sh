#!/bin/bash
# The OMPL planner catalogue through the CLI: tests/data/ompl_catalogue.json
# (each planner beyond RRT, RRT-Connect, RRT* and Informed RRT*, thesis world,
# 50 seeds) runs with every trial solved and every saved path exactly clear
# of the obstacles (tests/reach/check_reach_paths_exact.py, no FCL); the
# checker rejects a path pushed into the sphere; the OMPL log export names
# every planner geometric_<name>, and ompl_benchmark_statistics loads it.
# Usage: ompl_catalogue.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
scenario="$src/tests/data/ompl_catalogue.json"
check="$src/tests/reach/check_reach_paths_exact.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

"$sarbench" run "$scenario" --out "$tmp/run" --save-paths --force >/dev/null 2>"$tmp/run.err" || {
  cat "$tmp/run.err"; exit 1; }
/usr/bin/python3 "$check" "$scenario" "$tmp/run" --all-ok || fail=1

# The checker can fail: the first trial's second waypoint moved to the
# sphere's centre (50, 50, 30).
cp -r "$tmp/run" "$tmp/bad"
/usr/bin/python3 - "$tmp/bad/paths/0.csv" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
lines[2] = "50,50,30"
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
if /usr/bin/python3 "$check" "$scenario" "$tmp/bad" --all-ok >"$tmp/bad.out"; then
  echo "FAIL: the exact check accepted a path through the sphere"; fail=1
fi
grep -q "passes 0.000000 m from an obstacle" "$tmp/bad.out" || { echo "FAIL: no clearance failure reported"; cat "$tmp/bad.out"; fail=1; }

"$sarbench" export ompl "$tmp/run" --out "$tmp/run.log" 2>/dev/null
planners=$(/usr/bin/python3 -c "import json,sys; print(' '.join(p['name'] for p in json.load(open(sys.argv[1]))['experiments'][0]['planners']))" "$scenario")
for p in $planners; do
  grep -qx "geometric_$p" "$tmp/run.log" || { echo "FAIL: OMPL log lacks geometric_$p"; fail=1; }
done
# Planner Arena's loader, where Debian's OMPL tools are installed: one
# configuration per planner, 50 runs each.
if command -v ompl_benchmark_statistics >/dev/null && command -v sqlite3 >/dev/null; then
  (cd "$tmp" && ompl_benchmark_statistics run.log -d db.sqlite >/dev/null 2>&1)
  n=$(echo $planners | wc -w)
  got=$(sqlite3 "$tmp/db.sqlite" "select count(*) || ' ' || min(c) || ' ' || max(c) from (select count(*) c from runs r join plannerConfigs p on r.plannerid = p.id group by p.name)")
  [ "$got" = "$n 50 50" ] || { echo "FAIL: ompl_benchmark_statistics database: $got (planners, least and most runs), expected $n 50 50"; fail=1; }
fi
[ "$fail" = 0 ] && echo "ok: $(echo $planners | wc -w) planners x 50 seeds solved, paths exactly clear, OMPL log names them"
exit $fail
