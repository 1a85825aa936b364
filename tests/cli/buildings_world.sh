#!/bin/bash
# Building worlds from GIS files through the CLI. Writes an L, a U, a
# courtyard block and a house without a height (plus a tree as a point) in
# UTM 32N, as a GeoJSON in WGS84 and as a GeoPackage and a Shapefile in UTM
# (ogr2ogr); each loads, places its footprints through the scenario's
# origin and blocks exactly their shape (a start in the L's notch is free,
# one in the L is in collision); the reach experiment runs with every
# planner and every saved path is exactly clear of the buildings
# (tests/reach/check_reach_paths_exact.py reads the files on its own, no
# FCL); the GeoPackage and the Shapefile give the same trials; the checker
# refuses a path pushed into the L. Then the shipped scenario
# (scenarios/buildings_world.json, OpenStreetMap buildings): every planner,
# every path exactly clear, RRT and RRT-Connect over 20 seeds.
# Usage: buildings_world.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
check="$src/tests/reach/check_reach_paths_exact.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

# Footprints in metres east and north of UTM 32N (500000, 5330000).
/usr/bin/python3 - "$tmp/blocks_utm.geojson" <<'PY'
import json, sys
E, N = 500000.0, 5330000.0
def ring(points):
    r = [[E + x, N + y] for x, y in points]
    return r + [r[0]]
features = [
    ("L", {"height_m": 12}, [ring([(-40, -40), (-20, -40), (-20, -32), (-32, -32), (-32, -20), (-40, -20)])]),
    ("U", {"height_m": "15 m"}, [ring([(10, -40), (34, -40), (34, -20), (26, -20), (26, -32), (18, -32), (18, -20), (10, -20)])]),
    ("court", {"height_m": 9}, [ring([(-40, 10), (-10, 10), (-10, 40), (-40, 40)]),
                                ring([(-30, 20), (-30, 30), (-20, 30), (-20, 20)])]),
    ("house", {}, [ring([(15, 15), (30, 15), (30, 30), (15, 30)])]),
]
out = {"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32632"}},
       "features": [{"type": "Feature", "properties": dict(name=n, **p), "geometry": {"type": "Polygon", "coordinates": g}}
                    for n, p, g in features]}
out["features"].append({"type": "Feature", "properties": {"name": "tree"},
                        "geometry": {"type": "Point", "coordinates": [E, N]}})
json.dump(out, open(sys.argv[1], "w"))
PY
ogr2ogr -f GeoJSON -t_srs EPSG:4326 "$tmp/blocks.geojson" "$tmp/blocks_utm.geojson"
ogr2ogr -f GPKG "$tmp/blocks.gpkg" "$tmp/blocks_utm.geojson" -nln blocks -nlt PROMOTE_TO_MULTI
ogr2ogr -f "ESRI Shapefile" "$tmp/blocks.shp" "$tmp/blocks_utm.geojson" -where "name <> 'tree'"
read -r lon lat _ < <(echo "500000 5330000" | gdaltransform -s_srs EPSG:32632 -t_srs EPSG:4326)

all_planners=$("$sarbench" planners | sed -n 's/^\([a-z_0-9]*\): .*/\1/p' | tr '\n' ' ')
# scenario FILE PLANNERS SEEDS START -> $tmp/<name>.json
scenario() {
  /usr/bin/python3 - "$tmp" "$1" "$2" "$3" "$4" "$lat" "$lon" <<'PY'
import json, sys, pathlib
tmp, file, planners, seeds, start, lat, lon = sys.argv[1:]
name = pathlib.Path(file).name.replace(".", "_") + "_" + start.replace(",", "_").replace("-", "m")
d = {"format_version": 1, "name": name, "seed": 7, "origin": {"lat_deg": float(lat), "lon_deg": float(lon)},
     "experiments": [{"name": "blocks", "kind": "reach", "seeds": int(seeds),
                      "world": {"buildings": {"file": file, "default_height_m": 6, "margin_m": 10}},
                      "start": [float(v) for v in start.split(",")], "goal": [40, 40, 4], "goal_tolerance_m": 3,
                      "uav_radius_m": 1, "speed_m_s": 5,
                      "planners": [{"name": p, "max_iterations": 2000 if p == "thesis_rrt" else 20000, "time_limit_s": 60}
                                   for p in planners.split()]}]}
open(f"{tmp}/{name}.json", "w").write(json.dumps(d))
print(f"{tmp}/{name}.json")
PY
}

# Every planner on the GeoJSON; RRT and RRT-Connect on the projected files.
s=$(scenario blocks.geojson "$all_planners" 2 -45,-45,3)
"$sarbench" run "$s" --out "$tmp/geojson" --save-paths --force -q 2>"$tmp/geojson.err" >/dev/null || { cat "$tmp/geojson.err"; exit 1; }
grep -q "blocks.geojson: skipped the features that are not polygons (1 Point)" "$tmp/geojson.err" ||
  { echo "FAIL: no warning for the skipped point feature: $(cat "$tmp/geojson.err")"; fail=1; }
/usr/bin/python3 "$check" "$s" "$tmp/geojson" --all-ok-except thesis_rrt >"$tmp/geojson.out" || { cat "$tmp/geojson.out"; fail=1; }
for format in gpkg shp; do
  s=$(scenario blocks.$format "rrt ompl_rrt_connect" 5 -45,-45,3)
  "$sarbench" run "$s" --out "$tmp/$format" --save-paths --force -q >/dev/null 2>&1 || { echo "FAIL: $format run"; fail=1; }
  /usr/bin/python3 "$check" "$s" "$tmp/$format" --all-ok || fail=1
done
# The same footprints from the two projected formats: the same trials.
cols() { /usr/bin/python3 -c "
import csv, sys
for r in csv.DictReader(open(sys.argv[1])): print(r['algorithm'], r['seed'], r['status'], r['path_length_m'], r['iterations'])" "$1"; }
if ! diff <(cols "$tmp/gpkg/results.csv") <(cols "$tmp/shp/results.csv") >/dev/null; then
  echo "FAIL: the GeoPackage and the Shapefile give different trials"; fail=1
fi

# Exactly the L's shape: its notch is free, its arm is not (either format).
for format in geojson gpkg; do
  s=$(scenario blocks.$format rrt 1 -26,-26,5)
  "$sarbench" validate "$s" >/dev/null 2>"$tmp/notch.err" || { echo "FAIL: $format: start in the L's notch refused: $(cat "$tmp/notch.err")"; fail=1; }
  s=$(scenario blocks.$format rrt 1 -36,-26,5)
  if "$sarbench" validate "$s" >/dev/null 2>"$tmp/arm.err"; then echo "FAIL: $format: start inside the L accepted"; fail=1; fi
  grep -q "/experiments/0/start: start is in collision" "$tmp/arm.err" || { echo "FAIL: $format: $(cat "$tmp/arm.err")"; fail=1; }
  s=$(scenario blocks.$format rrt 1 -25,25,5)  # in the courtyard
  "$sarbench" validate "$s" >/dev/null 2>"$tmp/court.err" || { echo "FAIL: $format: start in the courtyard refused: $(cat "$tmp/court.err")"; fail=1; }
done

# The checker can fail: a waypoint of the first RRT path moved into the L.
cp -r "$tmp/gpkg" "$tmp/bad"
/usr/bin/python3 - "$tmp/bad/paths/0.csv" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
lines[2] = "-36,-36,5"
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
s=$(scenario blocks.gpkg "rrt ompl_rrt_connect" 5 -45,-45,3)
if /usr/bin/python3 "$check" "$s" "$tmp/bad" --all-ok >"$tmp/bad.out"; then
  echo "FAIL: the exact check accepted a path through the L"; fail=1
fi
grep -q "passes 0.000000 m from an obstacle" "$tmp/bad.out" || { echo "FAIL: no clearance failure reported"; cat "$tmp/bad.out"; fail=1; }

# The shipped OpenStreetMap scenario: every planner at its 10 seeds, and
# RRT and RRT-Connect over 20.
shipped="$src/scenarios/buildings_world.json"
"$sarbench" run "$shipped" --out "$tmp/shipped" --save-paths --force -q >/dev/null 2>&1 || { echo "FAIL: shipped run"; exit 1; }
/usr/bin/python3 "$check" "$shipped" "$tmp/shipped" --all-ok-except thesis_rrt >"$tmp/shipped.out" || { cat "$tmp/shipped.out"; fail=1; }
n=$(wc -l <"$tmp/shipped.out")
[ "$n" -ge 20 ] || { echo "FAIL: $n planners in the shipped scenario, expected every one (20)"; fail=1; }
/usr/bin/python3 - "$shipped" "$tmp/two.json" <<'PY'
import json, sys, pathlib
d = json.load(open(sys.argv[1]))
e = d["experiments"][0]
e["seeds"] = 20
e["planners"] = [p for p in e["planners"] if p["name"] in ("rrt", "ompl_rrt_connect")]
e["world"]["buildings"]["file"] = str(pathlib.Path(sys.argv[1]).resolve().parent / e["world"]["buildings"]["file"])
json.dump(d, open(sys.argv[2], "w"))
PY
"$sarbench" run "$tmp/two.json" --out "$tmp/two" --save-paths --force -q >/dev/null 2>&1 || { echo "FAIL: rrt / rrt-connect run"; fail=1; }
/usr/bin/python3 "$check" "$tmp/two.json" "$tmp/two" --all-ok || fail=1

[ "$fail" = 0 ] && echo "ok: GeoJSON, GeoPackage and Shapefile buildings load and block exactly their footprints; every planner's paths exactly clear, in them and in the shipped OpenStreetMap block"
exit $fail
