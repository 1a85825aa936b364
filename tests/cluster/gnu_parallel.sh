#!/usr/bin/env bash
# experiments/cluster/gnu_parallel.sh under Debian's GNU parallel: 4 shards
# of a sweep (with --seeds, passed to every shard), merged, equal a single
# run in every non-timing column; running the script again (every shard
# complete) exits 0 and gives the same merge.
# Usage: gnu_parallel.sh SARBENCH SOURCE_DIR
set -uo pipefail
sarbench="$(realpath "$1")"
src="$(realpath "$2")"
command -v parallel >/dev/null 2>&1 || { echo "SKIPPED: GNU parallel not installed (Debian package parallel)"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scenario="$src/scenarios/coverage_sweep.json"
export SARBENCH="$sarbench"
# parallel's citation notice must not wait for a terminal.
export HOME="$work"
mkdir -p "$work/.parallel" && touch "$work/.parallel/will-cite"
run_script() { bash "$src/experiments/cluster/gnu_parallel.sh" "$scenario" "$work/out" 4 --seeds 2 </dev/null >"$work/log" 2>&1; }
run_script || { rc=$?; cat "$work/log"; fail "gnu_parallel.sh exited $rc"; }
"$sarbench" run "$scenario" --seeds 2 --out "$work/single" --jobs 2 -q >/dev/null 2>&1 || fail "single run"
strip() {
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
t = rows[0].index("plan_time_ms")
csv.writer(sys.stdout, lineterminator="\n").writerows(r[:t] + r[t + 1:] for r in rows)
PY
}
for k in 1 2 3 4; do
  grep -q "\"shard\": \"$k/4\"" "$work/out/shard-$k/manifest.json" || fail "no shard $k/4 in $work/out/shard-$k"
done
strip "$work/single/results.csv" >"$work/single.csv"
strip "$work/out/merged/results.csv" >"$work/merged.csv" || fail "no merged results"
cmp -s "$work/single.csv" "$work/merged.csv" || { diff "$work/single.csv" "$work/merged.csv" | head; fail "merged shards differ from the single run"; }
echo "4 shards through GNU parallel: $(($(wc -l <"$work/single.csv") - 1)) rows identical to the single run"
run_script || { rc=$?; cat "$work/log"; fail "rerunning gnu_parallel.sh on finished shards exited $rc"; }
grep -q "already complete" "$work/log" || fail "the rerun did not report finished shards"
strip "$work/out/merged/results.csv" >"$work/merged2.csv"
cmp -s "$work/single.csv" "$work/merged2.csv" || fail "the rerun's merge differs"
echo "rerun: every shard already complete, merge identical"
echo "1 passed, 0 failed"
