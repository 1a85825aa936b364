#!/usr/bin/python3
"""Benchmark regression checker for sarbench (python3 standard library only).

Figures are medians over repetitions, divided by BM_Calibration from the
same program run, so that a faster or busier machine scales them all alike.
A figure that grows by more than the threshold (default 30 %; CI passes
--threshold 0.5, see .ci/run) over the
committed baseline fails the check, as does a benchmark missing from the new
run; new benchmarks are reported for information. `run` repeats the
selection (up to --attempts times) while it fails and keeps each figure's
best attempt: load from other processes comes and goes, a regression stays.

  check_regression.py run     [--build-dir build] [--baseline bench/baseline.json]
  check_regression.py compare BASE.json NEW.json   (google-benchmark output or baseline files)
  check_regression.py update  [--build-dir build] [--baseline bench/baseline.json]

Exit codes: 0 no regression, 1 regression or missing benchmark, 2 bad input.
"""

import argparse
import datetime
import io
import json
import os
import platform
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
            print(f"REGRESSION  {name}: {change} (normalised {base[name]:.4g} -> {new[name]:.4g})", file=out)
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


def write_baseline(path, figures, contexts):
    any_ctx = next(iter(contexts.values()), {})
    doc = {
        "format": BASELINE_FORMAT,
        "version": 1,
        "metric": f"median cpu_time over {REPETITIONS} repetitions / median {CALIBRATION} cpu_time, same program run",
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
        p.add_argument("--baseline", default=os.path.join(here, "baseline.json"))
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
        with tempfile.TemporaryDirectory() as tmp:
            json_dir = args.json_dir or tmp
            os.makedirs(json_dir, exist_ok=True)
            if args.mode == "update":
                figures, contexts = run_selection(args.build_dir, json_dir)
                write_baseline(args.baseline, figures, contexts)
                print(f"wrote {args.baseline}: {len(figures)} benchmarks")
                return 0
            base = load_figures(args.baseline)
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
