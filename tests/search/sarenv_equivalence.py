#!/usr/bin/python3
"""SAREnv equivalence: under the disc model with pd = 1 and a raster prior,
sarbench's `pos` must equal SAREnv's likelihood score, the sum of the
(cropped) map cells whose centres lie within the detection radius of the
flown path. This computes the score independently with numpy from the map
file and the saved paths (paths/<trial>.csv, with the transit from home),
for every SAREnv map given, and fails on a relative difference above 1e-9.

usage: sarenv_equivalence.py SARBENCH MAP.npy [MAP.npy ...]
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

RADIUS_CROP = 1800.0
CELL = 30.0
FOV_DEG = 45.0
ALTITUDE = 80.0


def score(grid, path_xy, r):
    rows, cols = grid.shape
    ox, oy = -0.5 * CELL * cols, -0.5 * CELL * rows
    xs = ox + (np.arange(cols) + 0.5) * CELL
    ys = oy + (np.arange(rows) + 0.5) * CELL
    hit = np.zeros(grid.shape, dtype=bool)
    r2 = r * r
    for (ax, ay), (bx, by) in zip(path_xy[:-1], path_xy[1:]):
        abx, aby = bx - ax, by - ay
        len2 = abx * abx + aby * aby
        c0 = max(0, int(math.floor((min(ax, bx) - r - ox) / CELL)) - 1)
        c1 = min(cols, int(math.ceil((max(ax, bx) + r - ox) / CELL)) + 1)
        r0 = max(0, int(math.floor((min(ay, by) - r - oy) / CELL)) - 1)
        r1 = min(rows, int(math.ceil((max(ay, by) + r - oy) / CELL)) + 1)
        if c0 >= c1 or r0 >= r1:
            continue
        px, py = np.meshgrid(xs[c0:c1], ys[r0:r1])
        qx, qy = px - ax, py - ay
        t = (qx * abx + qy * aby) / len2 if len2 > 0 else np.zeros_like(qx)
        t = np.clip(t, 0.0, 1.0)
        ex, ey = px - (ax + t * abx), py - (ay + t * aby)
        hit[r0:r1, c0:c1] |= (ex * ex + ey * ey) <= r2
    return float(np.sum(grid[hit], dtype=np.float64)), int(hit.sum())


def main():
    sarbench, maps = sys.argv[1], sys.argv[2:]
    r = ALTITUDE * math.tan(0.5 * FOV_DEG * math.pi / 180.0)
    failures = 0
    checked = 0
    with tempfile.TemporaryDirectory() as work:
        for index, m in enumerate(maps):
            name = "m%d_%s" % (index, os.path.splitext(os.path.basename(m))[0])
            scenario = {
                "format_version": 1, "name": "eq_" + name, "seed": 1,
                "experiments": [{
                    "name": name, "kind": "coverage",
                    "regions": [{"name": "medium", "circle": {"centre": [0, 0], "radius_m": RADIUS_CROP},
                                 "home": "centre"}],
                    "sweep_width_m": [66.28, 50], "altitude_m": ALTITUDE, "speed_m_s": 10,
                    "sweep_angle_deg": [0, 30],
                    "patterns": ["parallel_line", "creeping_line", "spiral_long_edge_first",
                                 "expanding_square", "sector_search", "density_strips", "greedy_lookahead"],
                    "target": {"prior": {"kind": "raster", "file": os.path.abspath(m), "cell_m": CELL,
                                         "centre": [0, 0], "row0": "south", "crop_radius_m": RADIUS_CROP},
                               "detection": {"kind": "disc", "fov_deg": FOV_DEG}},
                    "budget": {"path_length_m": 100000}}]}
            sfile = os.path.join(work, name + ".json")
            with open(sfile, "w") as f:
                json.dump(scenario, f)
            out = os.path.join(work, "out_" + name)
            subprocess.run([sarbench, "run", sfile, "--out", out, "--save-paths", "--quiet"], check=True,
                           stdout=subprocess.DEVNULL)
            grid = np.load(m)
            rows, cols = grid.shape
            xs = -0.5 * CELL * cols + (np.arange(cols) + 0.5) * CELL
            ys = -0.5 * CELL * rows + (np.arange(rows) + 0.5) * CELL
            gx, gy = np.meshgrid(xs, ys)
            cropped = np.where(np.hypot(gx, gy) > RADIUS_CROP, 0.0, grid / grid.sum())
            with open(os.path.join(out, "results.csv")) as f:
                for row in csv.DictReader(f):
                    if row["status"] != "ok":
                        print("FAIL %s trial %s: %s" % (name, row["trial"], row["error"]))
                        failures += 1
                        continue
                    with open(os.path.join(out, "paths", row["trial"] + ".csv")) as pf:
                        pts = [(float(p["x_m"]), float(p["y_m"])) for p in csv.DictReader(pf)]
                    pts = [(0.0, 0.0)] + pts  # the transit from home (the centre) is flown too
                    expected, cells = score(cropped, pts, r)
                    got = float(row["pos"])
                    rel = abs(got - expected) / max(expected, 1e-300)
                    checked += 1
                    status = "ok" if rel <= 1e-9 else "FAIL"
                    if rel > 1e-9:
                        failures += 1
                    print("%s %s %-24s %s: pos %.15g, independent %.15g (%d cells), rel %.2e" %
                          (status, name, row["algorithm"], row["params"], got, expected, cells, rel))
    print("%d trials on %d maps checked, %d failed" % (checked, len(maps), failures))
    return 1 if failures or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
