#!/usr/bin/python3
"""POS with "occlusion": true over random hills (GeoTIFFs written here with
GDAL, 10 m cells) against a line-of-sight sampler of the script's own.
A level flight above every hill ("altitude_ref": "amsl") with a wide
footprint (pd 1) searches a uniform raster prior (a .npy of ones, 5 m
cells); the script walks the search path (the home at altitude, then the
saved path, --save-paths) every 0.25 m and counts a cell whose centre is
searchable as found when, at some position, the centre lies in the square
footprint (aligned with the segment, its side the sweep width x the true
height above the ground / the nominal height, heights bilinear in numpy)
and the sight line from the vehicle to the ground at the centre, sampled
every 0.5 m, nowhere dips below the ground by more than a millimetre.
pos / poa must equal the found share within 0.01 (the sampler is finer
than sarbench's quarter cell along the path and the sight line), never
exceed the run without occlusion, and the hills must hide something.
Usage: check_occluded_pos.py SARBENCH SOURCE_DIR"""
import csv
import json
import math
import random
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from osgeo import gdal
from shapely.geometry import Point, Polygon

sarbench = sys.argv[1]
X0, Y1, DEM_CELL, DEM_COLS, DEM_ROWS = -100.0, 200.0, 10.0, 50, 30
CELL, COLS, ROWS, CENTRE = 5.0, 60, 20, (150.0, 50.0)  # the prior: x 0..300, y 0..100


def hills(rng):
    return [(rng.uniform(0, 300), rng.uniform(0, 100), rng.uniform(50, 110), rng.uniform(15, 30))
            for _ in range(rng.randint(2, 5))]


def write_hills(path, hs):
    xc = X0 + DEM_CELL * (np.arange(DEM_COLS) + 0.5)
    yc = Y1 - DEM_CELL * (np.arange(DEM_ROWS) + 0.5)
    X, Y = np.meshgrid(xc, yc)
    Z = 1500.0 + 0.0 * X
    for hx, hy, a, s in hs:
        Z += a * np.exp(-((X - hx) ** 2 + (Y - hy) ** 2) / (s * s))
    ds = gdal.GetDriverByName("GTiff").Create(str(path), DEM_COLS, DEM_ROWS, 1, gdal.GDT_Float64)
    ds.SetGeoTransform([X0, DEM_CELL, 0, Y1, 0, -DEM_CELL])
    ds.GetRasterBand(1).WriteArray(Z)
    ds = None
    return Z


def ground(Z, x, y):
    """Bilinear between cell centres (numpy arrays), the edge cells' values outside."""
    c = np.clip((np.asarray(x) - X0) / DEM_CELL - 0.5, 0.0, DEM_COLS - 1.0)
    r = np.clip((Y1 - np.asarray(y)) / DEM_CELL - 0.5, 0.0, DEM_ROWS - 1.0)
    c0 = np.minimum(c.astype(int), DEM_COLS - 2)
    r0 = np.minimum(r.astype(int), DEM_ROWS - 2)
    fc, fr = c - c0, r - r0
    top = Z[r0, c0] + fc * (Z[r0, c0 + 1] - Z[r0, c0])
    bot = Z[r0 + 1, c0] + fc * (Z[r0 + 1, c0 + 1] - Z[r0 + 1, c0])
    return top + fr * (bot - top)


def in_sight(Z, eye, target, g):
    d = math.hypot(eye[0] - target[0], eye[1] - target[1])
    m = max(2, int(math.ceil(d / 0.5)))
    t = np.arange(1, m + 1) / m
    px = target[0] + t * (eye[0] - target[0])
    py = target[1] + t * (eye[1] - target[1])
    return not np.any(ground(Z, px, py) > g + t * (eye[2] - g) + 1e-3)


def found_share(Z, path, ref, nominal, sw, centres):
    # Positions every 0.25 m, with the segment's direction.
    pos = []
    for (x0, y0, z0), (x1, y1, z1) in zip(path[:-1], path[1:]):
        L = math.hypot(x1 - x0, y1 - y0)
        if L == 0:
            continue
        n = max(1, int(math.ceil(L / 0.25)))
        k = np.arange(n + 1) / n
        px, py, pz = x0 + k * (x1 - x0), y0 + k * (y1 - y0), z0 + k * (z1 - z0)
        dx, dy = np.full(n + 1, (x1 - x0) / L), np.full(n + 1, (y1 - y0) / L)
        pos.append(np.stack([px, py, pz, dx, dy]))
    P = np.concatenate(pos, axis=1)
    half = 0.5 * sw * np.maximum(0.0, (P[2] + ref - ground(Z, P[0], P[1])) / nominal)
    found = 0
    for cx, cy in centres:
        ex, ey = cx - P[0], cy - P[1]
        u = ex * P[3] + ey * P[4]
        x = -ex * P[4] + ey * P[3]
        inside = np.nonzero((np.abs(u) <= half) & (np.abs(x) <= half))[0]
        g = float(ground(Z, cx, cy))
        for i in inside:
            if in_sight(Z, (P[0, i], P[1, i], P[2, i] + ref), (cx, cy), g):
                found += 1
                break
    return found / len(centres)


failures = 0
worst = 0.0
hidden_most = 0.0
with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    np.save(tmp / "prior.npy", np.ones((ROWS, COLS)))
    for seed in range(6):
        rng = random.Random(900 + seed)
        hs = hills(rng)
        dem = tmp / f"hills{seed}.tif"
        Z = write_hills(dem, hs)
        level = math.ceil(float(Z.max()) + rng.uniform(15, 35))
        sw = rng.choice([70, 85, 100])
        angle = rng.choice([0, 90])
        region = {"name": "r", "polygon": [[0, 0], [300, 0], [300, 100], [0, 100]], "home": {"x_m": 0, "y_m": 0}}
        prior = {"kind": "raster", "file": str(tmp / "prior.npy"), "cell_m": CELL, "centre": list(CENTRE), "row0": "south"}
        base = {"kind": "coverage", "regions": [region], "sweep_width_m": sw, "altitude_m": level, "speed_m_s": 8,
                "altitude_ref": "amsl", "sweep_angle_deg": angle, "patterns": ["parallel_line"], "target": {"prior": prior}}
        scenario = {"format_version": 1, "name": f"hills{seed}", "terrain": {"file": str(dem)},
                    "vehicle": {"profile": "px4_iris_sitl", "overrides": {"battery_wh": 1000, "rtl_altitude_m": 300}},
                    "experiments": [dict(base, name="open"), dict(base, name="occluded", occlusion=True)]}
        sp = tmp / f"hills{seed}.json"
        sp.write_text(json.dumps(scenario))
        out = tmp / f"out{seed}"
        subprocess.run([sarbench, "run", str(sp), "--out", str(out), "--quiet", "--save-paths"], check=True,
                       stdout=subprocess.DEVNULL)
        ref = float(ground(Z, 0.0, 0.0))
        nominal = level - ref
        rows = {r["experiment"]: r for r in csv.DictReader(open(out / "results.csv"))}
        area = Polygon(region["polygon"])
        x0, y0 = CENTRE[0] - COLS * CELL / 2, CENTRE[1] - ROWS * CELL / 2
        centres = [(x0 + (i + 0.5) * CELL, y0 + (j + 0.5) * CELL) for j in range(ROWS) for i in range(COLS)]
        centres = [c for c in centres if area.contains(Point(c))]
        r = rows["occluded"]
        saved = [tuple(map(float, (q["x_m"], q["y_m"], q["z_m"])))
                 for q in csv.DictReader(open(out / "paths" / f"{r['trial']}.csv"))]
        path = [(0.0, 0.0, nominal)] + saved
        want = found_share(Z, path, ref, nominal, sw, centres)
        got = float(r["pos"]) / float(r["poa"])
        open_share = float(rows["open"]["pos"]) / float(rows["open"]["poa"])
        dev = abs(got - want)
        worst = max(worst, dev)
        hidden_most = max(hidden_most, open_share - got)
        ok = (r["status"] == "ok" and rows["open"]["status"] == "ok" and dev <= 0.01 and got <= open_share + 1e-12)
        failures += 0 if ok else 1
        print(f"{'ok  ' if ok else 'FAIL'} seed {seed} hills {len(hs)} level {level} m sw {sw} angle {angle}: "
              f"pos/poa {got:.4f} vs the sampler's {want:.4f}, without occlusion {open_share:.4f}")
print(f"largest difference {worst:.4f}; occlusion hides up to {hidden_most:.4f} of the prior")
if hidden_most < 0.01:
    print("FAIL: the hills hide nothing")
    failures += 1
print("ok" if failures == 0 else f"{failures} failures")
sys.exit(1 if failures else 0)
