#!/usr/bin/python3
"""Footprints over tilted planes z = a x + b y + c (GeoTIFFs written here
with GDAL, random a and b, several seeds): the coverage_ratio, overlap
and covered area of a terrain-following and a constant-height parallel
line equal an independent shapely computation within 1e-3. The script
builds the footprints on its own from the saved path (--save-paths) and
heights it reads from the GeoTIFF with GDAL (bilinear between cell
centres, in numpy): each segment, cut every metre, sweeps a trapezoid
whose sides are the sweep width x the true height above the ground / the
nominal height at its two ends, plus a square of the scaled side at each
end; one segment's pieces are one sweep (their union), different
segments' sweeps overlap as the flat model's do.
With a camera (its track spacing the sweep width) gsd_min_cm_px and
gsd_max_cm_px are the nominal GSD x the extremes of the height above the
ground over the path's vertices (a parallel line's track ends), and
terrain following keeps gsd_cm_px at the nominal.
Usage: check_tilted_coverage.py SARBENCH SOURCE_DIR"""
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
from shapely.geometry import Polygon, box
from shapely.ops import unary_union

sarbench = sys.argv[1]
CAMERA = {"sensor_width_mm": 13.2, "sensor_height_mm": 8.8, "focal_length_mm": 8.8, "image_width_px": 5472,
          "side_overlap_pct": 80, "front_overlap_pct": 70}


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


def square(px, py, dx, dy, h):
    nx, ny = -dy, dx
    return Polygon([(px - h * dx - h * nx, py - h * dy - h * ny), (px + h * dx - h * nx, py + h * dy - h * ny),
                    (px + h * dx + h * nx, py + h * dy + h * ny), (px - h * dx + h * nx, py - h * dy + h * ny)])


def sweeps(path, ground, ref, nominal, sw):
    """One polygon per segment: its pieces' trapezoids and its end squares."""
    out = []
    half = sw / 2
    scale = lambda x, y, z: max(0.0, (z + ref - ground(x, y)) / nominal)
    for (x0, y0, z0), (x1, y1, z1) in zip(path[:-1], path[1:]):
        L = math.hypot(x1 - x0, y1 - y0)
        if L == 0:
            continue
        dx, dy = (x1 - x0) / L, (y1 - y0) / L
        nx, ny = -dy, dx
        n = max(1, int(math.ceil(L)))
        pts = [(x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n, z0 + (z1 - z0) * k / n) for k in range(n + 1)]
        h = [half * scale(*p) for p in pts]
        parts = []
        for (p, hp), (q, hq) in zip(zip(pts[:-1], h[:-1]), zip(pts[1:], h[1:])):
            parts.append(Polygon([(p[0] - hp * nx, p[1] - hp * ny), (q[0] - hq * nx, q[1] - hq * ny),
                                  (q[0] + hq * nx, q[1] + hq * ny), (p[0] + hp * nx, p[1] + hp * ny)]))
        parts.append(square(x0, y0, dx, dy, h[0]))
        parts.append(square(x1, y1, dx, dy, h[-1]))
        out.append(unary_union(parts))
    return out


def figures(polys, area):
    cover = unary_union(polys).intersection(area)
    # Swept twice or more: the union of the pairwise intersections.
    pairs = []
    for i in range(len(polys)):
        for j in range(i + 1, len(polys)):
            if polys[i].intersects(polys[j]):
                pairs.append(polys[i].intersection(polys[j]))
    twice = unary_union(pairs).intersection(area) if pairs else Polygon()
    return cover.area / area.area, twice.area / area.area, cover.area


failures = 0
worst = 0.0
with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    for seed in range(5):
        rng = random.Random(100 + seed)
        a, b = rng.uniform(-0.12, 0.12), rng.uniform(-0.12, 0.12)
        c = rng.uniform(200, 2500)
        alt, sw = rng.choice([60, 80, 100]), rng.choice([15, 20, 30])
        angle = rng.choice([0, 30, 90])
        dem = tmp / f"plane{seed}.tif"
        write_plane(dem, a, b, c)
        region = {"name": "r", "polygon": [[0, 0], [300, 0], [300, 100], [150, 60], [0, 100]],
                  "holes": [[[40, 30], [70, 30], [70, 50], [40, 50]]],
                  "no_fly": [[[200, 10], [230, 10], [230, 40], [200, 40]]], "home": {"x_m": 0, "y_m": 0}}
        base = {"kind": "coverage", "regions": [region], "sweep_width_m": sw, "altitude_m": alt, "speed_m_s": 8,
                "sweep_angle_deg": angle, "patterns": ["parallel_line"]}
        scenario = {"format_version": 1, "name": f"plane{seed}", "terrain": {"file": str(dem)},
                    "vehicle": {"profile": "px4_iris_sitl", "overrides": {"battery_wh": 1000, "rtl_altitude_m": 200}},
                    "experiments": [dict(base, name="follow", altitude_ref="terrain"),
                                    dict(base, name="constant", altitude_ref="home")]}
        # With a camera: its track spacing is the sweep width, its GSD follows the height.
        cam = dict(base, camera=CAMERA)
        del cam["sweep_width_m"]
        scenario["experiments"] += [dict(cam, name="follow_cam", altitude_ref="terrain"),
                                    dict(cam, name="constant_cam", altitude_ref="home")]
        sp = tmp / f"plane{seed}.json"
        sp.write_text(json.dumps(scenario))
        out = tmp / f"out{seed}"
        subprocess.run([sarbench, "run", str(sp), "--out", str(out), "--quiet", "--save-paths"], check=True,
                       stdout=subprocess.DEVNULL)
        ground = Ground(dem)
        ref = ground(0.0, 0.0)
        outer = Polygon(region["polygon"], [region["holes"][0]])
        area = outer.difference(Polygon(region["no_fly"][0]))
        for row in csv.DictReader(open(out / "results.csv")):
            path = [tuple(map(float, (r["x_m"], r["y_m"], r["z_m"])))
                    for r in csv.DictReader(open(out / "paths" / f"{row['trial']}.csv"))]
            sw = float(row["sweep_width_m"])
            ratio, overlap, covered = figures(sweeps(path, ground, ref, alt, sw), area)
            if row["experiment"].endswith("_cam"):
                # A parallel line's vertices are its tracks' ends: the extremes of
                # the height above the ground along the tracks (linear on a plane).
                nominal = alt * CAMERA["sensor_width_mm"] / CAMERA["focal_length_mm"] / CAMERA["image_width_px"] * 100
                k = [(z + ref - ground(x, y)) / alt for x, y, z in path]
                for col, want in (("gsd_min_cm_px", nominal * min(k)), ("gsd_max_cm_px", nominal * max(k))):
                    if abs(float(row[col]) - want) > 1e-6 * want:
                        print(f"FAIL seed {seed} {row['experiment']}: {col} {row[col]}, expected {want}")
                        failures += 1
                mean = float(row["gsd_cm_px"])
                if not (float(row["gsd_min_cm_px"]) - 1e-12 <= mean <= float(row["gsd_max_cm_px"]) + 1e-12):
                    print(f"FAIL seed {seed} {row['experiment']}: gsd_cm_px {mean} outside [min, max]")
                    failures += 1
                if row["experiment"] == "follow_cam" and abs(mean - nominal) > 1e-9 * nominal:
                    print(f"FAIL seed {seed}: terrain following gsd_cm_px {mean}, nominal {nominal}")
                    failures += 1
            got = float(row["coverage_ratio"]), float(row["overlap_ratio"]), float(row["covered_area_m2"])
            dev = max(abs(got[0] - ratio), abs(got[1] - overlap), abs(got[2] - covered) / area.area)
            worst = max(worst, dev)
            # The flat footprint for comparison: what the nominal side gives.
            flat = figures(sweeps([(x, y, 0.0) for x, y, _ in path], lambda x, y: 0.0, alt, alt, sw), area)[0]
            ok = row["status"] == "ok" and dev <= 1e-3
            failures += 0 if ok else 1
            gsd = f", gsd {float(row['gsd_min_cm_px']):.3f}/{float(row['gsd_cm_px']):.3f}/{float(row['gsd_max_cm_px']):.3f} cm/px" if row["gsd_cm_px"] else ""
            print(f"{'ok  ' if ok else 'FAIL'} seed {seed} {row['experiment']:12} a={a:+.3f} b={b:+.3f} alt={alt} "
                  f"sw={sw:g} angle={angle}: coverage {got[0]:.6f} vs shapely {ratio:.6f} (flat footprint {flat:.4f}), "
                  f"overlap {got[1]:.6f} vs {overlap:.6f}, status {row['status']}{gsd}")
print(f"largest difference {worst:.2e}")
print("ok" if failures == 0 else f"{failures} failures")
sys.exit(1 if failures else 0)
