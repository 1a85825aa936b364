#!/bin/bash
# ompl_rrt_star in a 25-building urban world (tests/data/urban_rrt_star.json),
# to its first solution and refining with optimize, 30 seeds: every trial
# solved and every saved path exactly clear of the boxes
# (tests/reach/check_reach_paths_exact.py, no FCL). Guards the k-nearest
# scan RRT* uses there (core/planners/ompl_scan_neighbors.hpp).
# Usage: urban_rrt_star.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
scenario="$src/tests/data/urban_rrt_star.json"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sarbench" run "$scenario" --out "$tmp/run" --save-paths --force >/dev/null 2>"$tmp/run.err" || {
  cat "$tmp/run.err"; exit 1; }
/usr/bin/python3 "$src/tests/reach/check_reach_paths_exact.py" "$scenario" "$tmp/run" --all-ok
