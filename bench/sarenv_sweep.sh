#!/usr/bin/env bash
# The sweep target of issue 11: SAREnv's five maps x the eight registered
# patterns x 20 seeds (1000 targets drawn from the prior per trial, so the
# seeds matter), medium evaluation, on --jobs 2; prints the wall time.
# Usage: bench/sarenv_sweep.sh [BUILD_DIR] [SARENV_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
src="${2:-$root/../shared/data/sarenv}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 - "$src" "$work/sweep.json" <<'PY'
import json, os, sys
src, out = sys.argv[1], sys.argv[2]
patterns = ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first",
            "expanding_square", "sector_search", "density_strips", "greedy_lookahead"]
maps = sorted(f for f in os.listdir(src) if f.startswith("map_") and f.endswith(".npy"))
experiments = [{
    "name": m[:-4], "kind": "coverage", "seeds": 20,
    "regions": [{"name": "medium", "circle": {"centre": [0, 0], "radius_m": 1800}, "home": "centre"}],
    "sweep_width_m": 66.28, "altitude_m": 80, "speed_m_s": 10, "patterns": patterns,
    "target": {"prior": {"kind": "raster", "file": os.path.abspath(os.path.join(src, m)), "cell_m": 30,
                         "centre": [0, 0], "crop_radius_m": 1800},
               "detection": {"kind": "disc", "fov_deg": 45}, "targets_per_trial": 1000},
    "budget": {"path_length_m": 100000}} for m in maps]
json.dump({"format_version": 1, "name": "sarenv_sweep", "seed": 1, "experiments": experiments}, open(out, "w"))
PY
start=$(date +%s.%N)
"$build/sarbench" run "$work/sweep.json" --out "$work/out" --jobs 2 --quiet >/dev/null
end=$(date +%s.%N)
trials=$(($(wc -l <"$work/out/results.csv") - 1))
echo "$trials trials in $(echo "$end - $start" | bc -l | xargs printf '%.2f') s (--jobs 2)"
