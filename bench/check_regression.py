#!/usr/bin/python3
"""Benchmark regression checker for sarbench (python3 standard library only).

Two metrics, each with its own committed baseline:

  --metric instructions (CI's): the instructions one iteration of each
    benchmark executes, counted by valgrind's callgrind between the
    benchmark loop's start and end (the warm iterations of 3 repetitions,
    the least). The count does not depend on the machine's speed, its load
    or its CPU model, only on the code and the toolchain (Debian 12's), so
    a small threshold holds on any CI runner. Baseline:
    bench/baseline_instructions.json.
  --metric time: medians of cpu_time over repetitions, divided by
    BM_Calibration from the same program run, so that a faster or busier
    machine scales them all alike. Ratios between kernels still move with
    the CPU model (division and square-root latency, caches), so this
    baseline holds only on the machine it was measured on. Baseline:
    bench/baseline.json.

A figure that grows by more than the threshold (default 30 %) over the
committed baseline fails the check, as does a benchmark missing from the new
run; new benchmarks are reported for information. With --metric time `run`
repeats the selection (up to --attempts times) while it fails and keeps
each figure's best attempt: load from other processes comes and goes, a
regression stays.

  check_regression.py run     [--metric instructions|time] [--build-dir build] [--baseline FILE]
  check_regression.py compare BASE.json NEW.json   (google-benchmark output or baseline files)
  check_regression.py update  [--metric instructions|time] [--build-dir build] [--baseline FILE]

Exit codes: 0 no regression, 1 regression or missing benchmark, 2 bad input.
"""

import argparse
import datetime
import io
import json
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile

CALIBRATION = "BM_Calibration"
BASELINE_FORMAT = "sarbench-bench-baseline"
DEFAULT_THRESHOLD = 0.30

# The CI selection: short, CPU-bound benchmarks of our own code (no OMPL
# internals, nothing whose working set exceeds the caches a neighbouring
# process shares: with more runnable processes than cores, the 10^5-point
# nearest-neighbour index, 3.2 MB, is refetched after every time slice and
# read +50-58 % while the 16384-point one moved +4-7 %), one per concern,
# single-threaded but for the runner's:
# a whole sweep of distinct configurations run into a temporary directory
# at --jobs 1 and 2, measured in process CPU time (every thread's), which
# does not depend on how many cores are free. Each program also runs
# BM_Calibration. Program -> filter regex.
SELECTION = {
    "bench_coverage": r"^(BM_Calibration|BM_ThesisRegion/[01]|BM_ThesisRegionEnergy/[01]|BM_TenKmRegion/0|BM_BestDirection/100/0|BM_CoverageFigures10k|BM_BalancedPartition/8|BM_SarenvCircleSpiral)$",
    "bench_reach": r"^(BM_Calibration|BM_MotionValid/0|BM_NearestNeighbor/16384/0|BM_TreeIterations/0/0|BM_Solve/0/3)$",
    "bench_runner": r"^(BM_Calibration|BM_RunnerDistinctCpu/[12]/process_time)$",
}
REPETITIONS = 9
MIN_TIME_S = 0.05
BASELINE_FILES = {"time": "baseline.json", "instructions": "baseline_instructions.json"}
# callgrind cuts its profile into parts at these two calls: the part that
# ends where the loop ends holds the loop's iterations and nothing else.
LOOP_START = "benchmark::State::StartKeepRunning()"
LOOP_END = "benchmark::State::FinishKeepRunning()"
COUNT_REPETITIONS = 3

_UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


class InputError(Exception):
    pass


def _median(values):
    values = sorted(values)
    n = len(values)
    return values[n // 2] if n % 2 else 0.5 * (values[n // 2 - 1] + values[n // 2])


def medians_ns(gbench):
    """Median cpu_time in ns per benchmark of one google-benchmark JSON output:
    the 'median' aggregate when present, else the median of the iterations."""
    runs, aggregates = {}, {}
    for b in gbench.get("benchmarks", []):
        if "error_occurred" in b and b["error_occurred"]:
            continue
        name = b.get("run_name", b["name"])
        t = float(b["cpu_time"]) * _UNIT_NS[b.get("time_unit", "ns")]
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                aggregates[name] = t
        else:
            runs.setdefault(name, []).append(t)
    out = {name: _median(ts) for name, ts in runs.items()}
    out.update(aggregates)
    return out


def normalise(gbench, source):
    """Benchmark name -> median cpu_time / median BM_Calibration cpu_time."""
    med = medians_ns(gbench)
    if CALIBRATION not in med or med[CALIBRATION] <= 0:
        raise InputError(f"{source}: no {CALIBRATION} result to normalise by")
    cal = med[CALIBRATION]
    return {name: t / cal for name, t in med.items() if name != CALIBRATION}


def load_figures(path):
    """Normalised figures from a baseline file or a google-benchmark output."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: {e}") from e
    if data.get("format") == BASELINE_FORMAT:
        return {k: float(v) for k, v in data["benchmarks"].items()}
    if isinstance(data.get("benchmarks"), list):
        return normalise(data, path)
    raise InputError(f"{path}: neither a baseline nor google-benchmark JSON output")


def compare(base, new, threshold, out=sys.stdout):
    """Prints one line per benchmark; returns the exit code."""
    failed = False
    for name in sorted(base):
        if name not in new:
            print(f"MISSING     {name}: in the baseline, not in the new run", file=out)
            failed = True
            continue
        ratio = new[name] / base[name]
        change = f"{(ratio - 1) * 100:+.1f} %"
        if ratio > 1 + threshold:
            print(f"REGRESSION  {name}: {change} ({base[name]:.4g} -> {new[name]:.4g})", file=out)
            failed = True
        elif ratio < 1 / (1 + threshold):
            print(f"faster      {name}: {change}; refresh the baseline with 'update' if intended", file=out)
        else:
            print(f"ok          {name}: {change}", file=out)
    for name in sorted(set(new) - set(base)):
        print(f"new         {name}: not in the baseline (info)", file=out)
    verdict = "FAIL" if failed else "PASS"
    print(f"{verdict}: {len(base)} baseline benchmarks, threshold {threshold * 100:.0f} %", file=out)
    return 1 if failed else 0


def run_selection(build_dir, json_dir):
    """Runs the CI selection; returns merged normalised figures and contexts."""
    figures, contexts = {}, {}
    for program, regex in SELECTION.items():
        exe = os.path.join(build_dir, program)
        if not os.access(exe, os.X_OK):
            raise InputError(f"{exe}: not built")
        out = os.path.join(json_dir, program + ".json")
        cmd = [exe, f"--benchmark_filter={regex}", f"--benchmark_repetitions={REPETITIONS}",
               f"--benchmark_min_time={MIN_TIME_S}", "--benchmark_report_aggregates_only=true",
               # Repetitions of all benchmarks shuffled together: a change in
               # the machine's load hits calibration and figures alike.
               "--benchmark_enable_random_interleaving=true",
               f"--benchmark_out={out}", "--benchmark_out_format=json"]
        proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if proc.returncode != 0:
            raise InputError(f"{program} failed ({proc.returncode}): {proc.stderr.strip()[-500:]}")
        with open(out, encoding="utf-8") as f:
            data = json.load(f)
        for name, value in normalise(data, out).items():
            figures[name] = value
        contexts[program] = data.get("context", {})
    return figures, contexts


def benchmark_names(exe, regex):
    proc = subprocess.run([exe, "--benchmark_list_tests", f"--benchmark_filter={regex}"],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise InputError(f"{exe} --benchmark_list_tests failed ({proc.returncode}): {proc.stderr.strip()[-500:]}")
    return [n for n in proc.stdout.split() if n != CALIBRATION]


def loop_counts(parts):
    """The instruction totals of the profile parts (in dump order) that
    ended where a benchmark loop ended: each began where the loop began."""
    loops = []
    for path in parts:
        trigger, total = None, None
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.startswith("desc: Trigger:"):
                    trigger = line
                elif line.startswith(("summary:", "totals:")) and total is None:
                    total = int(line.split()[1])
        if trigger and LOOP_END in trigger and total is not None:
            loops.append(total)
    return loops


def loop_instructions(exe, name, work_dir):
    """Instructions of one warm iteration of benchmark `name`: each of
    COUNT_REPETITIONS repetitions runs a single iteration (any minimum time
    is reached by one iteration under valgrind); the first may pay for lazy
    initialisation, so the least of the others counts."""
    out = os.path.join(work_dir, "callgrind.out")
    cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
           f"--dump-after={LOOP_START}", f"--dump-before={LOOP_END}",
           exe, f"--benchmark_filter=^{re.escape(name)}$", "--benchmark_min_time=0.000001",
           f"--benchmark_repetitions={COUNT_REPETITIONS}"]
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        raise InputError(f"{name} under callgrind failed ({proc.returncode}): {proc.stderr.strip()[-500:]}")
    parts = sorted(os.listdir(work_dir), key=lambda p: int(p.rsplit(".", 1)[1]) if p[-1].isdigit() else 1 << 30)
    loops = loop_counts([os.path.join(work_dir, p) for p in parts])
    for p in parts:
        os.remove(os.path.join(work_dir, p))
    if len(loops) != COUNT_REPETITIONS:
        raise InputError(f"{name}: callgrind saw {len(loops)} benchmark loops, expected {COUNT_REPETITIONS}")
    return float(min(loops[1:]))


def count_selection(build_dir, log=sys.stderr):
    """Instructions per iteration of every benchmark of the selection."""
    if shutil.which("valgrind") is None:
        raise InputError("valgrind is not installed (Debian package valgrind; .ci/setup installs it)")
    figures = {}
    with tempfile.TemporaryDirectory() as work_dir:
        for program, regex in SELECTION.items():
            exe = os.path.join(build_dir, program)
            if not os.access(exe, os.X_OK):
                raise InputError(f"{exe}: not built")
            for name in benchmark_names(exe, regex):
                figures[name] = loop_instructions(exe, name, work_dir)
                print(f"counted     {name}: {figures[name]:.0f} instructions", file=log)
    return figures


def write_baseline(path, figures, contexts, metric="time"):
    any_ctx = next(iter(contexts.values()), {})
    doc = {
        "format": BASELINE_FORMAT,
        "version": 1,
        "metric": (f"median cpu_time over {REPETITIONS} repetitions / median {CALIBRATION} cpu_time, same program run"
                   if metric == "time" else
                   f"instructions of one warm benchmark iteration (callgrind; least of repetitions 2-{COUNT_REPETITIONS})"),
        "created": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "machine": {
            "host": any_ctx.get("host_name", platform.node()),
            "num_cpus": any_ctx.get("num_cpus"),
            "mhz_per_cpu": any_ctx.get("mhz_per_cpu"),
            "library_build_type": any_ctx.get("library_build_type"),
        },
        "selection": SELECTION,
        "benchmarks": {k: round(v, 6) for k, v in sorted(figures.items())},
    }
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=2)
        f.write("\n")


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="mode", required=True)
    for mode in ("run", "update"):
        p = sub.add_parser(mode)
        p.add_argument("--build-dir", default=os.path.join(os.path.dirname(here), "build"))
        p.add_argument("--metric", choices=sorted(BASELINE_FILES), default="time")
        p.add_argument("--baseline", help="default: bench/baseline.json (time), bench/baseline_instructions.json")
        p.add_argument("--json-dir", help="keep the google-benchmark outputs here")
        p.add_argument("--threshold", type=float, default=DEFAULT_THRESHOLD)
        p.add_argument("--attempts", type=int, default=3, help="run: repeat a failing selection up to this often")
    p = sub.add_parser("compare")
    p.add_argument("base")
    p.add_argument("new")
    p.add_argument("--threshold", type=float, default=DEFAULT_THRESHOLD)
    args = parser.parse_args(argv)
    try:
        if args.mode == "compare":
            return compare(load_figures(args.base), load_figures(args.new), args.threshold)
        baseline_path = args.baseline or os.path.join(here, BASELINE_FILES[args.metric])
        if args.metric == "instructions":
            if args.mode == "update":
                figures = count_selection(args.build_dir)
                write_baseline(baseline_path, figures, {}, metric="instructions")
                print(f"wrote {baseline_path}: {len(figures)} benchmarks")
                return 0
            base = load_figures(baseline_path)
            return compare(base, count_selection(args.build_dir), args.threshold)
        with tempfile.TemporaryDirectory() as tmp:
            json_dir = args.json_dir or tmp
            os.makedirs(json_dir, exist_ok=True)
            if args.mode == "update":
                figures, contexts = run_selection(args.build_dir, json_dir)
                write_baseline(baseline_path, figures, contexts)
                print(f"wrote {baseline_path}: {len(figures)} benchmarks")
                return 0
            base = load_figures(baseline_path)
            best = {}
            for attempt in range(1, max(1, args.attempts) + 1):
                figures, _ = run_selection(args.build_dir, json_dir)
                best = {k: min(v, best.get(k, v)) for k, v in figures.items()}
                quiet = io.StringIO()
                if compare(base, best, args.threshold, out=quiet) == 0 or attempt == args.attempts:
                    break
                print(f"attempt {attempt} failed; running the selection again", file=sys.stderr)
            return compare(base, best, args.threshold)
    except InputError as e:
        print(f"check_regression: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
