#!/bin/bash
# Every plot type (coverage, reach, box, success, pos, energy) on the
# shipped scenarios and on fleets with battery sorties: no two texts of a
# figure overlap and all text lies on the canvas (svg_text_layout.py, a
# font-metric estimate of each text's box). First the checker itself must
# flag a figure with overlapping and clipped text.
# Usage: plots_text_layout.sh SARBENCH SOURCE_DIR
set -euo pipefail
sarbench=$1
src=$2
check=$src/tests/analysis/svg_text_layout.py
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The checker can fail: two labels on one spot, a title wider than its canvas.
cat >"$tmp/bad.svg" <<'SVG'
<svg xmlns="http://www.w3.org/2000/svg" width="300" height="200" font-size="13">
<text x="150" y="20" text-anchor="middle" font-size="15" font-weight="bold">A title far too long for a canvas this narrow</text>
<text x="40" y="100">parallel_line</text>
<text x="90" y="104" font-size="12">n=3/3</text>
<text x="6" y="150" transform="rotate(-90 6 150)" text-anchor="middle">energy (Wh)</text>
</svg>
SVG
if /usr/bin/python3 "$check" "$tmp/bad.svg" >"$tmp/bad.out"; then
  echo "FAIL: the layout check passes a figure with overlapping text"; exit 1
fi
grep -q "'parallel_line' overlaps 'n=3/3'" "$tmp/bad.out" || { echo "FAIL: overlap not reported"; cat "$tmp/bad.out"; exit 1; }
grep -q "'A title far too long.*leaves the" "$tmp/bad.out" || { echo "FAIL: clipped title not reported"; cat "$tmp/bad.out"; exit 1; }
grep -q "'energy (Wh)' leaves the" "$tmp/bad.out" || { echo "FAIL: rotated label off the canvas not reported"; cat "$tmp/bad.out"; exit 1; }

run() {  # run NAME SCENARIO [ARGS...]
  local name=$1 scenario=$2
  shift 2
  "$sarbench" run "$scenario" --out "$tmp/$name" --force --save-paths --quiet "$@" >/dev/null 2>&1 ||
    { echo "FAIL: sarbench run $scenario"; exit 1; }
}
run cov "$src/scenarios/thesis_coverage.json"
run rrt "$src/scenarios/thesis_rrt.json" --save-trees
run sarenv "$src/scenarios/sarenv_medium.json" --save-curves
run sorties "$src/scenarios/battery_sorties.json"
run fleet "$src/scenarios/fleet_sweep.json" --save-curves
# Two vehicles on sorties with a camera's sweep width (long decimals), home
# in degrees at the origin, two altitudes and two partitions.
run parcel "$src/tests/data/parcel_fleet.json" --save-curves
(cd "$src" && "$sarbench" run scenarios/area_sweep.json --out "$tmp/area" --force --save-paths --quiet >/dev/null 2>&1)
# The other shipped scenarios (many groups, reach sweeps, imported missions).
for s in iamsar_patterns u_shaped_area forest_sweep sarenv_fleet qgc_missions coverage_sweep; do
  (cd "$src" && "$sarbench" run "scenarios/$s.json" --out "$tmp/$s" --force --save-paths --save-curves --quiet >/dev/null 2>&1) ||
    { echo "FAIL: sarbench run scenarios/$s.json"; exit 1; }
done

svgs=()
plot() {  # plot NAME ARGS...
  local name=$1
  shift
  "$sarbench" plot "$@" --out "$tmp/$name.svg" || { echo "FAIL: sarbench plot $*"; exit 1; }
  svgs+=("$tmp/$name.svg")
}
# The trial of a results.csv whose cells match every COLUMN=VALUE.
first_trial() { /usr/bin/python3 "$src/analysis/examples/first_trial.py" "$@"; }
for trial in $(tail -n +2 "$tmp/cov/results.csv" | cut -d, -f2); do plot "coverage_$trial" coverage "$tmp/cov" --trial "$trial"; done
plot coverage_footprint coverage "$tmp/cov" --trial 0 --footprint
plot coverage_small coverage "$tmp/cov" --trial 1 --width 400 --height 300
plot coverage_prior coverage "$tmp/sarenv" --trial 5
plot coverage_area coverage "$tmp/area" --trial 48
# One vehicle on battery sorties, and fleets of 2 and 4 vehicles on sorties.
plot coverage_sorties coverage "$tmp/sorties" --trial 0
plot coverage_sorties_last coverage "$tmp/sorties" --trial "$(($(wc -l <"$tmp/sorties/results.csv") - 2))"
for n in 2 4; do
  trial=$(first_trial "$tmp/fleet/results.csv" algorithm=parallel_line params="vehicles=$n;partition=balanced")
  [ -n "$trial" ] || { echo "FAIL: no $n-vehicle fleet trial in fleet_sweep"; exit 1; }
  plot "coverage_fleet_$n" coverage "$tmp/fleet" --trial "$trial"
done
trial=$(first_trial "$tmp/fleet/results.csv" algorithm=creeping_line params="vehicles=1;partition=strips")
plot coverage_fleet_1 coverage "$tmp/fleet" --trial "$trial"
for trial in $(tail -n +2 "$tmp/parcel/results.csv" | cut -d, -f2); do plot "coverage_parcel_$trial" coverage "$tmp/parcel" --trial "$trial"; done
plot box_parcel box "$tmp/parcel" --metric energy_wh
plot pos_parcel pos "$tmp/parcel"
plot pos_parcel_by pos "$tmp/parcel" --by algorithm
for trial in 0 1 2 3; do plot "reach_$trial" reach "$tmp/rrt" --trial "$trial"; done
for metric in path_length_m iterations plan_time_ms; do plot "box_$metric" box "$tmp/rrt" --metric "$metric"; done
plot box_coverage box "$tmp/cov" --metric mission_time_s
plot box_sorties box "$tmp/sorties" --metric energy_wh
plot box_fleet box "$tmp/fleet" --metric makespan_s
plot box_fleet_by box "$tmp/fleet" --metric total_time_s --by algorithm,params
plot success_iterations success "$tmp/rrt" --log-x
plot success_time success "$tmp/rrt" --x plan_time_ms
plot pos_sarenv pos "$tmp/sarenv"
plot pos_sarenv_distance pos "$tmp/sarenv" --x distance
plot pos_fleet pos "$tmp/fleet"
plot pos_two_runs pos "$tmp/sarenv" "$tmp/fleet"
for s in iamsar_patterns u_shaped_area sarenv_fleet qgc_missions; do
  for trial in 0 3; do plot "coverage_${s}_$trial" coverage "$tmp/$s" --trial "$trial"; done
  plot "box_$s" box "$tmp/$s" --metric flight_time_s
done
plot pos_sarenv_fleet pos "$tmp/sarenv_fleet"
plot coverage_sweep_0 coverage "$tmp/coverage_sweep" --trial 0
plot box_coverage_sweep box "$tmp/coverage_sweep" --metric flight_time_s --by algorithm,sweep_width_m
plot reach_forest reach "$tmp/forest_sweep" --trial 0
plot box_forest box "$tmp/forest_sweep" --metric path_length_m
plot success_forest success "$tmp/forest_sweep"
# 720 groups are refused with a hint, not drawn unreadable.
if "$sarbench" plot box "$tmp/coverage_sweep" --metric flight_time_s --out "$tmp/many.svg" 2>"$tmp/many.err"; then
  echo "FAIL: a box plot of 720 groups was drawn"; exit 1
fi
grep -q "720 groups are more boxes than one figure shows.*--by" "$tmp/many.err" || { echo "FAIL: $(cat "$tmp/many.err")"; exit 1; }
[ ! -e "$tmp/many.svg" ] || { echo "FAIL: the refused box plot left a file"; exit 1; }
"$sarbench" profiles --energy --svg "$tmp/energy.svg" >/dev/null
svgs+=("$tmp/energy.svg")

/usr/bin/python3 "$check" "${svgs[@]}"
# The numbers the figures print are rounded: the camera's sweep width, home at the origin.
grep -q "sweep width 38.39 m" "$tmp/coverage_parcel_0.svg" || { echo "FAIL: the sweep width is not rounded to 38.39 m"; exit 1; }
grep -q ">home (0, 0)<" "$tmp/coverage_parcel_0.svg" || { echo "FAIL: home is not printed (0, 0)"; exit 1; }
! grep -q "energy wh" "$tmp/box_sorties.svg" || { echo "FAIL: the energy unit is printed twice"; exit 1; }
grep -q "POA [0-9.]* % (ceiling)" "$tmp/pos_parcel.svg" || { echo "FAIL: no POA ceiling on the POS plot"; exit 1; }
grep -q "time since takeoff (min)" "$tmp/pos_parcel.svg" || { echo "FAIL: a flight of an hour is not in minutes"; exit 1; }
grep -q "time since takeoff (h)" "$tmp/pos_fleet.svg" || { echo "FAIL: flights of hours are not in hours"; exit 1; }
# Box plots: "n=ok/total" above the frame, never on a box or its median.
/usr/bin/python3 - "$tmp"/box_*.svg <<'PY'
import re, sys
for path in sys.argv[1:]:
    svg = open(path).read()
    frame = re.search(r'<rect x="[-0-9.]+" y="([-0-9.]+)" width="[0-9.]+" height="[0-9.]+" fill="none" stroke="#333333"', svg)
    ns = [float(y) for y in re.findall(r'<text x="[-0-9.]+" y="([-0-9.]+)"[^>]*>n=\d+/\d+</text>', svg)]
    if not frame:
        sys.exit(f"FAIL: {path}: no frame")
    if not ns:
        # One count for every group: said once, in the subtitle.
        if not re.search(r'>[^<]*n=\d+/\d+ in every group<', svg):
            sys.exit(f"FAIL: {path}: no n= labels and no shared count in the subtitle")
        continue
    if max(ns) > float(frame.group(1)):
        sys.exit(f"FAIL: {path}: an n= label inside the frame (baseline {max(ns)}, frame top {frame.group(1)})")
PY
# The sorties drawn are the run's: the figure's count is the CSV's, its
# swaps are the sorties less one per vehicle.
/usr/bin/python3 - "$tmp" <<'PY'
import csv, re, sys
d = sys.argv[1]
fleet = {r["trial"]: r for r in csv.DictReader(open(f"{d}/fleet/results.csv", newline=""))}
cases = [("coverage_sorties", next(csv.DictReader(open(f"{d}/sorties/results.csv", newline=""))))]
for n in ("2", "4"):
    row = next(r for r in fleet.values() if r["algorithm"] == "parallel_line" and r["params"] == f"vehicles={n};partition=balanced")
    cases.append((f"coverage_fleet_{n}", row))
for name, row in cases:
    svg = open(f"{d}/{name}.svg").read()
    sorties, vehicles = int(row["sorties"]), int(row["vehicles"] or 1)
    if sorties <= vehicles:
        continue
    m = re.search(r">(\d+) sorties, total", svg)
    if not m or int(m.group(1)) != sorties:
        sys.exit(f"FAIL: {name}: {m and m.group(1)} sorties drawn, the CSV says {sorties}")
    m = re.search(r"base of battery swaps \((\d+) in all\)", svg)
    if not m or int(m.group(1)) != sorties - vehicles:
        sys.exit(f"FAIL: {name}: {m and m.group(1)} swaps marked, {sorties} sorties of {vehicles} vehicle(s) make {sorties - vehicles}")
PY
