#!/usr/bin/env bash
# sarbench merge at scale: 16 shards of a 10^6-trial coverage sweep (and of
# a 10^5 one, to show that memory does not grow with the rows), timed with
# peak RSS; also the bytes per CSV row.
# Usage: bench/merge_scaling.sh [build/sarbench] [SHARDS]
set -euo pipefail
sarbench="${1:-build/sarbench}"
n="${2:-16}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (Debian package 'time')" >&2; exit 2; }
# 25 region sizes x 10 sweep widths x 2 altitudes x 4 speeds x 5 patterns x seeds.
cat >"$work/sweep.json" <<'JSON'
{ "format_version": 1, "name": "merge_scale", "seed": 1, "experiments": [ { "name": "scale", "kind": "coverage",
  "regions": [ { "name": "r", "length_m": [300, 400, 500, 600, 700], "breadth_m": [100, 150, 200, 250, 300] } ],
  "sweep_width_m": [10, 12, 14, 16, 18, 20, 22, 24, 26, 28], "altitude_m": [25, 40], "speed_m_s": [5, 8, 10, 12],
  "patterns": ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first", "expanding_square"],
  "seeds": 1 } ] }
JSON
for seeds in 10 100; do
  rows=$((10000 * seeds))
  start=$(date +%s.%N)
  for k in $(seq 1 "$n"); do
    "$sarbench" run "$work/sweep.json" --seeds "$seeds" --shard "$k/$n" --jobs 2 -q --out "$work/$seeds/shard-$k" >/dev/null 2>&1
  done
  end=$(date +%s.%N)
  /usr/bin/time -f "%e %M" -o "$work/time$seeds" "$sarbench" merge $(seq -f "$work/$seeds/shard-%g" 1 "$n") \
    --out "$work/$seeds/merged" 2>/dev/null
  read -r secs rss <"$work/time$seeds"
  bytes=$(stat -c %s "$work/$seeds/merged/results.csv")
  got=$(($(wc -l <"$work/$seeds/merged/results.csv") - 1))
  [ "$got" -eq "$rows" ] || { echo "merged $got rows, expected $rows" >&2; exit 1; }
  echo "$rows rows in $n shards: shards run in $(python3 -c "print(f'{$end - $start:.1f}')") s ($(python3 -c "print(round($rows / ($end - $start)))") rows/s, --jobs 2);" \
    "merge $secs s ($(python3 -c "print(round($rows / max($secs, 0.01)))") rows/s), peak RSS $((rss / 1024)) MB;" \
    "results.csv $((bytes / 1048576)) MiB = $((bytes / rows)) bytes/row"
done
