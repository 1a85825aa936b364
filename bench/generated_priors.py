#!/usr/bin/python3
"""Planners on generated priors (bench/generate_priors.py): N seeded priors,
each run under SAREnv's medium evaluation (the 1.8 km circle, home at its
centre, disc of 33.14 m, one drone, 100 km path-length budget, the prior
cropped to the circle), every full-coverage pattern and the prior-aware
ones; prints a Markdown table of pos per planner per prior beside the two
bounds (bench/search_bounds.py) and a summary: on how many priors the best
prior-aware planner scores at least every full-coverage pattern, and the
mean share of the gap from the best full-coverage pattern to the bound
that it closes.

usage: generated_priors.py SARBENCH N [--first SEED] [--evaluate centres|area] [--budget M] [--vehicles K] [--out DIR] [--jobs J]

--vehicles K: a fleet of K in strips with the budget for the whole fleet
(the bounds then count K end discs), as SAREnv's multi-drone evaluation.
"""
import argparse
import csv
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
FULL = ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first", "expanding_square",
        "sector_search"]
PRIOR_AWARE = ["density_strips", "greedy_lookahead", "orienteering"]
CELL, CROP = 30.0, 1800.0
R = 80 * math.tan(0.5 * 45 * math.pi / 180)


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(HERE, name + ".py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sarbench")
    ap.add_argument("n", type=int)
    ap.add_argument("--first", type=int, default=1)
    ap.add_argument("--evaluate", choices=["centres", "area"], default="centres")
    ap.add_argument("--budget", type=float, default=100000.0)
    ap.add_argument("--vehicles", type=int, default=1)
    ap.add_argument("--out")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    gen, sb = load("generate_priors"), load("search_bounds")
    out = a.out or tempfile.mkdtemp()
    os.makedirs(out, exist_ok=True)
    seeds = list(range(a.first, a.first + a.n))
    exps, family, bounds = [], {}, {}
    for seed in seeds:
        family[seed], prior = gen.make_prior(seed)
        f = os.path.join(out, "prior_%d.npy" % seed)
        np.save(f, prior)
        bounds[seed] = sb.bounds(sb.cropped(prior, CELL, CROP), CELL, a.budget, R, a.vehicles)
        exps.append({
            "name": "prior_%d" % seed, "kind": "coverage",
            "regions": [{"name": "medium", "circle": {"centre": [0, 0], "radius_m": CROP}, "home": "centre"}],
            "sweep_width_m": 2 * R, "altitude_m": 80, "speed_m_s": 10, "patterns": FULL + PRIOR_AWARE,
            "target": {"prior": {"kind": "raster", "file": os.path.abspath(f), "cell_m": CELL, "centre": [0, 0],
                                 "row0": "south", "crop_radius_m": CROP, "evaluate": a.evaluate},
                       "detection": {"kind": "disc", "fov_deg": 45}},
            "budget": {"path_length_m": a.budget}})
        if a.vehicles > 1:
            exps[-1]["fleet"] = {"vehicles": a.vehicles, "partition": "strips"}
    sfile = os.path.join(out, "generated_priors.json")
    with open(sfile, "w") as fh:
        json.dump({"format_version": 1, "name": "generated_priors", "seed": 1, "experiments": exps}, fh, indent=1)
    subprocess.run([a.sarbench, "run", sfile, "--out", os.path.join(out, "results"), "--force", "--quiet",
                    "--jobs", str(a.jobs)], check=True, stdout=subprocess.DEVNULL)
    pos, poa = {}, {}
    with open(os.path.join(out, "results", "results.csv")) as fh:
        for row in csv.DictReader(fh):
            seed = int(row["experiment"][6:])
            pos.setdefault(seed, {})[row["algorithm"]] = float(row["pos"]) if row["pos"] else float("nan")
            poa[seed] = float(row["poa"])
    names = FULL + PRIOR_AWARE
    print("| prior | family | poa | " + " | ".join(names) + " | %s bound | other bound | best prior-aware vs best "
          "full-coverage | gap closed |" % a.evaluate)
    print("|" + "---|" * (len(names) + 7))
    holds, closed = 0, []
    other = "area" if a.evaluate == "centres" else "centres"
    for seed in seeds:
        p = pos[seed]
        best_full = max(p[n] for n in FULL)
        best_aware = max(p[n] for n in PRIOR_AWARE)
        b = bounds[seed][a.evaluate]
        holds += best_aware >= best_full
        gap = (best_aware - best_full) / (b - best_full) if b > best_full else float("nan")
        closed.append(gap)
        print("| %d | %s | %.4f | %s | %.4f | %.4f | %.4f vs %.4f (%+.1f %%) | %.0f %% |" % (
            seed, family[seed], poa[seed], " | ".join("%.4f" % p[n] for n in names), b, bounds[seed][other],
            best_aware, best_full, 100 * (best_aware / best_full - 1), 100 * gap))
    finite = [g for g in closed if g == g]
    print()
    print("%d priors (%s evaluation, %.0f km): the best prior-aware planner scores at least every full-coverage "
          "pattern on %d; mean gap closed to the %s bound %.0f %%; results in %s" % (
              len(seeds), a.evaluate, a.budget / 1000, holds, a.evaluate,
              100 * (sum(finite) / len(finite) if finite else float("nan")), out))


if __name__ == "__main__":
    sys.exit(main())
