#!/usr/bin/env bash
# The plane flies a shipped scenario end to end: scenarios/fixed_wing.json
# runs with every row ok, the plane's rows at its airspeed with one sortie,
# and a plane trial exports as a fixed-wing .plan whose waypoints are its
# saved (flown) path.
set -euo pipefail
sarbench="$1"
root="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$sarbench" run "$root/scenarios/fixed_wing.json" --save-paths --quiet --out "$work/run" 2>"$work/stderr"
python3 - "$work/run/results.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows, "no rows"
bad = [(r["trial"], r["status"], r["error"]) for r in rows if r["status"] != "ok"]
assert not bad, f"rows not ok: {bad}"
plane = [r for r in rows if r["profile"] == "px4_plane_sitl"]
assert len(plane) == len(rows) // 2, f"{len(plane)} plane rows of {len(rows)}"
for r in plane:
    assert float(r["flown_speed_m_s"]) == 15.0, r
    assert float(r["energy_wh"]) > 0 and float(r["flight_time_s"]) > float(r["mission_time_s"]) > 0, r
full = [r for r in plane if r["algorithm"] in ("parallel_line", "creeping_line")]
assert all(float(r["coverage_ratio"]) > 0.999 for r in full), [(r["algorithm"], r["coverage_ratio"]) for r in full]
print(len(rows), "rows ok,", len(plane), "flown by the plane")
open(sys.argv[1] + ".plane_trial", "w").write(plane[0]["trial"])
PY
trial="$(cat "$work/run/results.csv.plane_trial")"
"$sarbench" export mission "$work/run" --trial "$trial" --format plan --out "$work/plane.plan" 2>>"$work/stderr"
python3 - "$work/plane.plan" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
m = plan["mission"]
assert m["vehicleType"] == 1 and m["firmwareType"] == 12, (m["vehicleType"], m["firmwareType"])
items = m["items"]
speed = [i for i in items if i["command"] == 178]
assert speed and speed[0]["params"][0] == 0, speed  # an airspeed
waypoints = [i for i in items if i["command"] == 16]
assert len(waypoints) > 100, len(waypoints)  # the flown path's arc samples
print(len(waypoints), "waypoints in the plane's .plan")
PY
