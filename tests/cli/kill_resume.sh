#!/usr/bin/env bash
# Kill a run with SIGKILL at many random moments, resume it each time, and
# check the final results.csv equals an uninterrupted run's in every
# non-timing column: no duplicate, missing or torn row.
set -u
sarbench="$1"
scenario="$2"
min_kills="${3:-20}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$sarbench" run "$scenario" --out "$work/reference" --jobs 2 -q >/dev/null 2>&1 || { echo "FAIL: reference run"; exit 1; }

out="$work/killed"
kills=0
attempts=0
RANDOM=12345
while [ ! -f "$out/results.csv" ] && [ "$attempts" -lt 400 ]; do
  attempts=$((attempts + 1))
  if [ -f "$out/manifest.json" ]; then mode=(--resume); else mode=(--force); fi
  "$sarbench" run "$scenario" --out "$out" --jobs 2 -q "${mode[@]}" >/dev/null 2>"$work/stderr" &
  pid=$!
  # A random moment between 20 and 400 ms into the run.
  sleep "0.$(printf "%03d" $((20 + RANDOM % 230)))"
  if kill -KILL "$pid" 2>/dev/null; then
    wait "$pid" 2>/dev/null
    kills=$((kills + 1))
  else
    wait "$pid"
    rc=$?
    if [ "$rc" -ne 0 ]; then echo "FAIL: run exited $rc: $(cat "$work/stderr")"; exit 1; fi
  fi
  # Once enough kills happened let the run finish.
  if [ "$kills" -ge "$min_kills" ] && [ ! -f "$out/results.csv" ]; then
    "$sarbench" run "$scenario" --out "$out" --jobs 2 -q --resume >/dev/null 2>"$work/stderr" ||
      { echo "FAIL: final resume: $(cat "$work/stderr")"; exit 1; }
  fi
done
[ "$kills" -ge "$min_kills" ] || { echo "FAIL: only $kills kills landed before the run finished"; exit 1; }

python3 - "$work/reference/results.csv" "$out/results.csv" <<'PY'
import csv, sys
ref = list(csv.reader(open(sys.argv[1], newline="")))
got = list(csv.reader(open(sys.argv[2], newline="")))
timing = ref[0].index("plan_time_ms")
strip = lambda rows: [r[:timing] + r[timing + 1:] for r in rows]
trials = [int(r[1]) for r in got[1:]]
assert trials == list(range(len(ref) - 1)), "trial column is not 0..n-1 exactly once, in order"
assert all(len(r) == len(ref[0]) for r in got), "a row has the wrong number of fields (torn?)"
assert strip(ref) == strip(got), "non-timing columns differ from the uninterrupted run"
print(f"{len(got) - 1} rows identical to the uninterrupted run")
PY
rc=$?
[ "$rc" -eq 0 ] || exit 1
echo "$kills SIGKILLs, resumed each time"
echo "1 passed, 0 failed"
