#!/usr/bin/env bash
# The same scenario gives the same results and paths in separate processes,
# with --jobs 1 and --jobs 2: every column but the timing one (plan_time_ms).
set -euo pipefail
sarbench="$1"
scenario="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$sarbench" run "$scenario" --out "$work/a" --jobs 1 --save-paths >/dev/null 2>&1
"$sarbench" run "$scenario" --out "$work/b" --jobs 2 --save-paths >/dev/null 2>&1
col=$(head -1 "$work/a/results.csv" | tr ',' '\n' | grep -nx plan_time_ms | cut -d: -f1)
strip() { python3 -c "
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
for r in rows: del r[int(sys.argv[2]) - 1]
csv.writer(sys.stdout, lineterminator='\n').writerows(rows)" "$1" "$col"; }
strip "$work/a/results.csv" >"$work/a.csv"
strip "$work/b/results.csv" >"$work/b.csv"
rows=$(($(wc -l <"$work/a.csv") - 1))
if ! cmp -s "$work/a.csv" "$work/b.csv"; then
  echo "FAIL: results differ between --jobs 1 and --jobs 2"; diff "$work/a.csv" "$work/b.csv" | head; exit 1
fi
if ! diff -r "$work/a/paths" "$work/b/paths" >/dev/null; then echo "FAIL: saved paths differ"; exit 1; fi
# Three shards, run in separate processes with different job counts, merged.
for k in 1 2 3; do
  "$sarbench" run "$scenario" --out "$work/shard$k" --shard "$k/3" --jobs $(( (k % 2) + 1 )) -q >/dev/null 2>&1 ||
    { echo "FAIL: shard $k/3"; exit 1; }
done
"$sarbench" merge "$work/shard1" "$work/shard2" "$work/shard3" --out "$work/merged" 2>/dev/null || { echo "FAIL: merge"; exit 1; }
strip "$work/merged/results.csv" >"$work/m.csv"
if ! cmp -s "$work/a.csv" "$work/m.csv"; then
  echo "FAIL: merged shards differ from a single run"; diff "$work/a.csv" "$work/m.csv" | head; exit 1
fi
echo "$rows rows and $(ls "$work/a/paths" | wc -l) paths identical across processes, --jobs 1/2 and 3 merged shards"
echo "1 passed, 0 failed"
