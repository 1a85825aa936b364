#!/usr/bin/env python3
"""rrt_star against OMPL's RRT* and Informed RRT* (scenarios/anytime_rrt_star.json):
per world and planner, the median best path length at 10, 50 and 100 % of
the time limit (over the trials holding a path by then, with how many do),
the median first-solution length and the planner's own iterations (samples
drawn) a second, from each trial's progress curve. A measurement, run once
on a quiet machine with a Release build:

    bench/anytime_table.py build/sarbench [RESULTS_DIR]

Runs the scenario with --jobs 1 into RESULTS_DIR (default: a temporary
directory; an existing RESULTS_DIR with results is read as it is)."""
import csv
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile

sarbench = sys.argv[1]
root = pathlib.Path(__file__).resolve().parent.parent
scenario = root / "scenarios" / "anytime_rrt_star.json"
out = pathlib.Path(sys.argv[2]) if len(sys.argv) > 2 else pathlib.Path(tempfile.mkdtemp()) / "anytime"
if not (out / "results.csv").exists():
    subprocess.run([sarbench, "run", str(scenario), "--out", str(out), "--jobs", "1", "-q"], check=True,
                   stdout=subprocess.DEVNULL)

rows = list(csv.DictReader(open(out / "results.csv", newline="")))
groups = {}
for r in rows:
    groups.setdefault((r["experiment"], r["algorithm"] + (f" ({r['params']})" if r["params"] else "")), []).append(r)


def med(values):
    return statistics.median(values) if values else float("nan")


print("| world | planner | solved at 10 / 50 / 100 % | length at 10 % | at 50 % | at 100 % | first solution | iterations/s |")
print("|---|---|---|---|---|---|---|---|")
for (experiment, planner), g in groups.items():
    shares, costs = [], []
    for col in ("cost_at10", "cost_at50", "cost_at100"):
        v = [float(r[col]) for r in g if r[col]]
        shares.append(len(v))
        costs.append(med(v))
    first = med([float(r["first_path_length_m"]) for r in g if r["first_path_length_m"]])
    rates = []
    for r in g:
        curve = list(csv.DictReader(open(out / "progress" / f"{r['trial']}.csv", newline="")))
        if curve and float(curve[-1]["time_s"]) > 0:
            rates.append(int(curve[-1]["iterations"]) / float(curve[-1]["time_s"]))
    rate = med(rates)
    print(f"| {experiment} | `{planner}` | {shares[0]} / {shares[1]} / {shares[2]} of {len(g)} | "
          f"{costs[0]:.1f} | {costs[1]:.1f} | {costs[2]:.1f} | {first:.1f} | {rate / 1000:.1f}k |")
