#!/bin/bash
# Terrain worlds (docs/worlds.md) through the CLI, over a ridge north-west
# of Davos (tests/data/terrain/davos_ridge_reach.json: start and goal 15 m
# above the ground on either side of a crest about 200 m higher). RRT and
# OMPL RRT-Connect at 50 seeds each; every saved path is checked exactly
# against the raster's own triangles by
# tests/reach/check_terrain_paths_exact.py (GDAL + pyproj, closed-form
# segment-triangle distances, no FCL, no sampling), which also confirms that
# the straight line runs through the ground. The checker can fail (a
# waypoint moved under the crest, one 3 m above it). The same window given
# in latitude and longitude, and the whole model without a window, plan and
# check too; plot reach draws the ground.
# Usage: terrain_world.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
check="$src/tests/reach/check_terrain_paths_exact.py"
scenario="$src/tests/data/terrain/davos_ridge_reach.json"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

"$sarbench" run "$scenario" --out "$tmp/ridge" --save-paths --force -q >/dev/null 2>"$tmp/ridge.err" ||
  { cat "$tmp/ridge.err"; exit 1; }
/usr/bin/python3 "$check" "$scenario" "$tmp/ridge" --all-ok --min-paths 50 | tee "$tmp/ridge.out" || fail=1

# The figure draws the ground: contours on top, the ground under the path
# in the side view, which runs along y (start and goal lie north and south).
"$sarbench" plot reach "$tmp/ridge" --trial 0 --out "$tmp/ridge.svg" || { echo "FAIL: plot reach"; fail=1; }
for text in "side view (y-z)" "ground, contours every 50 m" "ground under the path" "z, above sea level"; do
  grep -qF "$text" "$tmp/ridge.svg" || { echo "FAIL: the terrain figure lacks \"$text\""; fail=1; }
done
[ "$(grep -c '<path d="M' "$tmp/ridge.svg")" -ge 1 ] || { echo "FAIL: no contour lines in the terrain figure"; fail=1; }

# The checker can fail: a waypoint of the first path moved under the crest,
# then one 3 m above the ground there (closer than radius 1 + clearance 5).
for z in 2300 2510; do
  rm -rf "$tmp/bad"
  cp -r "$tmp/ridge" "$tmp/bad"
  /usr/bin/python3 - "$tmp/bad/paths/0.csv" "$z" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
lines[3] = f"0,0,{sys.argv[2]}"
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
  if /usr/bin/python3 "$check" "$scenario" "$tmp/bad" >"$tmp/bad.out"; then
    echo "FAIL: the exact check accepted a path through the ridge (waypoint at z $z)"; fail=1
  fi
  grep -q "FAIL: trial 0 .*passes" "$tmp/bad.out" || { echo "FAIL: no clearance failure reported"; cat "$tmp/bad.out"; fail=1; }
done

# The window in latitude and longitude, and the whole model (no window).
/usr/bin/python3 - "$scenario" "$tmp" <<'PY'
import json, pathlib, sys
src, tmp = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2])
d = json.loads(src.read_text())
e = d["experiments"][0]
e["seeds"] = 5
e["world"]["terrain"]["file"] = str(src.parent / e["world"]["terrain"]["file"])
e["world"]["terrain"]["window"] = {"min": {"lat_deg": 46.8127, "lon_deg": 9.8104}, "max": {"lat_deg": 46.8176, "lon_deg": 9.8157}}
(tmp / "latlon.json").write_text(json.dumps(d))
del e["world"]["terrain"]["window"]
(tmp / "whole.json").write_text(json.dumps(d))
PY
for s in latlon whole; do
  "$sarbench" run "$tmp/$s.json" --out "$tmp/$s" --save-paths --force -q >/dev/null 2>"$tmp/$s.err" ||
    { echo "FAIL: $s run: $(cat "$tmp/$s.err")"; fail=1; continue; }
  /usr/bin/python3 "$check" "$tmp/$s.json" "$tmp/$s" --all-ok --min-paths 5 || fail=1
done

[ "$fail" = 0 ] && echo "ok: RRT and RRT-Connect paths over the Davos ridge exactly clear of the ground (50 seeds each), with windows in metres and degrees and without one"
exit $fail
