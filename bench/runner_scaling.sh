#!/usr/bin/env bash
# The runner at scale: a 10^5-trial coverage sweep with --jobs 1 and
# --jobs 2, reporting throughput (rows/s), the speed-up and peak RSS.
# Usage: bench/runner_scaling.sh [build/sarbench]
set -euo pipefail
sarbench="${1:-build/sarbench}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }
# 25 region sizes x 10 sweep widths x 2 altitudes x 4 speeds x 5 patterns x 10 seeds = 100000 trials.
cat >"$work/sweep.json" <<'JSON'
{ "format_version": 1, "name": "scale", "seed": 1, "experiments": [ { "name": "scale", "kind": "coverage",
  "regions": [ { "name": "r", "length_m": [300, 400, 500, 600, 700], "breadth_m": [100, 150, 200, 250, 300] } ],
  "sweep_width_m": [10, 12, 14, 16, 18, 20, 22, 24, 26, 28], "altitude_m": [25, 40], "speed_m_s": [5, 8, 10, 12],
  "patterns": ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first", "expanding_square"],
  "seeds": 10 } ] }
JSON
"$sarbench" plan "$work/sweep.json" | grep trials
declare -A secs rss
for jobs in 1 2; do
  /usr/bin/time -f "%e %M" -o "$work/time$jobs" "$sarbench" run "$work/sweep.json" --out "$work/out$jobs" --jobs "$jobs" -q >/dev/null 2>&1
  read -r secs[$jobs] rss[$jobs] <"$work/time$jobs"
  rows=$(($(wc -l <"$work/out$jobs/results.csv") - 1))
  echo "jobs $jobs: $rows rows in ${secs[$jobs]} s = $(python3 -c "print(round($rows / ${secs[$jobs]}))") rows/s, peak RSS $((rss[$jobs] / 1024)) MB"
done
python3 -c "print(f'speed-up --jobs 2 / --jobs 1: {${secs[1]} / ${secs[2]}:.2f}x')"
