#!/usr/bin/env bash
# One SIGTERM (or SIGINT) to a run whose last trial is a long coverage trial
# (greedy_lookahead, several seconds, on a runner thread) stops it within
# 2 s (exit 143 / 130) without waiting for that trial: the rows already
# written are whole and kept, the manifest says "interrupted", and --resume
# completes the run to the same results as an uninterrupted one (every
# column but plan_time_ms).
set -u
sarbench="$1"
scenario="$2"  # tests/data/sigterm_long.json: fast trials, then one long one
work="$(mktemp -d)"
pid=""
trap '[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
now() { date +%s.%N; }

t0=$(now)
"$sarbench" run "$scenario" --out "$work/ref" --jobs 2 -q >/dev/null 2>"$work/err" || fail "reference run: $(cat "$work/err")"
ref_s=$(python3 -c "print(f'{$(now) - $t0:.1f}')")
echo "uninterrupted run: ${ref_s} s"
python3 -c "import sys; sys.exit(0 if $ref_s > 3.0 else 1)" || fail "the long trial took only ${ref_s} s; make it longer"

for sig in TERM INT; do
  out="$work/$sig"
  "$sarbench" run "$scenario" --out "$out" --jobs 2 -q >/dev/null 2>"$work/err" &
  pid=$!
  # The signal once a fast trial's row is written (however loaded the
  # machine), while the long trial runs.
  for _ in $(seq 600); do
    [ -f "$out/results.csv.partial" ] && [ "$(wc -l <"$out/results.csv.partial")" -ge 2 ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.05
  done
  sleep 0.2
  kill -0 "$pid" 2>/dev/null || fail "SIG$sig: the run ended before the signal"
  t0=$(now)
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  pid=""
  took=$(python3 -c "print(f'{$(now) - $t0:.2f}')")
  want=$([ "$sig" = TERM ] && echo 143 || echo 130)
  [ "$rc" -eq "$want" ] || fail "SIG$sig: exit $rc, expected $want: $(cat "$work/err")"
  python3 -c "import sys; sys.exit(0 if $took < 2.0 else 1)" || fail "SIG$sig: the run took ${took} s to stop"
  grep -q '"status": "interrupted"' "$out/manifest.json" || fail "SIG$sig: the manifest does not say interrupted"
  [ -f "$out/results.csv" ] && fail "SIG$sig: results.csv written for an interrupted run"
  kept=$(($(wc -l <"$out/results.csv.partial") - 1))
  [ "$kept" -ge 1 ] || fail "SIG$sig: no row kept (the fast trials had finished)"
  grep -q "interrupted" "$work/err" || fail "SIG$sig: no message: $(cat "$work/err")"
  "$sarbench" run "$scenario" --out "$out" --jobs 2 -q --resume >/dev/null 2>"$work/err" ||
    fail "SIG$sig: --resume: $(cat "$work/err")"
  python3 - "$work/ref/results.csv" "$out/results.csv" <<'PY' || fail "SIG$sig and --resume: results differ from the uninterrupted run"
import csv, sys
ref = list(csv.reader(open(sys.argv[1], newline="")))
got = list(csv.reader(open(sys.argv[2], newline="")))
t = ref[0].index("plan_time_ms")
strip = lambda rows: [r[:t] + r[t + 1:] for r in rows]
sys.exit(0 if strip(ref) == strip(got) else 1)
PY
  grep -q '"status": "complete"' "$out/manifest.json" || fail "SIG$sig: the resumed manifest does not say complete"
  echo "SIG$sig: exit $rc after ${took} s, $kept row(s) kept, --resume identical"
done
echo "1 passed, 0 failed"
