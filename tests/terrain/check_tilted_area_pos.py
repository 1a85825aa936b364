#!/usr/bin/python3
"""The area evaluation of a prior at the true footprint (docs/terrain.md):
tilted planes z = a x + b y + c (GeoTIFFs written here with GDAL, random a
and b, several seeds) under a uniform raster prior (a .npy of ones, 10 m
cells) with "evaluate": "area", flown at a constant height above home and
following the terrain, with the footprint and the disc model: pos equals
an independent shapely computation within 1e-3. The script sweeps the
sensor on its own along the search path (the home at altitude, then the
saved path, --save-paths), heights from the GeoTIFF (bilinear, numpy):
each segment cut every metre, each piece sweeping the convex hull of the
sensor at its two ends (a square aligned with the segment of side sweep
width x the true height above the ground / the nominal height, or a disc
of radius r (0.3-0.45 x the sweep width, leaving gaps) scaled alike, shapely's 64-segment circles); pos is the sum
over the prior's cells whose centres lie in the searchable area of their
mass x the share of the cell under the union of the sweeps.
Usage: check_tilted_area_pos.py SARBENCH SOURCE_DIR"""
import csv
import json
import random
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from shapely.geometry import Point, Polygon, box
from shapely.ops import unary_union

from osgeo import gdal

sarbench = sys.argv[1]
CELL, COLS, ROWS, CENTRE = 10.0, 34, 14, (150.0, 50.0)  # the prior raster: x -20..320, y -20..120


def write_plane(path, a, b, c):
    cols, rows = 50, 30  # 10 m cells over x -100..400, y -100..200 (local metres, no CRS)
    x0, y1 = -100.0, 200.0
    xc = x0 + 10 * (np.arange(cols) + 0.5)
    yc = y1 - 10 * (np.arange(rows) + 0.5)
    X, Y = np.meshgrid(xc, yc)
    ds = gdal.GetDriverByName("GTiff").Create(str(path), cols, rows, 1, gdal.GDT_Float64)
    ds.SetGeoTransform([x0, 10, 0, y1, 0, -10])
    ds.GetRasterBand(1).WriteArray(a * X + b * Y + c)
    ds = None


class Ground:
    """Bilinear heights between cell centres of a north-up raster read with GDAL."""

    def __init__(self, path):
        ds = gdal.Open(str(path))
        self.z = ds.GetRasterBand(1).ReadAsArray().astype(float)
        self.gt = ds.GetGeoTransform()

    def __call__(self, x, y):
        x0, dx, _, y0, _, dy = self.gt
        c = (x - x0) / dx - 0.5
        r = (y - y0) / dy - 0.5
        rows, cols = self.z.shape
        c = min(max(c, 0.0), cols - 1.0)
        r = min(max(r, 0.0), rows - 1.0)
        c0, r0 = min(int(c), cols - 2), min(int(r), rows - 2)
        fc, fr = c - c0, r - r0
        z = self.z
        top = z[r0, c0] + fc * (z[r0, c0 + 1] - z[r0, c0])
        bot = z[r0 + 1, c0] + fc * (z[r0 + 1, c0 + 1] - z[r0 + 1, c0])
        return top + fr * (bot - top)


def sweeps(path, ground, ref, nominal, sw, radius):
    half = sw / 2
    scale = lambda x, y, z: max(0.0, (z + ref - ground(x, y)) / nominal)
    parts = []
    for (x0, y0, z0), (x1, y1, z1) in zip(path[:-1], path[1:]):
        L = float(np.hypot(x1 - x0, y1 - y0))
        if L == 0:
            continue
        dx, dy = (x1 - x0) / L, (y1 - y0) / L
        nx, ny = -dy, dx
        n = max(1, int(np.ceil(L)))
        pts = [(x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n, z0 + (z1 - z0) * k / n) for k in range(n + 1)]
        ks = [scale(*p) for p in pts]
        for (p, kp), (q, kq) in zip(zip(pts[:-1], ks[:-1]), zip(pts[1:], ks[1:])):
            if radius is None:
                corners = []
                for (cx, cy), h in (((p[0], p[1]), half * kp), ((q[0], q[1]), half * kq)):
                    for sd in (-1, 1):
                        for sn in (-1, 1):
                            corners.append((cx + sd * h * dx + sn * h * nx, cy + sd * h * dy + sn * h * ny))
                parts.append(Polygon(corners).convex_hull)
            else:
                discs = [Point(p[0], p[1]).buffer(radius * kp, 64), Point(q[0], q[1]).buffer(radius * kq, 64)]
                parts.append(unary_union(discs).convex_hull)
    return unary_union(parts)


failures = 0
worst = 0.0
spread = 0.0  # how far the true size moves pos from the nominal one
with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    np.save(tmp / "prior.npy", np.ones((ROWS, COLS)))
    for seed in range(4):
        rng = random.Random(400 + seed)
        a, b = rng.uniform(-0.12, 0.12), rng.uniform(-0.12, 0.12)
        c = rng.uniform(200, 2500)
        alt, sw = rng.choice([60, 80, 100]), rng.choice([15, 20, 30])
        radius = rng.uniform(0.3, 0.45) * sw  # gaps between the discs' lanes at the nominal size
        angle = rng.choice([0, 30, 90])
        dem = tmp / f"plane{seed}.tif"
        write_plane(dem, a, b, c)
        region = {"name": "r", "polygon": [[0, 0], [300, 0], [300, 100], [150, 60], [0, 100]],
                  "holes": [[[40, 30], [70, 30], [70, 50], [40, 50]]],
                  "no_fly": [[[200, 10], [230, 10], [230, 40], [200, 40]]], "home": {"x_m": 0, "y_m": 0}}
        prior = {"kind": "raster", "file": str(tmp / "prior.npy"), "cell_m": CELL, "centre": list(CENTRE),
                 "row0": "south", "evaluate": "area"}
        base = {"kind": "coverage", "regions": [region], "sweep_width_m": sw, "altitude_m": alt, "speed_m_s": 8,
                "sweep_angle_deg": angle, "patterns": ["parallel_line"]}
        exps = []
        for ref_name in ("terrain", "home"):
            exps.append(dict(base, name=f"{ref_name}_footprint", altitude_ref=ref_name, target={"prior": prior}))
            exps.append(dict(base, name=f"{ref_name}_disc", altitude_ref=ref_name,
                             target={"prior": prior, "detection": {"kind": "disc", "radius_m": radius}}))
        scenario = {"format_version": 1, "name": f"plane{seed}", "terrain": {"file": str(dem)},
                    "vehicle": {"profile": "px4_iris_sitl", "overrides": {"battery_wh": 1000, "rtl_altitude_m": 200}},
                    "experiments": exps}
        sp = tmp / f"plane{seed}.json"
        sp.write_text(json.dumps(scenario))
        out = tmp / f"out{seed}"
        subprocess.run([sarbench, "run", str(sp), "--out", str(out), "--quiet", "--save-paths"], check=True,
                       stdout=subprocess.DEVNULL)
        ground = Ground(dem)
        ref = ground(0.0, 0.0)
        outer = Polygon(region["polygon"], [region["holes"][0]])
        area = outer.difference(Polygon(region["no_fly"][0]))
        x0, y0 = CENTRE[0] - COLS * CELL / 2, CENTRE[1] - ROWS * CELL / 2
        cells = [box(x0 + i * CELL, y0 + j * CELL, x0 + (i + 1) * CELL, y0 + (j + 1) * CELL)
                 for j in range(ROWS) for i in range(COLS)]
        counted = [cl for cl in cells if area.contains(cl.centroid)]
        mass = 1.0 / len(cells)
        for row in csv.DictReader(open(out / "results.csv")):
            saved = [tuple(map(float, (r["x_m"], r["y_m"], r["z_m"])))
                     for r in csv.DictReader(open(out / "paths" / f"{row['trial']}.csv"))]
            # The search path: from the home at the takeoff's altitude (on a
            # plane terrain following adds no waypoint to the leg out).
            path = [(0.0, 0.0, float(alt))] + saved
            disc = row["experiment"].endswith("_disc")
            union = sweeps(path, ground, ref, alt, float(row["sweep_width_m"]), radius if disc else None)
            want = sum(mass * cl.intersection(union).area / cl.area for cl in counted)
            flat = sweeps([(x, y, 0.0) for x, y, _ in path], lambda x, y: 0.0, alt, alt, float(row["sweep_width_m"]),
                          radius if disc else None)
            at_nominal = sum(mass * cl.intersection(flat).area / cl.area for cl in counted)
            got, poa = float(row["pos"]), float(row["poa"])
            dev = abs(got - want)
            worst = max(worst, dev)
            spread = max(spread, abs(want - at_nominal))
            ok = row["status"] == "ok" and dev <= 1e-3 and abs(poa - mass * len(counted)) < 1e-12
            failures += 0 if ok else 1
            print(f"{'ok  ' if ok else 'FAIL'} seed {seed} {row['experiment']:17} a={a:+.3f} b={b:+.3f} alt={alt} "
                  f"sw={sw} r={radius:.1f} angle={angle}: pos {got:.6f} vs shapely {want:.6f} "
                  f"(at the nominal size {at_nominal:.4f}), poa {poa:.4f}, status {row['status']}")
print(f"largest difference {worst:.2e}; the true size moves pos by up to {spread:.4f}")
if spread < 5e-3:
    print("FAIL: no case where the true size matters")
    failures += 1
print("ok" if failures == 0 else f"{failures} failures")
sys.exit(1 if failures else 0)
