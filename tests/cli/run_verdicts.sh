#!/usr/bin/env bash
# What a run says about itself: a run with no ok trial exits 1 and says so;
# --dry-run is `plan`; values accepted but probably slips give one warning
# line naming the value and the likely slip: a speed above the profile's
# maximum (km/h typed as m/s), an altitude above the 120 m ceiling, a
# no-fly zone outside its region, an area far from a swapped origin, a
# mission far from its region; degrees in a metre polygon are named in the
# error; a battery too small for the climb says the altitude is the cause.
set -u
sarbench="$1"
data="$2"  # tests/data
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0

# 1. Every trial crashes (debug_fault, SIGSEGV in its worker): exit 1.
SARBENCH_DEBUG_PLANNERS=1 "$sarbench" run "$data/all_fail.json" --out "$work/all_fail" -q >/dev/null 2>"$work/err"
rc=$?
if [ "$rc" -ne 1 ] || ! grep -q "no trial ended ok" "$work/err" || [ ! -f "$work/all_fail/results.csv" ]; then
  echo "FAIL all-error run: exit $rc: $(cat "$work/err")"; fail=1
else echo "ok all-error run: exit 1: $(tail -1 "$work/err")"; fi

# 2. --dry-run prints the plan and runs nothing.
"$sarbench" plan "$data/full_disk.json" >"$work/plan" 2>&1
"$sarbench" run --dry-run "$data/full_disk.json" --out "$work/dry" >"$work/dry_out" 2>&1
rc=$?
if [ "$rc" -ne 0 ] || ! cmp -s "$work/plan" "$work/dry_out" || [ -e "$work/dry" ]; then
  echo "FAIL --dry-run: exit $rc: $(head -3 "$work/dry_out")"; fail=1
else echo "ok --dry-run: the plan, nothing run"; fi

# 3. 36 "m/s" (km/h meant) over the profile's 12 m/s: one warning line.
"$sarbench" plan "$data/full_disk.json" --set /experiments/0/speed_m_s=36 >/dev/null 2>"$work/err"
rc=$?
if [ "$rc" -ne 0 ] || [ "$(wc -l <"$work/err")" -ne 1 ] ||
   ! grep -q "/experiments/0/speed_m_s: speed_m_s 36 is above the vehicle's maximum 12 m/s.*km/h typed as m/s" "$work/err"; then
  echo "FAIL speed warning: exit $rc: $(cat "$work/err")"; fail=1
else echo "ok speed warning: $(cat "$work/err")"; fi
# ... and the CSV carries the speed flown beside the speed asked.
"$sarbench" run "$data/full_disk.json" --set /experiments/0/speed_m_s=36 --out "$work/fast" -q >/dev/null 2>&1
if ! python3 - "$work/fast/results.csv" <<'PY'
import csv, sys
r = next(x for x in csv.DictReader(open(sys.argv[1])) if x["kind"] == "coverage")
assert float(r["speed_m_s"]) == 36 and float(r["flown_speed_m_s"]) == 12, (r["speed_m_s"], r["flown_speed_m_s"])
PY
then echo "FAIL flown speed column"; fail=1; else echo "ok flown_speed_m_s 12 beside speed_m_s 36"; fi
"$sarbench" run "$data/full_disk.json" --set /experiments/0/speed_m_s=36 --out "$work/fastp" -q --save-paths >/dev/null 2>&1
"$sarbench" export mission "$work/fastp" --trial 0 --format plan --out "$work/fast.plan" >/dev/null 2>&1
if ! python3 - "$work/fast.plan" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
speeds = [it["params"][1] for it in d["mission"]["items"] if it["command"] == 178]
assert speeds == [12] and d["mission"]["cruiseSpeed"] == 12, (speeds, d["mission"]["cruiseSpeed"])
PY
then echo "FAIL exported speed"; fail=1; else echo "ok the exported mission's DO_CHANGE_SPEED is the 12 m/s flown"; fi
# expect NAME PATTERN FILE: one line of FILE matches PATTERN.
expect() {
  if grep -q -- "$2" "$3"; then echo "ok $1: $(grep -- "$2" "$3" | head -1)"
  else echo "FAIL $1: $(cat "$3")"; fail=1; fi
}
src="$(cd "$data/../.." && pwd)"
cat >"$work/slips.json" <<JSON
{"format_version": 1, "name": "slips", "seed": 1, "experiments": [
 {"name": "high", "kind": "coverage", "regions": [{"name": "f", "polygon": [[0,0],[300,0],[300,200],[0,200]],
   "no_fly": [[[500,500],[520,500],[520,520],[500,520]]]}],
  "sweep_width_m": 20, "altitude_m": 400, "speed_m_s": 8, "patterns": ["parallel_line"]}]}
JSON
"$sarbench" validate "$work/slips.json" >/dev/null 2>"$work/err"
expect "altitude warning" "/experiments/0/altitude_m: altitude_m 400 is above 120 m" "$work/err"
expect "zone outside" "/experiments/0/regions/0: no-fly zone 0 lies wholly outside region \"f\"" "$work/err"
"$sarbench" run "$work/slips.json" --out "$work/slips" -q --save-paths >/dev/null 2>&1
expect "climb named" "the climb to 400 m alone takes .* the altitude is the limit" "$work/slips/results.csv"
# A failed trial has no saved path: plot and export say why, not "run with --save-paths".
"$sarbench" plot coverage "$work/slips" --trial 0 --out "$work/x.svg" >/dev/null 2>"$work/err"
expect "plot of a failed trial" "trial 0 ended error (battery too small.*), so it has no saved path" "$work/err"
"$sarbench" export mission "$work/slips" --trial 0 --format plan --out "$work/x.plan" >/dev/null 2>"$work/err"
expect "export of a failed trial" "trial 0 ended error (battery too small.*), so it has no saved path" "$work/err"

"$sarbench" plan "$work/slips.json" --set '/experiments/0/regions/0/polygon=[[8.545,47.397],[8.549,47.397],[8.549,47.399],[8.545,47.399]]' \
  >/dev/null 2>"$work/err"
expect "degrees in metres" "look like degrees in a metre field" "$work/err"

cat >"$work/swapped.json" <<JSON
{"format_version": 1, "name": "swapped", "seed": 1, "origin": {"lat_deg": 8.53, "lon_deg": 47.26, "alt_m": 0},
 "experiments": [{"name": "e", "kind": "coverage", "regions": [{"name": "valley", "file": "$src/scenarios/areas/search_area_valley.geojson"}],
  "sweep_width_m": 20, "altitude_m": 50, "speed_m_s": 8, "patterns": ["parallel_line"]}]}
JSON
"$sarbench" validate "$work/swapped.json" >/dev/null 2>"$work/err"
expect "swapped origin" "latitude and longitude swapped" "$work/err"

cat >"$work/far.json" <<JSON
{"format_version": 1, "name": "far", "seed": 1, "origin": {"lat_deg": 47.633389756176875, "lon_deg": -122.09076300000001, "alt_m": 20},
 "experiments": [{"name": "m", "kind": "mission", "missions": ["$src/tests/data/qgc/SectionTest.plan"],
  "regions": [{"name": "elsewhere", "polygon": [[3000,3000],[3400,3000],[3400,3200],[3000,3200]]}],
  "sweep_width_m": 20, "altitude_m": 20, "speed_m_s": 5}]}
JSON
"$sarbench" validate "$work/far.json" >/dev/null 2>"$work/err"
expect "mission far" "km from region \"elsewhere\" at its nearest and covers none of it" "$work/err"
# A prior-aware trial without a budget ends within its time limit (in a
# worker, time_limit_s 60): every row ok.
"$sarbench" run "$data/slow_greedy.json" --out "$work/slow" -q >/dev/null 2>"$work/err"
rc=$?
if [ "$rc" -ne 0 ] || [ "$(grep -c ',ok,' "$work/slow/results.csv")" -ne 5 ]; then
  echo "FAIL unbounded greedy: exit $rc: $(cat "$work/err") $(cut -c1-200 "$work/slow/results.csv")"; fail=1
else echo "ok prior-aware without a budget: 5 trials ok within time_limit_s"; fi
[ "$fail" -eq 0 ] && echo "1 passed, 0 failed"
exit $fail
