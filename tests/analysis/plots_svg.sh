#!/bin/bash
# Every plot kind for the thesis scenarios: each SVG is well-formed
# (xmllint --noout) and the same input gives the same bytes.
# Usage: plots_svg.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
. "$src/tests/analysis/need_tool.sh"
need_tool xmllint libxml2-utils
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sarbench" run "$src/scenarios/thesis_coverage.json" --out "$tmp/cov" --force --save-paths >/dev/null 2>&1
"$sarbench" run "$src/scenarios/thesis_rrt.json" --out "$tmp/rrt" --force --save-paths --save-trees >/dev/null 2>&1
"$sarbench" run "$src/scenarios/sarenv_medium.json" --out "$tmp/sarenv" --force --save-curves --save-paths >/dev/null 2>&1

svgs=()
plot() {  # plot NAME ARGS...
  local name=$1
  shift
  "$sarbench" plot "$@" --out "$tmp/$name.svg"
  svgs+=("$tmp/$name.svg")
}
# Every coverage trial, and per planner its first successful and first failed reach trial.
for trial in $(tail -n +2 "$tmp/cov/results.csv" | cut -d, -f2); do plot "coverage_$trial" coverage "$tmp/cov" --trial "$trial"; done
reach_trials=$(/usr/bin/python3 - "$tmp/rrt/results.csv" <<'PY'
import csv, sys
seen = {}
for r in csv.DictReader(open(sys.argv[1], newline="")):
    seen.setdefault((r["algorithm"], r["status"] == "ok"), r["trial"])
print(" ".join(sorted(seen.values(), key=int)))
PY
)
for trial in $reach_trials; do plot "reach_$trial" reach "$tmp/rrt" --trial "$trial"; done
for metric in path_length_m iterations flight_time_s plan_time_ms; do plot "box_$metric" box "$tmp/rrt" --metric "$metric"; done
plot box_coverage box "$tmp/cov" --metric mission_time_s
plot box_by_algorithm box "$tmp/rrt" "$tmp/rrt" --metric turns --by algorithm
plot success_iterations success "$tmp/rrt" --log-x
plot success_time success "$tmp/rrt" --x plan_time_ms
plot small_coverage coverage "$tmp/cov" --trial 1 --width 400 --height 300
plot pos pos "$tmp/sarenv"
plot pos_distance pos "$tmp/sarenv" --x distance
plot prior coverage "$tmp/sarenv" --trial 5
# A scenario with area files, run from the source tree by a relative path
# and plotted from elsewhere: the manifest's absolute path finds the files.
(cd "$src" && "$sarbench" run scenarios/area_sweep.json --out "$tmp/area" --force --save-paths --quiet >/dev/null 2>&1)
spiral=$(/usr/bin/python3 - "$tmp/area/results.csv" <<'PY'
import csv, sys
print(next(r["trial"] for r in csv.DictReader(open(sys.argv[1], newline="")) if r["algorithm"] == "spiral_long_edge_first" and r["region"] == "zurich"))
PY
)
(cd "$tmp" && "$sarbench" plot coverage area --trial "$spiral" --out "$tmp/area_spiral.svg") ||
  { echo "FAIL: plot coverage from another directory than the run's"; exit 1; }
svgs+=("$tmp/area_spiral.svg")
grep -q "no-fly zone" "$tmp/area_spiral.svg" || { echo "FAIL: the area's no-fly zone is not drawn"; exit 1; }

xmllint --noout "${svgs[@]}"
for f in "${svgs[@]}"; do grep -q '<svg xmlns="http://www.w3.org/2000/svg"' "$f"; done
# Same input, same bytes.
"$sarbench" plot reach "$tmp/rrt" --trial 0 --out "$tmp/again.svg"
cmp "$tmp/again.svg" "$tmp/reach_0.svg"
"$sarbench" plot coverage "$tmp/cov" --trial 0 --out "$tmp/again.svg"
cmp "$tmp/again.svg" "$tmp/coverage_0.svg"
# The figures show what they claim: 18 turns marked on the parallel line, the tree's edges drawn.
# (less the legend's swatch, drawn as the markers are)
turns=$(($(grep -c 'stroke="#D55E00" stroke-width="2"' "$tmp/coverage_0.svg") - 1))
expected_turns=$(awk -F, 'NR == 2 { print $17 }' "$tmp/cov/results.csv")
[ "$turns" = "$expected_turns" ] || { echo "FAIL: $turns turn markers, the CSV says $expected_turns"; exit 1; }
edges=$(($(wc -l <"$tmp/rrt/trees/0.csv") - 1))
drawn=$(grep -c '<line x1=[^>]*  */>' "$tmp/reach_0.svg" || true)
[ "$drawn" -ge $((2 * edges)) ] || { echo "FAIL: $drawn tree lines drawn for $edges edges in two views"; exit 1; }
# POS curves: one per algorithm, the legend's final POS is the CSV's.
curves=$(grep -c '<polyline' "$tmp/pos.svg")
algos=$(($(wc -l <"$tmp/sarenv/results.csv") - 1))
[ "$curves" -ge "$algos" ] || { echo "FAIL: $curves POS curves for $algos algorithms"; exit 1; }
# The legend's number, at the precision it prints, is the CSV's pos.
/usr/bin/python3 - "$tmp/sarenv/results.csv" "$tmp/pos.svg" "$tmp/pos_distance.svg" <<'PY' || exit 1
import csv, re, sys
pos = next(float(r["pos"]) for r in csv.DictReader(open(sys.argv[1], newline="")) if r["algorithm"] == "density_strips")
for path in sys.argv[2:]:
    m = re.search(r">density_strips \(([0-9.]+) %\)<", open(path).read())
    if not m:
        sys.exit(f"FAIL: {path}: no legend entry for density_strips")
    shown = m.group(1)
    decimals = len(shown.split(".")[1]) if "." in shown else 0
    if f"{100 * pos:.{decimals}f}" != shown:
        sys.exit(f"FAIL: {path}: the legend shows density_strips at {shown} %, the CSV's pos is {100 * pos} %")
PY
grep -q "distance flown (km)" "$tmp/pos_distance.svg" || { echo "FAIL: plot pos --x distance has no distance axis"; exit 1; }
# The prior under the path: its colour bar, and the ramp's darkest step
# drawn where the raster's most probable cell lies (read from the map).
grep -q "prior, per km" "$tmp/prior.svg" || { echo "FAIL: no prior colour bar"; exit 1; }
! grep -q "prior, per km" "$tmp/coverage_0.svg" || { echo "FAIL: a prior drawn for a trial without a target"; exit 1; }
/usr/bin/python3 - "$tmp/prior.svg" "$src/scenarios/sarenv/map_1.npy" <<'PY' || exit 1
import re, sys
import numpy as np
svg = open(sys.argv[1]).read()
m = np.load(sys.argv[2])
dark = [tuple(map(float, r)) for r in re.findall(r'<rect x="([-0-9.]+)" y="([-0-9.]+)" width="([0-9.]+)" height="([0-9.]+)" fill="#800026"', svg)]
if not dark:
    sys.exit("FAIL: the ramp's darkest step is never drawn")
# The map's most probable cell within the 1.8 km crop, in the figure's
# pixels: the axes' ticks give the scale (x = 0 and x = 1000 m).
ticks = {float(v): float(x) for x, v in re.findall(r'<text x="([-0-9.]+)" y="[-0-9.]+"[^>]*text-anchor="middle"[^>]*>(-?[0-9]+)</text>', svg)}
if 0.0 not in ticks or 1000.0 not in ticks:
    sys.exit("FAIL: cannot read the x axis ticks")
px_per_m = (ticks[1000.0] - ticks[0.0]) / 1000.0
# The drawn blocks: k x k cells from the grid's south-west corner.
k = int(float(re.search(r"cells of ([0-9.]+) m", svg).group(1)) / 30.0 + 0.5)
rows, cols = m.shape
yy, xx = np.mgrid[0:rows, 0:cols]
cx = (xx + 0.5 - cols / 2) * 30.0
cy = (yy + 0.5 - rows / 2) * 30.0
crop = np.where(np.hypot(cx, cy) <= 1800.0, m, 0.0)
pr, pc = -(-rows // k) * k, -(-cols // k) * k
padded = np.zeros((pr, pc))
padded[:rows, :cols] = crop
blocks = padded.reshape(pr // k, k, pc // k, k).sum(axis=(1, 3))
r, c = np.unravel_index(np.argmax(blocks), blocks.shape)
bx = -cols / 2 * 30.0 + (c + 0.5) * k * 30.0
px = ticks[0.0] + bx * px_per_m
if not any(x - 1 <= px <= x + w + 1 for x, y, w, h in dark):
    sys.exit(f"FAIL: the most probable block (x {bx:.0f} m, {px:.1f} px) is not drawn in the darkest step")
PY
echo "ok: ${#svgs[@]} SVGs well-formed and deterministic"
