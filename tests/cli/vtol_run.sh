#!/usr/bin/env bash
# The VTOL flies a small scenario end to end beside the plane and the Iris,
# calm and in wind: every row ok, the VTOL's at its airspeed in one sortie,
# slower in wind; a VTOL trial exports as a .plan with VTOL_TAKEOFF (84),
# VTOL_LAND (85), vehicleType 22 and firmwareType 12 that validates against
# tests/mission/qgc_plan.schema.json, and flies again when imported.
set -euo pipefail
sarbench="$1"
root="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cat >"$work/vtol.json" <<'JSON'
{ "format_version": 1, "name": "vtol_cli", "seed": 1,
  "vehicle": {"profile": ["px4_standard_vtol_sitl", "px4_plane_sitl", "px4_iris_sitl"]},
  "experiments": [{"name": "area", "kind": "coverage",
    "regions": [{"name": "area_600x300", "length_m": 600, "breadth_m": 300, "home": "A"}],
    "sweep_width_m": 30, "altitude_m": 60, "speed_m_s": 15,
    "wind": {"speed_m_s": [0, 5], "from_deg": 90},
    "patterns": ["parallel_line", "expanding_square"]}] }
JSON
"$sarbench" run "$work/vtol.json" --save-paths --quiet --out "$work/run" 2>"$work/stderr"
python3 - "$work/run/results.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
bad = [(r["trial"], r["status"], r["error"]) for r in rows if r["status"] != "ok"]
assert rows and not bad, f"rows not ok: {bad}"
vtol = [r for r in rows if r["profile"] == "px4_standard_vtol_sitl"]
assert len(vtol) == len(rows) // 3, f"{len(vtol)} VTOL rows of {len(rows)}"
for r in vtol:
    assert float(r["flown_speed_m_s"]) == 15.0, r
    assert r["sorties"] == "1", r
    assert float(r["energy_wh"]) > 0 and float(r["flight_time_s"]) > float(r["mission_time_s"]) > 0, r
def key(r):
    return (r["algorithm"], r["wind_speed_m_s"])
by = {key(r): r for r in vtol}
for (algorithm, wind), r in by.items():
    if wind in ("", "0"):
        windy = by[(algorithm, "5")]
        assert float(windy["flight_time_s"]) > float(r["flight_time_s"]), (algorithm, windy["flight_time_s"], r["flight_time_s"])
lawn = [r for r in vtol if r["algorithm"] == "parallel_line"]
assert all(float(r["coverage_ratio"]) > 0.999 for r in lawn), [r["coverage_ratio"] for r in lawn]
print(len(rows), "rows ok,", len(vtol), "flown by the VTOL")
open(sys.argv[1] + ".vtol_trial", "w").write(lawn[0]["trial"])
PY
trial="$(cat "$work/run/results.csv.vtol_trial")"
"$sarbench" export mission "$work/run" --trial "$trial" --format plan --out "$work/vtol.plan" 2>>"$work/stderr"
python3 - "$work/vtol.plan" "$root/tests/mission/qgc_plan.schema.json" <<'PY'
import json, sys
import jsonschema
plan = json.load(open(sys.argv[1]))
schema = json.load(open(sys.argv[2]))
jsonschema.Draft202012Validator(schema).validate(plan)
m = plan["mission"]
assert m["vehicleType"] == 22 and m["firmwareType"] == 12, (m["vehicleType"], m["firmwareType"])
items = m["items"]
assert items[0]["command"] == 84 and items[0]["params"][6] == 60, items[0]
assert items[-1]["command"] == 85 and items[-1]["params"][6] == 0, items[-1]
assert not [i for i in items if i["command"] in (20, 21, 22)], "no multirotor or plane takeoff, land or RTL"
speed = [i for i in items if i["command"] == 178]
assert speed and speed[0]["params"][0] == 0, speed  # an airspeed
waypoints = [i for i in items if i["command"] == 16]
assert len(waypoints) > 100, len(waypoints)  # the flown path's arc samples
# A VTOL item that breaks the schema's rules is refused by it.
broken = json.loads(json.dumps(plan))
broken["mission"]["vehicleType"] = 2
try:
    jsonschema.Draft202012Validator(schema).validate(broken)
    raise SystemExit("a quadrotor's plan with VTOL commands validated")
except jsonschema.ValidationError:
    pass
print(len(waypoints), "waypoints in the VTOL's .plan, valid against the schema")
open(sys.argv[1] + ".count", "w").write(str(len(waypoints)))
PY
# Read back: the exported .plan flown again as an imported mission, by a
# multirotor, which flies its waypoints as they are (a plane or VTOL would
# fly Dubins turns between the arc samples again).
cat >"$work/import.json" <<'JSON'
{ "format_version": 1, "name": "vtol_import", "seed": 1,
  "vehicle": {"profile": "px4_iris_sitl"},
  "experiments": [{"name": "imported", "kind": "mission", "missions": ["vtol.plan"],
    "regions": [{"name": "area_600x300", "length_m": 600, "breadth_m": 300, "home": "A"}],
    "sweep_width_m": 30, "altitude_m": 60, "speed_m_s": 12}] }
JSON
"$sarbench" run "$work/import.json" --quiet --out "$work/import" 2>>"$work/stderr"
python3 - "$work/import/results.csv" "$work/run/results.csv" "$trial" <<'PY'
import csv, sys
row = list(csv.DictReader(open(sys.argv[1])))[0]
assert row["status"] == "ok", row
orig = [r for r in csv.DictReader(open(sys.argv[2])) if r["trial"] == sys.argv[3]][0]
assert float(row["coverage_ratio"]) > 0.99, row["coverage_ratio"]
# The same flown path (the transit from home to its first point aside).
ratio = float(row["path_length_m"]) / float(orig["path_length_m"])
assert 0.97 < ratio < 1.03, (row["path_length_m"], orig["path_length_m"])
print("imported VTOL .plan flown again: coverage", row["coverage_ratio"], "path", row["path_length_m"], "m")
PY
