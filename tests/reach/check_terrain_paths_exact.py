#!/usr/bin/env python3
"""Every saved reach path of a run over a terrain world keeps the UAV radius
plus the terrain's clearance_m from the ground, checked exactly and without
sarbench's mesh or FCL. The raster is read here with GDAL; each cell centre
goes from the raster's CRS to WGS84 with pyproj and into the scenario's
local east-north frame by hand (WGS84 to Earth-centred coordinates, rotated
at the origin); the ground is two triangles per square of four neighbouring
centres, split from (col, row) to (col + 1, row + 1), at the raster's
heights (metres above sea level, the world's z). Each path segment's
distance to each triangle near it is computed in closed form (zero if the
segment crosses the triangle, else the least of its end points' distances
to the triangle and its distances to the triangle's three edges), so a
capsule of radius + clearance round the segment is tested exactly, not by
sampling. sarbench places the raster by the affine map that fits its four
corners (docs/terrain.md); the checker measures how far that map puts any
cell centre from its exact projection (delta) and allows that much, plus
1e-5 m for FCL's tolerance. Also: each waypoint above the ground and
inside the window, the path from the start to within the goal tolerance,
the straight line from start to goal through the ground (the test is a
detour), every trial solved with --all-ok. Prints one line per planner.
Usage: check_terrain_paths_exact.py SCENARIO RUN_DIR [--all-ok] [--min-paths N]"""
import csv
import json
import math
import pathlib
import sys

import numpy as np
import pyproj
from osgeo import gdal

scenario_path = pathlib.Path(sys.argv[1])
scenario, run = json.loads(scenario_path.read_text()), pathlib.Path(sys.argv[2])
all_ok = "--all-ok" in sys.argv[3:]
min_paths = int(sys.argv[sys.argv.index("--min-paths") + 1]) if "--min-paths" in sys.argv[3:] else 1
FCL_TOLERANCE = 1e-5

A, F = 6378137.0, 1 / 298.257223563  # WGS84
E2 = F * (2 - F)


def ecef(lat, lon):
    la, lo = np.radians(lat), np.radians(lon)
    n = A / np.sqrt(1 - E2 * np.sin(la) ** 2)
    return np.stack([n * np.cos(la) * np.cos(lo), n * np.cos(la) * np.sin(lo), n * (1 - E2) * np.sin(la)], axis=-1)


def enu(lat, lon, origin):
    o = ecef(np.array(origin["lat_deg"]), np.array(origin["lon_deg"]))
    d = ecef(lat, lon) - o
    la, lo = math.radians(origin["lat_deg"]), math.radians(origin["lon_deg"])
    east = -math.sin(lo) * d[..., 0] + math.cos(lo) * d[..., 1]
    north = -math.sin(la) * math.cos(lo) * d[..., 0] - math.sin(la) * math.sin(lo) * d[..., 1] + math.cos(la) * d[..., 2]
    return east, north


class Ground:
    """The raster's cell centres in the local frame and their triangles."""

    def __init__(self, raster, origin):
        ds = gdal.Open(str(raster))
        if ds is None:
            sys.exit(f"FAIL: cannot read {raster}")
        z = ds.GetRasterBand(1).ReadAsArray().astype(float)
        nodata = ds.GetRasterBand(1).GetNoDataValue()
        if nodata is not None:
            z[z == nodata] = np.nan
        rows, cols = z.shape
        g = ds.GetGeoTransform()
        to_wgs84 = pyproj.Transformer.from_crs(pyproj.CRS.from_wkt(ds.GetProjection()), "EPSG:4326", always_xy=True)

        def local(u, v):  # pixel/line coordinates -> local metres
            X = g[0] + u * g[1] + v * g[2]
            Y = g[3] + u * g[4] + v * g[5]
            lon, lat = to_wgs84.transform(X, Y)
            return enu(np.asarray(lat), np.asarray(lon), origin)

        cc, rr = np.meshgrid(np.arange(cols) + 0.5, np.arange(rows) + 0.5)
        x, y = local(cc, rr)
        # The documented placement: the affine map fitting the four corners.
        corners = [np.array(local(u, v)) for u, v in ((0, rows), (cols, rows), (cols, 0), (0, 0))]
        U = ((corners[1] - corners[0]) + (corners[2] - corners[3])) / (2 * cols)
        V = ((corners[0] - corners[3]) + (corners[1] - corners[2])) / (2 * rows)
        o = sum(corners) / 4 - cols / 2 * U - rows / 2 * V
        ax = o[0] + cc * U[0] + rr * V[0]
        ay = o[1] + cc * U[1] + rr * V[1]
        self.delta = float(np.max(np.hypot(x - ax, y - ay)))
        self.v = np.stack([x, y, z], axis=-1)  # rows x cols x 3
        a = self.v[:-1, :-1].reshape(-1, 3)
        b = self.v[:-1, 1:].reshape(-1, 3)
        c = self.v[1:, :-1].reshape(-1, 3)
        d = self.v[1:, 1:].reshape(-1, 3)
        self.tri = np.concatenate([np.stack([a, b, d], axis=1), np.stack([a, d, c], axis=1)])  # n x 3 x 3
        self.tri = self.tri[~np.isnan(self.tri[:, :, 2]).any(axis=1)]
        self.lo = self.tri.min(axis=1)
        self.hi = self.tri.max(axis=1)

    def height(self, p):
        """The triangles' height above (x, y), NaN off them."""
        t = self.tri
        near = (self.lo[:, 0] <= p[0]) & (p[0] <= self.hi[:, 0]) & (self.lo[:, 1] <= p[1]) & (p[1] <= self.hi[:, 1])
        for a, b, c in t[near]:
            det = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
            u = ((p[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (p[1] - a[1])) / det
            v = ((b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1])) / det
            if u >= -1e-12 and v >= -1e-12 and u + v <= 1 + 1e-12:
                return a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2])
        return math.nan

    def segment_distance(self, p, q, reach):
        """Least distance from the segment p-q to the ground's triangles
        within `reach` of its bounding box (inf if none is)."""
        p, q = np.asarray(p, float), np.asarray(q, float)
        lo, hi = np.minimum(p, q) - reach, np.maximum(p, q) + reach
        near = np.all((self.hi >= lo) & (self.lo <= hi), axis=1)
        t = self.tri[near]
        if len(t) == 0:
            return math.inf
        A, B, C = t[:, 0], t[:, 1], t[:, 2]
        d = np.minimum(point_triangle(p, A, B, C), point_triangle(q, A, B, C))
        for E0, E1 in ((A, B), (B, C), (C, A)):
            d = np.minimum(d, segment_segment(p, q, E0, E1))
        d[segment_crosses(p, q, A, B, C)] = 0.0
        return float(d.min())


def dot(a, b):
    return np.sum(a * b, axis=-1)


def point_segment(p, a, b):
    ab = b - a
    l2 = dot(ab, ab)
    t = np.clip(np.where(l2 > 0, dot(p - a, ab) / np.where(l2 > 0, l2, 1), 0.0), 0.0, 1.0)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1)


def point_triangle(p, A, B, C):
    """Exact distance from the point p to each triangle: to its plane where
    the foot lies inside it, else to its nearest edge."""
    n = np.cross(B - A, C - A)
    nn = np.linalg.norm(n, axis=-1)
    h = dot(p - A, n) / nn
    foot = p - h[:, None] * n / nn[:, None]
    inside = (dot(np.cross(B - A, foot - A), n) >= 0) & (dot(np.cross(C - B, foot - B), n) >= 0) & \
             (dot(np.cross(A - C, foot - C), n) >= 0)
    edges = np.minimum(np.minimum(point_segment(p, A, B), point_segment(p, B, C)), point_segment(p, C, A))
    return np.where(inside, np.abs(h), edges)


def segment_segment(p1, q1, p2, q2):
    """Exact distance between the segment p1-q1 and each segment p2-q2
    (Ericson, Real-Time Collision Detection 5.1.9), vectorised."""
    d1, d2 = q1 - p1, q2 - p2
    r = p1 - p2
    a = dot(d1, d1) * np.ones(len(p2))
    e = dot(d2, d2)
    f = dot(d2, r)
    c = dot(d1, r)
    b = dot(d1, d2)
    denom = a * e - b * b
    s = np.where(denom > 1e-12 * a * e, np.clip((b * f - c * e) / np.where(denom > 0, denom, 1), 0, 1), 0.0)
    t = (b * s + f) / np.where(e > 0, e, 1)
    s = np.where(t < 0, np.clip(-c / a, 0, 1), np.where(t > 1, np.clip((b - c) / a, 0, 1), s))
    t = np.clip(t, 0, 1)
    c1 = p1 + s[:, None] * d1
    c2 = p2 + t[:, None] * d2
    return np.linalg.norm(c1 - c2, axis=-1)


def segment_crosses(p, q, A, B, C):
    """The segment p-q meets each triangle (Moeller-Trumbore; a segment in
    a triangle's plane counts through its end point and edge distances)."""
    d = q - p
    e1, e2 = B - A, C - A
    h = np.cross(np.broadcast_to(d, e2.shape), e2)
    a = dot(e1, h)
    ok = np.abs(a) > 1e-12
    a = np.where(ok, a, 1)
    s = p - A
    u = dot(s, h) / a
    qv = np.cross(s, e1)
    v = dot(np.broadcast_to(d, qv.shape), qv) / a
    t = dot(e2, qv) / a
    return ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0) & (t <= 1)


fail, by_planner = 0, {}
experiments = {e["name"]: e for e in scenario["experiments"]}
grounds = {}
for e in experiments.values():
    t = e["world"]["terrain"]
    raster = (scenario_path.parent / t["file"]).resolve()
    grounds[e["name"]] = Ground(raster, scenario["origin"])
    g = grounds[e["name"]]
    radius = max(e["uav_radius_m"]) if isinstance(e["uav_radius_m"], list) else e["uav_radius_m"]
    # The straight line must run through the ground: the planners detour.
    if g.segment_distance(e["start"], e["goal"], 0.0) > 0.0:
        print(f"FAIL: {e['name']}: the straight line from start to goal misses the ground; not a detour test")
        fail = 1
    print(f"{e['name']}: {len(g.tri)} triangles, placement delta {g.delta * 1000:.3f} mm")

rows = list(csv.DictReader(open(run / "results.csv", newline="")))
for row in rows:
    e = experiments[row["experiment"]]
    g = grounds[e["name"]]
    stats = by_planner.setdefault(row["algorithm"], {"trials": 0, "paths": 0, "clearance": math.inf})
    stats["trials"] += 1
    if row["status"] != "ok":
        if all_ok:
            print(f"FAIL: trial {row['trial']} ({row['algorithm']}, seed {row['seed']}): status {row['status']}")
            fail = 1
        continue
    path = [[float(v) for v in (r["x_m"], r["y_m"], r["z_m"])]
            for r in csv.DictReader(open(run / "paths" / f"{row['trial']}.csv", newline=""))]
    terrain = e["world"]["terrain"]
    need = float(row.get("uav_radius_m") or e["uav_radius_m"]) + terrain.get("clearance_m", 0.0)
    problems = []
    if len(path) < 2 or path[0] != [float(v) for v in e["start"]]:
        problems.append("does not begin at the start")
    if math.dist(path[-1], e["goal"]) > e["goal_tolerance_m"] + 1e-9:
        problems.append("ends outside the goal tolerance")
    if "window" in terrain and isinstance(terrain["window"]["min"], list):
        lo, hi = terrain["window"]["min"], terrain["window"]["max"]
        if any(not (lo[i] - 1e-9 <= p[i] <= hi[i] + 1e-9) for p in path for i in range(2)):
            problems.append("leaves the window")
    for p in path:
        ground = g.height(p)
        if not ground < p[2]:
            problems.append(f"has a waypoint ({p[0]:.2f}, {p[1]:.2f}, {p[2]:.2f}) not above the ground ({ground:.2f})")
            break
    # Triangles within `near` of a segment's box: every one closer than
    # `near` to the segment is among them, so a least distance below it is
    # the exact least distance to the whole ground.
    near = need + 1.0
    clearance = min(g.segment_distance(path[k], path[k + 1], near) for k in range(len(path) - 1))
    if clearance < need - FCL_TOLERANCE - g.delta:
        problems.append(f"passes {clearance:.6f} m from the ground (radius + clearance {need})")
    # sarbench's own figure (FCL's distance to its mesh) agrees.
    if not e["world"].get("obstacles") and row.get("min_clearance_m") and clearance < near:
        reported = float(row["min_clearance_m"])
        if abs(reported - clearance) > 1e-4 + g.delta:
            problems.append(f"has min_clearance_m {reported:.6f}, the exact distance is {clearance:.6f}")
    for p in problems:
        print(f"FAIL: trial {row['trial']} ({row['algorithm']}, seed {row['seed']}): path {p}")
        fail = 1
    stats["paths"] += 1
    stats["clearance"] = min(stats["clearance"], clearance)
for name, s in by_planner.items():
    print(f"{name}: {s['paths']}/{s['trials']} paths exactly clear of the ground, least distance {s['clearance']:.4f} m")
    if s["paths"] < min_paths:
        print(f"FAIL: {name}: {s['paths']} paths checked, expected at least {min_paths}")
        fail = 1
if not rows:
    print("FAIL: no trials")
    fail = 1
sys.exit(fail)
