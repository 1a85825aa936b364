#!/usr/bin/env bash
# Coverage trials that crash, hang or allocate stay in their trial (test
# hook debug_fault pattern, SARBENCH_DEBUG_PLANNERS=1, which asks for a
# worker process): SIGSEGV and abort() record `crash` with the signal,
# a hang past the experiment's time_limit_s records `timeout`, an
# allocation past memory_limit_mb records `memory`; every other trial
# finishes and equals a run without the faulty pattern; --isolate runs
# the built-in patterns in workers with the same results as threads.
set -u
sarbench="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export SARBENCH_DEBUG_PLANNERS=1
fail() { echo "FAIL: $*"; exit 1; }

python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
region = {"name": "field", "polygon": [[0, 0], [300, 0], [300, 200], [120, 260], [0, 200]],
          "no_fly": [[[140, 60], [180, 60], [180, 100], [140, 100]]], "home": {"x_m": 10, "y_m": 10}}
def experiment(name, faults, **limits):
    patterns = ["parallel_line"] + faults + ["spiral_long_edge_first", "expanding_square"]
    return dict({"name": name, "kind": "coverage", "seeds": 2, "regions": [region], "sweep_width_m": [20, 35],
                 "altitude_m": 40, "speed_m_s": 8, "patterns": patterns}, **limits)
bad = [experiment("segv", [{"name": "debug_fault", "params": {"mode": 1}}, {"name": "debug_fault", "params": {"mode": 2}}]),
       experiment("hang", [{"name": "debug_fault", "params": {"mode": 4}}], time_limit_s=0.3),
       experiment("alloc", [{"name": "debug_fault", "params": {"mode": 5, "allocate_mb": 4096}}], memory_limit_mb=128)]
good = [experiment(e["name"], [], **{k: e[k] for k in ("time_limit_s", "memory_limit_mb") if k in e}) for e in bad]
for name, exps in (("bad", bad), ("good", good)):
    json.dump({"format_version": 1, "name": name, "seed": 5, "experiments": exps}, open(f"{w}/{name}.json", "w"), indent=1)
PY

"$sarbench" run "$work/good.json" --out "$work/good" --jobs 2 -q >/dev/null 2>"$work/err" || fail "good run: $(cat "$work/err")"
"$sarbench" run "$work/bad.json" --out "$work/bad" --jobs 2 -q >/dev/null 2>"$work/err" || fail "bad run: $(cat "$work/err")"
grep -q "crash" "$work/err" || fail "the summary does not count the crashes: $(cat "$work/err")"
pgrep -f -- "__worker --scenario $work" >/dev/null && fail "workers left behind"

# --isolate: the thread run's results from worker processes.
plain="$(dirname "$0")/../../scenarios/thesis_coverage.json"
start=$(date +%s.%N)
"$sarbench" run "$plain" --out "$work/threads" -q >/dev/null 2>&1 || fail "thesis run"
mid=$(date +%s.%N)
"$sarbench" run "$plain" --out "$work/isolated" -q --isolate >/dev/null 2>&1 || fail "thesis run --isolate"
end=$(date +%s.%N)

python3 - "$work" "$start" "$mid" "$end" <<'PY' || exit 1
import csv, sys
w = sys.argv[1]
read = lambda p: list(csv.DictReader(open(p, newline="")))
timing = ("plan_time_ms",)
strip = lambda r, drop=timing: {k: v for k, v in r.items() if k not in drop}
bad, good = read(f"{w}/bad/results.csv"), read(f"{w}/good/results.csv")
key = lambda r: (r["experiment"], r["algorithm"], r["sweep_width_m"], r["seed_index"])
others = {key(r): strip(r, timing + ("trial", "seed")) for r in bad if r["algorithm"] != "debug_fault"}
ref = {key(r): strip(r, timing + ("trial", "seed")) for r in good}
assert others == ref, "the other patterns' trials changed"
assert all(r["status"] == "ok" for r in good), "a good trial failed"
expect = {("segv", "mode=1"): ("crash", "signal 11 (SIGSEGV)"), ("segv", "mode=2"): ("crash", "signal 6 (SIGABRT)"),
          ("hang", "mode=4"): ("timeout", "worker killed"), ("alloc", "mode=5"): ("memory", "")}
seen = {}
for r in bad:
    if r["algorithm"] != "debug_fault": continue
    mode = next(p for p in r["params"].split(";") if p.startswith("mode="))
    status, text = expect[(r["experiment"], mode)]
    assert r["status"] == status and text in r["error"], f"{r['experiment']} {mode}: {r['status']} {r['error']!r}"
    seen[mode] = seen.get(mode, 0) + 1
assert len(seen) == 4 and all(n == 4 for n in seen.values()), f"faults seen: {seen}"
threads, isolated = read(f"{w}/threads/results.csv"), read(f"{w}/isolated/results.csv")
assert [strip(r) for r in threads] == [strip(r) for r in isolated], "--isolate changed results"
t, i = float(sys.argv[3]) - float(sys.argv[2]), float(sys.argv[4]) - float(sys.argv[3])
print(f"{sum(seen.values())} faulty trials recorded {seen}; {len(others)} others unchanged; "
      f"thesis_coverage ({len(threads)} trials): threads {t:.2f} s, --isolate {i:.2f} s")
PY
echo "1 passed, 0 failed"
