#!/usr/bin/env bash
# OMPL trials in worker processes under signals, against an uninterrupted
# --jobs 1 run (every column but plan_time_ms):
#  - SIGKILL of the parent mid-run: no worker survives it; --resume completes
#    the run identically;
#  - SIGKILL of a worker mid-run: the run goes on (the trial is retried in a
#    fresh worker), exits 0 and is identical, no zombie child meanwhile;
#  - SIGINT: in-flight trials abandoned, exit 130, no worker left; --resume
#    completes it identically.
set -u
sarbench="$1"
scenario="$2"  # OMPL planners (bench/thesis_ompl.json)
seeds="${3:-150}"
work="$(mktemp -d)"
pid=""
trap '[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
workers_of() { pgrep -f -- "__worker .*--out $work/$1" || true; }
same() {  # $1 results dir
  python3 - "$work/ref/results.csv" "$work/$1/results.csv" <<'PY'
import csv, sys
ref = list(csv.reader(open(sys.argv[1], newline="")))
got = list(csv.reader(open(sys.argv[2], newline="")))
t = ref[0].index("plan_time_ms")
strip = lambda rows: [r[:t] + r[t + 1:] for r in rows]
sys.exit(0 if strip(ref) == strip(got) else 1)
PY
}
run() { "$sarbench" run "$scenario" --seeds "$seeds" -q "$@"; }  # foreground only: $! of a function is a subshell

run --out "$work/ref" --jobs 1 >/dev/null 2>"$work/err" || fail "reference run: $(cat "$work/err")"

# 1. SIGKILL the parent once its workers are busy.
"$sarbench" run "$scenario" --seeds "$seeds" -q --out "$work/kp" --jobs 2 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do [ -n "$(workers_of kp)" ] && break; sleep 0.02; done
sleep 0.2
[ -f "$work/kp/results.csv" ] && fail "the run finished before the kill; raise the seeds"
kill -KILL "$pid"; wait "$pid" 2>/dev/null
for _ in $(seq 50); do [ -z "$(workers_of kp)" ] && break; sleep 0.02; done
[ -z "$(workers_of kp)" ] || fail "workers outlived a SIGKILLed parent: $(workers_of kp)"
run --out "$work/kp" --jobs 2 --resume >/dev/null 2>"$work/err" || fail "resume after SIGKILL: $(cat "$work/err")"
same kp || fail "SIGKILL of the parent and --resume: results differ"
[ -z "$(workers_of kp)" ] || fail "workers left after the resumed run"
echo "SIGKILL of the parent: no worker left, resumed identically"

# 2. SIGKILL one worker mid-run.
"$sarbench" run "$scenario" --seeds "$seeds" -q --out "$work/kw" --jobs 2 >/dev/null 2>"$work/err" &
pid=$!
victim=""
for _ in $(seq 200); do victim=$(workers_of kw | head -1); [ -n "$victim" ] && break; sleep 0.02; done
[ -n "$victim" ] || fail "no worker process appeared"
sleep 0.2
kill -0 "$pid" 2>/dev/null || fail "the run finished before the worker kill; raise the seeds"
kill -KILL "$victim" || fail "the worker was gone before the kill"
sleep 0.3
if kill -0 "$pid" 2>/dev/null; then
  zombies=$(ps -o stat= --ppid "$pid" | grep -c '^Z' || true)
  [ "$zombies" -eq 0 ] || fail "$zombies zombie worker(s) under the running parent"
fi
wait "$pid" || fail "run with a killed worker exited $?: $(cat "$work/err")"
same kw || fail "a killed worker changed the results"
[ -z "$(workers_of kw)" ] || fail "workers left after the run"
echo "SIGKILL of a worker: run continued, identical, no zombie"

# 3. SIGINT: abandon in-flight trials, exit 130, then resume.
"$sarbench" run "$scenario" --seeds "$seeds" -q --out "$work/si" --jobs 2 >/dev/null 2>"$work/err" &
pid=$!
for _ in $(seq 100); do [ -n "$(workers_of si)" ] && break; sleep 0.02; done
sleep 0.2
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || fail "SIGINT: exit $rc, expected 130: $(cat "$work/err")"
[ -z "$(workers_of si)" ] || fail "workers left after SIGINT: $(workers_of si)"
grep -q '"interrupted"' "$work/si/manifest.json" || fail "manifest does not say interrupted"
run --out "$work/si" --jobs 2 --resume >/dev/null 2>"$work/err" || fail "resume after SIGINT: $(cat "$work/err")"
same si || fail "SIGINT and --resume: results differ"
echo "SIGINT: exit 130, no worker left, resumed identically"
echo "1 passed, 0 failed"
