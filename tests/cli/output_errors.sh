#!/usr/bin/env bash
# An unwritable output directory and a full disk (a file-size limit) give a
# clear error and exit code 1, and leave the rows already written intact and
# resumable.
set -u
sarbench="$1"
scenario="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail=0

# 1. The output directory cannot be created: its parent is a regular file.
touch "$work/not_a_dir"
"$sarbench" run "$scenario" --out "$work/not_a_dir/results" -q >/dev/null 2>"$work/err"
rc=$?
# (The scenario's speed of 15 m/s is above the profile's 12: a warning line.)
if [ "$rc" -ne 1 ] || [ "$(grep -vc "warning:" "$work/err")" -ne 1 ] || ! grep -q "not_a_dir" "$work/err"; then
  echo "FAIL unwritable directory: exit $rc: $(cat "$work/err")"; fail=1
fi
# 2. A directory in a read-only place (/proc refuses new entries even to root).
"$sarbench" run "$scenario" --out /proc/sarbench_results -q >/dev/null 2>"$work/err"
rc=$?
if [ "$rc" -ne 1 ] || ! grep -q "/proc/sarbench_results" "$work/err"; then
  echo "FAIL read-only location: exit $rc: $(cat "$work/err")"; fail=1
fi

# 3. Full disk: a 64 KiB file-size limit stops the CSV part-way.
"$sarbench" run "$scenario" --out "$work/reference" -q >/dev/null 2>&1
(ulimit -f 64; "$sarbench" run "$scenario" --out "$work/full" -q --jobs 2 >/dev/null 2>"$work/err")
rc=$?
if [ "$rc" -ne 1 ] || ! grep -q "cannot write" "$work/err"; then
  echo "FAIL full disk: exit $rc: $(cat "$work/err")"; fail=1
fi
if [ ! -f "$work/full/results.csv.partial" ] || [ -f "$work/full/results.csv" ]; then
  echo "FAIL full disk: the partial file should be kept and not renamed"; fail=1
fi
# The rows that were written are whole and resumable.
"$sarbench" run "$scenario" --out "$work/full" -q --resume >/dev/null 2>"$work/err" ||
  { echo "FAIL resume after full disk: $(cat "$work/err")"; fail=1; }
python3 - "$work/reference/results.csv" "$work/full/results.csv" <<'PY' || fail=1
import csv, sys
ref = list(csv.reader(open(sys.argv[1], newline="")))
got = list(csv.reader(open(sys.argv[2], newline="")))
t = ref[0].index("plan_time_ms")
same = [r[:t] + r[t + 1:] for r in ref] == [r[:t] + r[t + 1:] for r in got]
print(f"after the full disk and resume: {len(got) - 1} rows, identical to an uninterrupted run: {same}")
sys.exit(0 if same else 1)
PY
[ "$fail" -eq 0 ] && echo "1 passed, 0 failed"
exit $fail
