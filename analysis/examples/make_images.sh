#!/bin/bash
# Regenerates the figures of README.md and docs/ in this directory with the current build:
# the four thesis coverage patterns, the sector search and one RRT tree in
# the thesis world and one through OpenStreetMap buildings, a geographic area (parallel track and inward spiral),
# a fleet of four vehicles and the LaTeX table of the fleet sweep.
# Usage: analysis/examples/make_images.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
sarbench=$(cd "$build" && pwd)/sarbench
[ -x "$sarbench" ] || { echo "make_images.sh: no sarbench in $build (build it first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The first trial of a results.csv whose cells match every COLUMN=VALUE.
first_trial() { /usr/bin/python3 "$here/first_trial.py" "$@"; }

"$sarbench" run "$root/scenarios/thesis_coverage.json" --out "$tmp/cov" --force --save-paths >/dev/null 2>&1
"$sarbench" run "$root/scenarios/thesis_rrt.json" --out "$tmp/rrt" --force --save-paths --save-trees >/dev/null 2>&1

# One figure per pattern, named after it (trial and algorithm from the CSV).
tail -n +2 "$tmp/cov/results.csv" | cut -d, -f2,5 | while IFS=, read -r trial pattern; do
  "$sarbench" plot coverage "$tmp/cov" --trial "$trial" --out "$here/coverage_$pattern.svg"
  echo "$here/coverage_$pattern.svg"
done
# The IAMSAR sector search, both passes, over the thesis region.
"$sarbench" run "$root/scenarios/thesis_coverage.json" --out "$tmp/sector" --force --save-paths --quiet \
  --set '/experiments/0/patterns=[{"name": "sector_search", "params": {"sectors": 6}}]' >/dev/null 2>&1
"$sarbench" plot coverage "$tmp/sector" --trial 0 --out "$here/coverage_sector_search.svg"
echo "$here/coverage_sector_search.svg"
# A geographic search area with a lake and a no-fly corridor, parallel
# track in the best direction (area_sweep trial 48).
"$sarbench" run "$root/scenarios/area_sweep.json" --out "$tmp/area" --force --save-paths --quiet >/dev/null 2>&1
"$sarbench" plot coverage "$tmp/area" --trial 48 --out "$here/coverage_zurich_best.svg"
echo "$here/coverage_zurich_best.svg"
# The inward spiral, long edge first, over the same area (sweep 20 m).
trial=$(first_trial "$tmp/area/results.csv" region=zurich algorithm=spiral_long_edge_first sweep_width_m=20)
"$sarbench" plot coverage "$tmp/area" --trial "$trial" --out "$here/coverage_zurich_spiral.svg"
echo "$here/coverage_zurich_spiral.svg"
# The first successful trial of our RRT (goal bias 0.05): a tree worth looking at.
trial=$(first_trial "$tmp/rrt/results.csv" algorithm=rrt status=ok)
"$sarbench" plot reach "$tmp/rrt" --trial "$trial" --out "$here/reach_rrt_tree.svg"
echo "$here/reach_rrt_tree.svg"
"$sarbench" plot success "$tmp/rrt" --log-x --out "$here/reach_success.svg"
echo "$here/reach_success.svg"
"$sarbench" plot box "$tmp/rrt" --metric path_length_m --out "$here/reach_path_length_box.svg"
echo "$here/reach_path_length_box.svg"
# RRT-Connect through the OpenStreetMap buildings of buildings_world.json.
"$sarbench" run "$root/scenarios/buildings_world.json" --out "$tmp/buildings" --force --save-paths --save-trees --quiet \
  --seeds 1 >/dev/null 2>&1
trial=$(first_trial "$tmp/buildings/results.csv" algorithm=ompl_rrt_connect status=ok)
"$sarbench" plot reach "$tmp/buildings" --trial "$trial" --out "$here/reach_buildings.svg"
echo "$here/reach_buildings.svg"
# RRT-Connect over the Davos ridge of the terrain-world test: contours on
# top, the ground under the path and the highest ground in the side view.
"$sarbench" run "$root/tests/data/terrain/davos_ridge_reach.json" --out "$tmp/ridge" --force --save-paths --save-trees \
  --quiet --seeds 1 >/dev/null 2>&1
trial=$(first_trial "$tmp/ridge/results.csv" algorithm=ompl_rrt_connect status=ok)
"$sarbench" plot reach "$tmp/ridge" --trial "$trial" --out "$here/reach_terrain_ridge.svg"
echo "$here/reach_terrain_ridge.svg"
# A fleet: four vehicles over the valley of fleet_sweep.json, the area
# balanced by their timed flights, each vehicle in its own colour.
"$sarbench" run "$root/scenarios/fleet_sweep.json" --out "$tmp/fleet" --force --save-paths --quiet >/dev/null 2>&1
# Columns by name (later schema versions move them; quoted cells hold commas).
trial=$(first_trial "$tmp/fleet/results.csv" algorithm=parallel_line params='vehicles=4;partition=balanced')
[ -n "$trial" ] || { echo "make_images.sh: no four-vehicle balanced parallel_line trial in fleet_sweep" >&2; exit 1; }
"$sarbench" plot coverage "$tmp/fleet" --trial "$trial" --out "$here/coverage_fleet_balanced.svg"
echo "$here/coverage_fleet_balanced.svg"
"$sarbench" profiles --energy --svg "$here/energy_per_metre.svg" >/dev/null
echo "$here/energy_per_metre.svg"
# The LaTeX report of fleet_sweep.json as pdflatex sets it (the test that
# compiles it also renders it; needs texlive-latex-recommended and poppler-utils).
bash "$root/tests/analysis/latex_compiles.sh" "$sarbench" "$root" "$here" | grep '\.png$'
