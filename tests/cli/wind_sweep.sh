#!/usr/bin/env bash
# A wind sweep from the command line: the calm rows of a sweep equal the
# same scenario without a wind (every metric), a steady wind keeps a
# multirotor's ground time where its airspeed allows and costs energy, and
# a headwind past the profile's maximum airspeed slows the legs into it.
set -euo pipefail
sarbench="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
base='{ "format_version": 1, "name": "wind", "seed": 3, "experiments": [{"name": "w", "kind": "coverage",
  "regions": [{"name": "r", "polygon": [[0,0],[500,0],[500,200],[250,320],[0,200]], "home": {"x_m": 10, "y_m": 10}}],
  "sweep_width_m": 25, "altitude_m": 30, "speed_m_s": 8, "sweep_angle_deg": [0, "best"], "best_angle_objective": "energy",
  "patterns": ["parallel_line", "creeping_line", "spiral_long_edge_first", "expanding_square"] WIND}] }'
echo "${base/WIND/}" >"$work/calm.json"
echo "${base/WIND/, \"wind\": {\"speed_m_s\": [0, 3, 11], \"from_deg\": [90, 300]\}}" >"$work/wind.json"
"$sarbench" run "$work/calm.json" --out "$work/calm" --quiet >/dev/null
"$sarbench" run "$work/wind.json" --out "$work/wind" --quiet >/dev/null
/usr/bin/python3 - "$work/calm/results.csv" "$work/wind/results.csv" <<'PY'
import csv, sys
calm = list(csv.DictReader(open(sys.argv[1])))
wind = list(csv.DictReader(open(sys.argv[2])))
metrics = ["waypoints", "path_length_m", "turns", "mission_time_s", "rtl_time_s", "flight_time_s", "coverage_ratio",
           "energy_wh", "sorties", "total_time_s", "sweep_angle_deg"]
fail = 0
assert all(r["status"] == "ok" for r in calm + wind), "a trial failed"
checked = slower = held = 0
for r in wind:
    if r["wind_speed_m_s"] == "":
        # The calm rows of the sweep: the calm scenario's row of the same pattern and angle choice.
        c = [c for c in calm if c["algorithm"] == r["algorithm"] and (c["sweep_angle_deg"] == r["sweep_angle_deg"])]
        if not c:
            print("FAIL: no calm row for", r["algorithm"], r["sweep_angle_deg"]); fail = 1; continue
        for m in metrics:
            if c[0][m] != r[m]:
                print("FAIL: calm", r["algorithm"], m, c[0][m], "!=", r[m]); fail = 1
        checked += 1
    elif r["wind_speed_m_s"] == "3":
        # 3 m/s never needs more than 12 m/s of airspeed at 8 m/s over the ground: same time, other energy.
        c = [c for c in calm if c["algorithm"] == r["algorithm"] and c["sweep_angle_deg"] == r["sweep_angle_deg"]]
        if c and c[0]["flight_time_s"] != r["flight_time_s"]:
            print("FAIL: 3 m/s changed the ground time of", r["algorithm"], r["sweep_angle_deg"]); fail = 1
        held += 1 if c else 0
        if c and c[0]["energy_wh"] == r["energy_wh"]:
            print("FAIL: 3 m/s left the energy of", r["algorithm"], "unchanged"); fail = 1
    else:
        c = [c for c in calm if c["algorithm"] == r["algorithm"]]
        if float(r["flight_time_s"]) > min(float(x["flight_time_s"]) for x in c): slower += 1
if checked == 0 or slower == 0 or held == 0:
    print("FAIL: checked", checked, "calm rows,", held, "at 3 m/s,", slower, "slowed by 11 m/s"); fail = 1
sys.exit(fail)
PY
echo "wind sweep ok"
