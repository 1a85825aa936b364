#!/usr/bin/python3
"""The per-map SAREnv table of docs/search.md: sarbench's patterns and its
prior-aware planners under SAREnv's medium evaluation (disc of 33.14 m,
100 km path-length budget, map cropped to 1.8 km) beside SAREnv's published
baselines and the two valid upper bounds of a 100 km budget
(bench/search_bounds.py, docs/search.md "Bounds"): `centres`, the heaviest
cells in the most centres a path can bring within r, and `area`, the
heaviest cells filling the area it can sweep, 100 km x 2 r + pi r^2. The gap
closed is measured against the bound of the evaluation run:
SARENV_EVALUATE=area scores `pos` by area ("evaluate": "area") instead of
SAREnv's cell centres.

usage: bench/sarenv_table.py SARBENCH SARENV_DIR [OUT_DIR]
SARENV_DIR holds map_<n>.npy and published_n1_budget100000.csv.
"""
import importlib.util
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

PATTERNS = ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first",
            "expanding_square", "sector_search", "density_strips", "greedy_lookahead", "orienteering"]
PRIOR_AWARE = ["density_strips", "greedy_lookahead", "orienteering"]
# A variant with 22 m tiles and no bridging: it follows the cell grid
# closely enough to hold three columns of cell centres in a 66 m swath, so
# it lifts the centre score, not the area one (see docs/search.md).
VARIANT = {"name": "density_strips", "params": {"tile_split": 3, "bridge_tiles": 0}}
R = 80 * math.tan(0.5 * 45 * math.pi / 180)
BUDGET = 100000.0


_spec = importlib.util.spec_from_file_location("search_bounds", os.path.join(os.path.dirname(__file__),
                                                                           "search_bounds.py"))
search_bounds = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(search_bounds)
EVALUATE = os.environ.get("SARENV_EVALUATE", "centres")


def bounds(path):
    return search_bounds.bounds(search_bounds.cropped(np.load(path), 30.0, 1800.0), 30.0, BUDGET, R)


def oracle(path):
    """The bound of the evaluation run."""
    return bounds(path)[EVALUATE]


WITH_VARIANT = os.environ.get("SARENV_VARIANT", "1") != "0"


def main():
    sarbench, src = sys.argv[1], sys.argv[2]
    out = sys.argv[3] if len(sys.argv) > 3 else tempfile.mkdtemp()
    maps = sorted(int(f[4:-4]) for f in os.listdir(src) if f.startswith("map_") and f.endswith(".npy"))
    published = {}
    with open(os.path.join(src, "published_n1_budget100000.csv")) as f:
        for row in csv.DictReader(f):
            published.setdefault(int(row["Dataset"]), {})[row["Algorithm"]] = float(row["Likelihood Score"])
    experiments = []
    for n in maps:
        experiments.append({
            "name": "map_%d" % n, "kind": "coverage",
            "regions": [{"name": "medium", "circle": {"centre": [0, 0], "radius_m": 1800}, "home": "centre"}],
            "sweep_width_m": 66.28, "altitude_m": 80, "speed_m_s": 10,
            "patterns": PATTERNS + ([VARIANT] if WITH_VARIANT else []),
            "target": {"prior": {"kind": "raster", "file": os.path.abspath(os.path.join(src, "map_%d.npy" % n)),
                                 "cell_m": 30, "centre": [0, 0], "row0": "south", "crop_radius_m": 1800,
                                 "evaluate": EVALUATE},
                       "detection": {"kind": "disc", "fov_deg": 45}},
            "budget": {"path_length_m": BUDGET}})
    scenario = {"format_version": 1, "name": "sarenv_table", "seed": 1, "experiments": experiments}
    os.makedirs(out, exist_ok=True)
    sfile = os.path.join(out, "sarenv_table.json")
    with open(sfile, "w") as f:
        json.dump(scenario, f, indent=1)
    subprocess.run([sarbench, "run", sfile, "--out", os.path.join(out, "results"), "--force", "--quiet"], check=True,
                   stdout=subprocess.DEVNULL)
    pos = {}
    with open(os.path.join(out, "results", "results.csv")) as f:
        for row in csv.DictReader(f):
            key = row["algorithm"] + ("*" if row["params"] else "")
            pos.setdefault(int(row["experiment"][4:]), {})[key] = float(row["pos"]) if row["pos"] else float("nan")
    base_names = ["RandomWalk", "Greedy", "Spiral", "Concentric", "Pizza"]
    columns = PATTERNS + (["density_strips*"] if WITH_VARIANT else [])
    print("| map | " + " | ".join(columns) + " | " + " | ".join("SAREnv " + b for b in base_names) +
          " | centres bound | area bound | best prior-aware vs best SAREnv | gap closed (%s bound) |" % EVALUATE)
    print("|---" * (len(columns) + len(base_names) + 5) + "|")
    closures = []
    all_ok = True
    for n in maps:
        ours = pos[n]
        pub = published.get(n, {})
        both = bounds(os.path.join(src, "map_%d.npy" % n))
        orc = both[EVALUATE]
        best_pa = max(ours[p] for p in PRIOR_AWARE)  # the defaults
        best_pub = max(pub.values())
        closure = (best_pa - best_pub) / (orc - best_pub)
        closures.append(closure)
        all_ok = all_ok and best_pa >= best_pub
        cells = ["%.4f" % ours[p] for p in columns] + ["%.4f" % pub[b] for b in base_names]
        print("| %d | %s | %.4f | %.4f | %.4f vs %.4f (%+.1f %%) | %.0f %% |" %
              (n, " | ".join(cells), both["centres"], both["area"], best_pa, best_pub, 100 * (best_pa / best_pub - 1),
               100 * closure))
    print()
    print("%s evaluation: best prior-aware >= best published on every map: %s; mean gap closed to the %s bound: "
          "%.0f %%" % (EVALUATE, "yes" if all_ok else "NO", EVALUATE, 100 * sum(closures) / len(closures)))
    if WITH_VARIANT:
        v = [(max(pos[n][p] for p in PRIOR_AWARE + ["density_strips*"]) - max(published[n].values())) /
             (oracle(os.path.join(src, "map_%d.npy" % n)) - max(published[n].values())) for n in maps]
        print("with the variant density_strips* (tile_split 3, bridge_tiles 0): mean gap closed %.0f %%" %
              (100 * sum(v) / len(v)))


if __name__ == "__main__":
    main()
