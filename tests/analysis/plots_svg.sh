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
"$sarbench" run "$src/scenarios/sarenv_medium.json" --out "$tmp/sarenv" --force --save-curves >/dev/null 2>&1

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
turns=$(grep -c 'stroke="#D55E00" stroke-width="2"' "$tmp/coverage_0.svg")
expected_turns=$(awk -F, 'NR == 2 { print $17 }' "$tmp/cov/results.csv")
[ "$turns" = "$expected_turns" ] || { echo "FAIL: $turns turn markers, the CSV says $expected_turns"; exit 1; }
edges=$(($(wc -l <"$tmp/rrt/trees/0.csv") - 1))
drawn=$(grep -c '<line x1=[^>]*  */>' "$tmp/reach_0.svg" || true)
[ "$drawn" -ge $((2 * edges)) ] || { echo "FAIL: $drawn tree lines drawn for $edges edges in two views"; exit 1; }
# POS curves: one per algorithm, the legend's final POS is the CSV's.
curves=$(grep -c '<polyline' "$tmp/pos.svg")
algos=$(($(wc -l <"$tmp/sarenv/results.csv") - 1))
[ "$curves" -ge "$algos" ] || { echo "FAIL: $curves POS curves for $algos algorithms"; exit 1; }
final=$(awk -F, 'NR > 1 && $5 == "density_strips" { printf "%.1f", 100 * $38 }' "$tmp/sarenv/results.csv")
grep -q "density_strips ($final %)" "$tmp/pos.svg" || { echo "FAIL: the legend does not show density_strips at $final %"; exit 1; }
echo "ok: ${#svgs[@]} SVGs well-formed and deterministic"
