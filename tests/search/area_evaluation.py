#!/usr/bin/python3
"""The `area` evaluation against an independent computation: sarbench's pos
with "evaluate": "area" (disc, pd = 1) must equal, within 1e-3 relative,
the sum over cells of mass x (area of the cell square inside the shapely
buffer of the saved path) / cell area, on the given maps and on generated
priors (bench/generate_priors.py); one footprint case is checked against the
union of the segments' swept rectangles. With pd = 0.5 the area pos must lie
between pd x and 1 x the pd = 1 one (each cell's weight is in [pd, 1]).

usage: area_evaluation.py SARBENCH GENERATOR N_PRIORS MAP.npy [MAP.npy ...]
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
from shapely.geometry import LineString, Polygon, box
from shapely.ops import unary_union

CELL = 30.0
CROP = 1800.0
R = 80 * math.tan(0.5 * 45 * math.pi / 180)
PATTERNS = ["parallel_line", "creeping_line", "spiral_long_edge_first", "expanding_square", "sector_search",
            "density_strips", "greedy_lookahead"]


def cropped(a):
    rows, cols = a.shape
    xs = -0.5 * CELL * cols + (np.arange(cols) + 0.5) * CELL
    ys = -0.5 * CELL * rows + (np.arange(rows) + 0.5) * CELL
    gx, gy = np.meshgrid(xs, ys)
    return np.where(np.hypot(gx, gy) > CROP, 0.0, a / a.sum())


def area_score(grid, region):
    """sum of mass x covered share, cell by cell, row strips first."""
    rows, cols = grid.shape
    ox, oy = -0.5 * CELL * cols, -0.5 * CELL * rows
    x0, y0, x1, y1 = region.bounds
    total = 0.0
    for r in range(max(0, int((y0 - oy) // CELL)), min(rows, int((y1 - oy) // CELL) + 1)):
        strip = region.intersection(box(x0 - 1, oy + r * CELL, x1 + 1, oy + (r + 1) * CELL))
        if strip.is_empty:
            continue
        sx0, _, sx1, _ = strip.bounds
        for c in range(max(0, int((sx0 - ox) // CELL)), min(cols, int((sx1 - ox) // CELL) + 1)):
            m = grid[r, c]
            if m > 0:
                total += m * strip.intersection(box(ox + c * CELL, oy + r * CELL, ox + (c + 1) * CELL,
                                                    oy + (r + 1) * CELL)).area / (CELL * CELL)
    return total


def footprint_region(pts, w):
    rects = []
    for (ax, ay), (bx, by) in zip(pts[:-1], pts[1:]):
        L = math.hypot(bx - ax, by - ay)
        if L <= 1e-9:
            continue
        dx, dy = (bx - ax) / L, (by - ay) / L
        nx, ny = -dy, dx
        h = 0.5 * w
        a = (ax - h * dx, ay - h * dy)
        b = (bx + h * dx, by + h * dy)
        rects.append(Polygon([(a[0] - h * nx, a[1] - h * ny), (b[0] - h * nx, b[1] - h * ny),
                              (b[0] + h * nx, b[1] + h * ny), (a[0] + h * nx, a[1] + h * ny)]))
    return unary_union(rects)


def run(sarbench, work, name, experiments):
    sfile = os.path.join(work, name + ".json")
    with open(sfile, "w") as f:
        json.dump({"format_version": 1, "name": name, "seed": 1, "experiments": experiments}, f)
    out = os.path.join(work, "out_" + name)
    subprocess.run([sarbench, "run", sfile, "--out", out, "--save-paths", "--quiet", "--force"], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        if row["status"] == "ok":
            with open(os.path.join(out, "paths", row["trial"] + ".csv")) as pf:
                row["pts"] = [(0.0, 0.0)] + [(float(p["x_m"]), float(p["y_m"])) for p in csv.DictReader(pf)]
    return rows


def experiment(name, npy, patterns, detection, budget=100000):
    return {"name": name, "kind": "coverage",
            "regions": [{"name": "medium", "circle": {"centre": [0, 0], "radius_m": CROP}, "home": "centre"}],
            "sweep_width_m": 66.28, "altitude_m": 80, "speed_m_s": 10, "patterns": patterns,
            "target": {"prior": {"kind": "raster", "file": os.path.abspath(npy), "cell_m": CELL, "centre": [0, 0],
                                 "row0": "south", "crop_radius_m": CROP, "evaluate": "area"},
                       "detection": detection},
            "budget": {"path_length_m": budget}}


def main():
    sarbench, gen_path, n_priors, maps = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
    spec = importlib.util.spec_from_file_location("generate_priors", gen_path)
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    failures = checked = 0
    worst = 0.0
    with tempfile.TemporaryDirectory() as work:
        cases = [(maps[0], PATTERNS)] + [(m, ["expanding_square", "density_strips"]) for m in maps[1:]]
        for seed in range(1, n_priors + 1):
            _, a = gen.make_prior(seed)
            p = os.path.join(work, "prior_%d.npy" % seed)
            np.save(p, a)
            cases.append((p, [PATTERNS[seed % len(PATTERNS)]]))
        disc = {"kind": "disc", "fov_deg": 45}
        exps = [experiment("e%d" % i, m, pats, disc) for i, (m, pats) in enumerate(cases)]
        exps.append(experiment("fp", cases[0][0], ["spiral_long_edge_first", "greedy_lookahead"], "footprint", 30000))
        exps.append(experiment("half", cases[0][0], PATTERNS, {"kind": "disc", "fov_deg": 45, "pd": 0.5}))
        rows = run(sarbench, work, "area", exps)
        grids = {"e%d" % i: cropped(np.load(m)) for i, (m, _) in enumerate(cases)}
        grids["fp"] = grids["half"] = grids["e0"]
        full = {}
        for row in rows:
            if row["status"] != "ok":
                print("FAIL %s %s: %s" % (row["experiment"], row["algorithm"], row["error"]))
                failures += 1
                continue
            e, got = row["experiment"], float(row["pos"])
            if e == "half":
                continue
            region = (footprint_region(row["pts"], 66.28) if e == "fp"
                      else LineString(row["pts"]).buffer(R, resolution=64))
            expected = area_score(grids[e], region)
            rel = abs(got - expected) / max(expected, 1e-300)
            worst = max(worst, rel)
            checked += 1
            bad = rel > 1e-3
            failures += bad
            if e == "e0":
                full[row["algorithm"]] = got
            print("%s %-4s %-24s pos %.9f independent %.9f rel %.2e" % ("FAIL" if bad else "ok", e, row["algorithm"],
                                                                         got, expected, rel))
        for row in rows:
            if row["experiment"] == "half" and row["status"] == "ok" and row["algorithm"] in full:
                got, one = float(row["pos"]), full[row["algorithm"]]
                bad = not (0.5 * one * (1 - 1e-9) <= got <= one * (1 + 1e-9))
                failures += bad
                print("%s pd 0.5 %-24s pos %.6f in [%.6f, %.6f]" % ("FAIL" if bad else "ok", row["algorithm"], got,
                                                                      0.5 * one, one))
    print("%d trials checked, worst relative difference %.2e, %d failed" % (checked, worst, failures))
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
