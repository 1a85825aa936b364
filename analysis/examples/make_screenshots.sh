#!/bin/bash
# Screenshots of every figure type, as headless Chromium draws the SVGs
# `sarbench plot` writes, into docs/images/figures/ (the plots page,
# docs/analysis.md, shows them): coverage (one vehicle on battery sorties,
# a fleet on sorties, a prior, a hillshade), reach, box, success, POS,
# energy and height profiles over terrain.
# Usage: analysis/examples/make_screenshots.sh [BUILD_DIR]   (default: build)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build}
sarbench=$(cd "$build" && pwd)/sarbench
[ -x "$sarbench" ] || { echo "make_screenshots.sh: no sarbench in $build (build it first)" >&2; exit 2; }
command -v chromium >/dev/null || { echo "make_screenshots.sh: needs chromium (Debian package chromium)" >&2; exit 2; }
out=$root/docs/images/figures
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
first_trial() { /usr/bin/python3 "$here/first_trial.py" "$@"; }
run() {  # run NAME SCENARIO [ARGS...]
  local name=$1 scenario=$2
  shift 2
  (cd "$root" && "$sarbench" run "$scenario" --out "$tmp/$name" --force --save-paths --quiet "$@" >/dev/null 2>&1)
}
run rrt scenarios/thesis_rrt.json --save-trees
run sarenv scenarios/sarenv_medium.json --save-curves
run sorties scenarios/battery_sorties.json
run fleet scenarios/fleet_sweep.json --save-curves
run anytime scenarios/anytime_rrt_star.json --seeds 10
run davos tests/data/terrain/davos_slope.json

plot() {  # plot NAME ARGS...
  local name=$1
  shift
  "$sarbench" plot "$@" --out "$tmp/$name.svg"
}
plot coverage_sorties coverage "$tmp/sorties" --trial 0
plot coverage_fleet_sorties coverage "$tmp/fleet" \
  --trial "$(first_trial "$tmp/fleet/results.csv" algorithm=parallel_line params='vehicles=2;partition=balanced')"
plot coverage_prior coverage "$tmp/sarenv" --trial 5
# Davos: terrain following over its hillshade, its profile, and the
# constant height above home that flies into the slope.
follow=$(first_trial "$tmp/davos/results.csv" experiment=follow algorithm=parallel_line sweep_width_m=35 altitude_m=40)
plot coverage_terrain coverage "$tmp/davos" --trial "$follow"
plot profile_terrain profile "$tmp/davos" --trial "$follow"
plot profile_constant profile "$tmp/davos" --trial "$(first_trial "$tmp/davos/results.csv" experiment=constant status=terrain)"
plot reach reach "$tmp/rrt" --trial "$(first_trial "$tmp/rrt/results.csv" algorithm=rrt status=ok)"
plot box box "$tmp/fleet" --metric total_time_s
plot success success "$tmp/rrt" --log-x
plot pos pos "$tmp/fleet"
plot progress progress "$tmp/anytime"
"$sarbench" profiles --energy --svg "$tmp/energy.svg" >/dev/null
for svg in "$tmp"/*.svg; do
  name=$(basename "$svg" .svg)
  read -r w h < <(/usr/bin/python3 -c 'import re,sys; print(*re.search(r"<svg [^>]*width=\"(\d+)\" height=\"(\d+)\"", open(sys.argv[1]).read()).groups())' "$svg")
  chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --screenshot="$out/$name.png" \
    --window-size="$w,$h" "file://$svg" >/dev/null 2>&1
  echo "$out/$name.png"
done
