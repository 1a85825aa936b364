#!/usr/bin/env bash
# compare as CI uses it: a run interrupted and resumed against one run
# straight through has the same deterministic columns and different wall
# clocks: exit 0 (timing is compared only with --timing); a 10 % change
# in a deterministic column of one trial: exit 1.
set -u
sarbench="$1"
scenario="$2"  # tests/data/resume_reach.json (a second or so of reach trials)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0
"$sarbench" run "$scenario" --out "$work/a" --jobs 2 -q >/dev/null 2>&1 || { echo "FAIL: run a"; exit 1; }
# The second run killed (SIGKILL) early on, then resumed.
killed=0
for attempt in 1 2 3 4 5 6 7 8 9 10; do
  rm -rf "$work/b"
  "$sarbench" run "$scenario" --out "$work/b" --jobs 2 -q >/dev/null 2>&1 &
  pid=$!
  sleep "0.$((10 + attempt * 5))"
  if kill -KILL "$pid" 2>/dev/null; then wait "$pid" 2>/dev/null; killed=1; break; fi
  wait "$pid"
done
[ "$killed" = 1 ] || { echo "FAIL: no kill landed before the run finished"; exit 1; }
"$sarbench" run "$scenario" --out "$work/b" --resume -q >/dev/null 2>&1 || { echo "FAIL: resume"; exit 1; }
rows=$(($(wc -l <"$work/a/results.csv") - 1))
[ "$(($(wc -l <"$work/b/results.csv") - 1))" = "$rows" ] || { echo "FAIL: the resumed run has not every row"; fail=1; }
"$sarbench" compare "$work/a" "$work/b" >"$work/cmp.md"
rc=$?
[ "$rc" = 0 ] || { echo "FAIL: resumed against straight through: exit $rc"; cat "$work/cmp.md"; fail=1; }
grep -q "timing metrics not compared" "$work/cmp.md" || { echo "FAIL: the report does not say timing was not compared"; fail=1; }
# 10 % on one trial's path length (the first that has one).
/usr/bin/python3 - "$work/b/results.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
i = rows[0].index("path_length_m")
r = next(r for r in rows[1:] if r[i])
r[i] = repr(1.1 * float(r[i]))
csv.writer(open(sys.argv[1], "w", newline=""), lineterminator="\n").writerows(rows)
PY
"$sarbench" compare "$work/a" "$work/b" >"$work/cmp2.md"
rc=$?
[ "$rc" = 1 ] || { echo "FAIL: a 10 % path-length change: exit $rc"; fail=1; }
grep -q "+10.0 %" "$work/cmp2.md" || { echo "FAIL: the change is not reported as +10.0 %"; fail=1; }
# Timing asked for, few seeds per group: "not enough runs", no verdict.
"$sarbench" compare "$work/a" "$work/a" --timing >"$work/cmp3.md" || { echo "FAIL: --timing on the same run"; fail=1; }
[ "$fail" = 0 ] && echo "ok: compare of a resumed run exits 0, a 10 % change exits 1"
exit "$fail"
