#!/usr/bin/python3
"""No planner beats the bounds: every registered coverage pattern (from
`sarbench patterns`), on the given maps and on generated priors
(bench/generate_priors.py), under SAREnv's medium evaluation with budgets of
20 and 100 km, scores `pos` at most the `centres` bound (default
evaluation) and the `area` bound ("evaluate": "area") of its budget
(bench/search_bounds.py, the formulas of core/search/search_bound.cpp), and
flies no more than its budget.

usage: search_bounds_check.py SARBENCH BENCH_DIR N_PRIORS MAP.npy [MAP.npy ...]
"""
import csv
import importlib.util
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

CELL, CROP = 30.0, 1800.0
R = 80 * math.tan(0.5 * 45 * math.pi / 180)
BUDGETS = [20000.0, 100000.0]


def load(path, name):
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def main():
    sarbench, bench, n_priors, maps = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
    gen = load(os.path.join(bench, "generate_priors.py"), "generate_priors")
    sb = load(os.path.join(bench, "search_bounds.py"), "search_bounds")
    listing = subprocess.run([sarbench, "patterns"], check=True, capture_output=True, text=True).stdout
    patterns = [line.split(":")[0] for line in listing.splitlines() if line and not line.startswith(" ")]
    failures = checked = 0
    tightest = {"area": 0.0, "centres": 0.0}
    with tempfile.TemporaryDirectory() as work:
        files = list(maps)
        for seed in range(1, n_priors + 1):
            p = os.path.join(work, "prior_%d.npy" % seed)
            np.save(p, gen.make_prior(seed)[1])
            files.append(p)
        exps, bound = [], {}
        for i, f in enumerate(files):
            grid = sb.cropped(np.load(f), CELL, CROP)
            for budget in BUDGETS:
                for mode in ("centres", "area"):
                    name = "m%d_%d_%s" % (i, budget, mode)
                    bound[name] = (sb.bounds(grid, CELL, budget, R)[mode], budget, mode, os.path.basename(f))
                    exps.append({
                        "name": name, "kind": "coverage",
                        "regions": [{"name": "medium", "circle": {"centre": [0, 0], "radius_m": CROP},
                                     "home": "centre"}],
                        "sweep_width_m": 2 * R, "altitude_m": 80, "speed_m_s": 10, "patterns": patterns,
                        "target": {"prior": {"kind": "raster", "file": os.path.abspath(f), "cell_m": CELL,
                                             "centre": [0, 0], "row0": "south", "crop_radius_m": CROP,
                                             "evaluate": mode},
                                   "detection": {"kind": "disc", "fov_deg": 45}},
                        "budget": {"path_length_m": budget}})
        sfile = os.path.join(work, "bounds.json")
        with open(sfile, "w") as fh:
            json.dump({"format_version": 1, "name": "bounds", "seed": 1, "experiments": exps}, fh)
        out = os.path.join(work, "out")
        subprocess.run([sarbench, "run", sfile, "--out", out, "--quiet", "--jobs", "2"], check=True,
                       stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "results.csv")) as fh:
            for row in csv.DictReader(fh):
                if row["status"] != "ok":
                    print("FAIL %s %s: %s" % (row["experiment"], row["algorithm"], row["error"]))
                    failures += 1
                    continue
                b, budget, mode, f = bound[row["experiment"]]
                pos, length = float(row["pos"]), float(row["path_length_m"])
                checked += 1
                tightest[mode] = max(tightest[mode], pos / b)
                bad = pos > b * (1 + 1e-9) or length > budget * (1 + 1e-9)
                if bad:
                    failures += 1
                    print("FAIL %s %s %s budget %g: pos %.6f bound %.6f, length %.1f" %
                          (f, mode, row["algorithm"], budget, pos, b, length))
    print("%d trials (%d patterns) checked, highest pos / bound: centres %.3f, area %.3f; %d failed" %
          (checked, len(patterns), tightest["centres"], tightest["area"], failures))
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
