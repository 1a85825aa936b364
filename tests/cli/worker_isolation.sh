#!/usr/bin/env bash
# Isolation of trials run in worker processes (test hook debug_fault,
# SARBENCH_DEBUG_PLANNERS=1): a planner that segfaults, aborts, throws a
# non-std exception, hangs past its time limit or allocates past
# memory_limit_mb gives its trial `crash` (signal in `error`), `timeout` or
# `memory`; the run goes on; every other trial equals a run without the
# faulty planners; --jobs 1 equals --jobs 2; the OMPL export maps the
# statuses; no worker process is left behind.
set -u
sarbench="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export SARBENCH_DEBUG_PLANNERS=1
fail() { echo "FAIL: $*"; exit 1; }

write_scenario() {  # $1 file, $2 1 = with the faulty planners
  python3 - "$1" "$2" <<'PY'
import json, sys
good = [{"name": "rrt", "max_iterations": 5000},
        {"name": "ompl_rrt_connect", "params": {"step": 5}, "max_iterations": 20000}]
bad = [{"name": "debug_fault", "params": {"mode": 1, "fault_every": 2}},
       {"name": "debug_fault", "params": {"mode": 2, "fault_every": 2}},
       {"name": "debug_fault", "params": {"mode": 3, "fault_every": 2}},
       {"name": "debug_fault", "params": {"mode": 4, "fault_every": 3}, "time_limit_s": 0.2},
       {"name": "debug_fault", "params": {"mode": 5, "fault_every": 2, "allocate_mb": 2048}, "memory_limit_mb": 64}]
planners = good[:1] + (bad if sys.argv[2] == "1" else []) + good[1:]
json.dump({"format_version": 1, "name": "isolation", "seed": 7, "experiments": [{
    "name": "w", "kind": "reach", "seeds": 6, "world": {"preset": "thesis"},
    "start": [80, 78, 5], "goal": [7, 50, 20], "goal_tolerance_m": 3, "planners": planners}]},
    open(sys.argv[1], "w"), indent=1)
PY
}
write_scenario "$work/bad.json" 1
write_scenario "$work/good.json" 0

leftovers() {  # worker processes of this test's runs
  pgrep -f -- "__worker --scenario $work" || true
}

"$sarbench" run "$work/good.json" --out "$work/good" --jobs 2 -q >/dev/null 2>"$work/err" || fail "good run: $(cat "$work/err")"
"$sarbench" run "$work/bad.json" --out "$work/bad1" --jobs 1 -q >/dev/null 2>"$work/err" || fail "bad run --jobs 1: $(cat "$work/err")"
[ -z "$(leftovers)" ] || fail "workers left after --jobs 1: $(leftovers)"
"$sarbench" run "$work/bad.json" --out "$work/bad2" --jobs 2 -q --save-paths >/dev/null 2>"$work/err" || fail "bad run --jobs 2: $(cat "$work/err")"
[ -z "$(leftovers)" ] || fail "workers left after --jobs 2: $(leftovers)"
grep -q "crash, .* memory" "$work/err" || fail "the summary line does not count crash and memory: $(cat "$work/err")"

python3 - "$work" <<'PY' || exit 1
import csv, sys, os
w = sys.argv[1]
read = lambda p: list(csv.DictReader(open(p, newline="")))
good, bad1, bad2 = read(f"{w}/good/results.csv"), read(f"{w}/bad1/results.csv"), read(f"{w}/bad2/results.csv")
strip = lambda r, drop=("plan_time_ms",): {k: v for k, v in r.items() if k not in drop}
assert [strip(r) for r in bad1] == [strip(r) for r in bad2], "--jobs 1 and --jobs 2 differ"
key = lambda r: (r["algorithm"], r["params"], r["seed_index"])
others = {key(r): strip(r, ("plan_time_ms", "trial")) for r in bad1 if r["algorithm"] != "debug_fault"}
ref = {key(r): strip(r, ("plan_time_ms", "trial")) for r in good}
assert others == ref, "trials of the other planners changed"
expect = {"mode=1": ("crash", "signal 11 (SIGSEGV)"), "mode=2": ("crash", "signal 6 (SIGABRT)"),
          "mode=3": ("crash", "signal 6 (SIGABRT)"), "mode=4": ("timeout", "worker killed"),
          "mode=5": ("memory", "memory_limit_mb")}
seen = {}
for r in bad1:
    if r["algorithm"] != "debug_fault": continue
    mode = next(p for p in r["params"].split(";") if p.startswith("mode="))
    every = int(next(p for p in r["params"].split(";") if p.startswith("fault_every=")).split("=")[1])
    if int(r["seed"]) % every == 0:
        status, text = expect[mode]
        assert r["status"] == status and text in r["error"], f"{r['params']} seed {r['seed']}: {r['status']} {r['error']!r}"
        seen[mode] = seen.get(mode, 0) + 1
    else:
        assert r["status"] in ("ok", "failed"), f"{r['params']}: unexpected {r['status']} {r['error']!r}"
assert sorted(seen) == sorted(expect), f"not every fault happened: {seen}"
paths = set(os.listdir(f"{w}/bad2/paths"))
want = {f"{r['trial']}.csv" for r in bad2 if r["status"] == "ok"}
assert paths == want, "saved paths do not match the ok trials"
print(f"{sum(seen.values())} faulty trials recorded ({seen}); {len(others)} other trials unchanged; --jobs 1 == --jobs 2")
PY

# The OMPL export: crash -> Crash (7), timeout -> Timeout (4), memory -> Unknown status (8).
"$sarbench" export ompl "$work/bad1" --out "$work/bad.log" 2>"$work/err" || fail "export: $(cat "$work/err")"
python3 - "$work/bad1/results.csv" "$work/bad.log" <<'PY' || exit 1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
log = open(sys.argv[2]).read()
assert "Crash" in log and "Timeout" in log, "the status enum is missing"
want = {"crash": "7", "timeout": "4", "memory": "8"}
# A run line is "time; solved; status; ...; ".
statuses = [line.split("; ")[2] for line in log.splitlines() if line.count("; ") >= 3 and line.endswith("; ")]
got = {}
for s in statuses: got[s] = got.get(s, 0) + 1
counts = {}
for r in rows:
    if r["status"] in want: counts[want[r["status"]]] = counts.get(want[r["status"]], 0) + 1
for v, n in counts.items():
    assert got.get(v, 0) >= n, f"status value {v}: {got.get(v, 0)} runs, expected at least {n} ({got})"
print(f"OMPL export statuses {got}")
PY
[ -z "$(leftovers)" ] || fail "workers left: $(leftovers)"
echo "1 passed, 0 failed"
