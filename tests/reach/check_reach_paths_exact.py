#!/usr/bin/env python3
"""Every saved reach path of a run is clear of every obstacle of its
scenario by at least the UAV radius, checked without FCL: the distance from
a point to each solid (cylinder, cone, sphere, box) from first principles,
minimised exactly along each segment by a golden-section search (each solid
is convex, so the distance is a convex function along a segment and the
search converges to its minimum). Buildings (the world's "buildings" file)
are read here on their own: ogr2ogr turns the file into WGS84 GeoJSON, the
local east-north-up frame of the scenario's origin is computed by hand
(WGS84 to Earth-centred coordinates, rotated at the origin), and each
footprint prism's distance comes from the polygon itself, non-convex or
not (see prism_segment_distance). Also: every waypoint inside the bounds,
the path from the start to within the goal tolerance, and every trial solved
when --all-ok is given (--all-ok-except NAME: all but planner NAME's).
Prints one line per planner.
Usage: check_reach_paths_exact.py SCENARIO RUN_DIR [--all-ok | --all-ok-except NAME]"""
import csv
import json
import math
import pathlib
import re
import subprocess
import sys

scenario_path = pathlib.Path(sys.argv[1])
scenario, run = json.loads(scenario_path.read_text()), pathlib.Path(sys.argv[2])
all_ok = "--all-ok" in sys.argv[3:] or "--all-ok-except" in sys.argv[3:]
may_fail = sys.argv[sys.argv.index("--all-ok-except") + 1] if "--all-ok-except" in sys.argv[3:] else None
TOLERANCE = 1e-5  # FCL's GJK tolerance, the only slack the checker has


def seg2(p, a, b):
    ab = (b[0] - a[0], b[1] - a[1])
    l2 = ab[0] ** 2 + ab[1] ** 2
    t = 0.0 if l2 == 0 else min(1.0, max(0.0, ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / l2))
    return math.hypot(p[0] - a[0] - t * ab[0], p[1] - a[1] - t * ab[1])


A, F = 6378137.0, 1 / 298.257223563  # WGS84
E2 = F * (2 - F)


def ecef(lat, lon, h):
    la, lo = math.radians(lat), math.radians(lon)
    n = A / math.sqrt(1 - E2 * math.sin(la) ** 2)
    return ((n + h) * math.cos(la) * math.cos(lo), (n + h) * math.cos(la) * math.sin(lo), (n * (1 - E2) + h) * math.sin(la))


def enu(lat, lon, origin):
    """East and north metres of a point on the ellipsoid from the origin."""
    o = ecef(origin["lat_deg"], origin["lon_deg"], origin.get("alt_m", 0.0))
    d = [a - b for a, b in zip(ecef(lat, lon, 0.0), o)]
    la, lo = math.radians(origin["lat_deg"]), math.radians(origin["lon_deg"])
    east = -math.sin(lo) * d[0] + math.cos(lo) * d[1]
    north = -math.sin(la) * math.cos(lo) * d[0] - math.sin(la) * math.sin(lo) * d[1] + math.cos(la) * d[2]
    return east, north


def read_buildings(b):
    """The prisms and the bounds (footprints plus margin) of a "buildings" object."""
    path = pathlib.Path(b["file"])
    path = path if path.is_absolute() else scenario_path.parent / path
    text = subprocess.run(["ogr2ogr", "-f", "GeoJSON", "-t_srs", "EPSG:4326", "/vsistdout/", str(path)],
                          check=True, capture_output=True, text=True).stdout
    prop, scale = b.get("height_property", "height_m"), b.get("height_scale", 1.0)
    prisms = []
    for f in json.loads(text)["features"]:
        g = f["geometry"]
        if g is None or g["type"] not in ("Polygon", "MultiPolygon"):
            continue
        value = (f["properties"] or {}).get(prop)
        if value is None:
            height = b["default_height_m"]
        else:
            height = float(re.sub(r"\s*m$", "", str(value))) * scale
        for poly in ([g["coordinates"]] if g["type"] == "Polygon" else g["coordinates"]):
            rings = [[enu(lat, lon, scenario["origin"]) for lon, lat in ring[:-1]] for ring in poly]
            prisms.append({"kind": "prism", "rings": rings, "base": 0.0, "height": height})
    margin = b.get("margin_m", 20.0)
    xs = [p[0] for o in prisms for r in o["rings"] for p in r]
    ys = [p[1] for o in prisms for r in o["rings"] for p in r]
    top = max(o["height"] for o in prisms)
    return prisms, [min(xs) - margin, min(ys) - margin, 0.0], [max(xs) + margin, max(ys) + margin, top + max(margin, 1.0)]


def footprint_contains(rings, x, y):
    inside = False
    for r in rings:
        for i in range(len(r)):
            (xi, yi), (xj, yj) = r[i], r[i - 1]
            if (yi > y) != (yj > y) and x < xj + (y - yj) * (xi - xj) / (yi - yj):
                inside = not inside
    return inside


def slab_gap(o, z):
    return max(o["base"] - z, z - (o["base"] + o["height"]), 0.0)


def wall_distance(o, a, b, p):
    return math.hypot(seg2(p, a, b), slab_gap(o, p[2]))


def prism_distance(o, p):
    if footprint_contains(o["rings"], p[0], p[1]):
        return slab_gap(o, p[2])
    return min(wall_distance(o, r[i], r[(i + 1) % len(r)], p) for r in o["rings"] for i in range(len(r)))


def box_gap(lo1, hi1, lo2, hi2):
    """A lower bound: the distance between two axis-aligned boxes."""
    return math.sqrt(sum(max(lo2[i] - hi1[i], lo1[i] - hi2[i], 0.0) ** 2 for i in range(len(lo1))))


def prism_segment_distance(o, a, b, below=math.inf):
    """Exact although the footprint need not be convex: above the footprint
    (between the crossings of the segment's shadow with the rings) a point
    is the vertical gap away, linear in z; everywhere at least the nearest
    wall's distance away, exactly that outside; each wall is convex."""
    d = [b[i] - a[i] for i in range(3)]
    ts = [0.0, 1.0]
    for r in o["rings"]:
        for i in range(len(r)):
            p, q = r[i], r[(i + 1) % len(r)]
            e = (q[0] - p[0], q[1] - p[1])
            den = d[0] * e[1] - d[1] * e[0]
            if den == 0:
                continue
            t = ((p[0] - a[0]) * e[1] - (p[1] - a[1]) * e[0]) / den
            s = ((p[0] - a[0]) * d[1] - (p[1] - a[1]) * d[0]) / den
            if 0 < t < 1 and 0 <= s <= 1:
                ts.append(t)
    ts.sort()
    best = math.inf
    at = lambda t: [a[i] + t * d[i] for i in range(3)]
    for t0, t1 in zip(ts, ts[1:]):
        m = at(0.5 * (t0 + t1))
        if not footprint_contains(o["rings"], m[0], m[1]):
            continue
        z0, z1 = at(t0)[2], at(t1)[2]
        if min(z0, z1) <= o["base"] + o["height"] and max(z0, z1) >= o["base"]:
            return 0.0
        best = min(best, slab_gap(o, z0), slab_gap(o, z1))
    # Walls whose box is farther than the best so far cannot be nearer.
    slo, shi = [min(a[i], b[i]) for i in range(3)], [max(a[i], b[i]) for i in range(3)]
    for r in o["rings"]:
        for i in range(len(r)):
            w0, w1 = r[i], r[(i + 1) % len(r)]
            wlo = [min(w0[0], w1[0]), min(w0[1], w1[1]), o["base"]]
            whi = [max(w0[0], w1[0]), max(w0[1], w1[1]), o["base"] + o["height"]]
            if box_gap(slo, shi, wlo, whi) >= min(best, below):
                continue
            best = min(best, golden(lambda t: wall_distance(o, w0, w1, at(t))))
    return best


def distance(o, p):
    kind = o["kind"]
    if kind == "sphere":
        return max(math.dist(p, o["centre"]) - o["radius"], 0.0)
    if kind == "box":
        c, s, yaw = o["centre"], o["size"], math.radians(o.get("yaw_deg", 0.0))
        dx, dy, dz = p[0] - c[0], p[1] - c[1], p[2] - c[2]
        lx = math.cos(yaw) * dx + math.sin(yaw) * dy
        ly = -math.sin(yaw) * dx + math.cos(yaw) * dy
        e = [max(abs(lx) - s[0] / 2, 0.0), max(abs(ly) - s[1] / 2, 0.0), max(abs(dz) - s[2] / 2, 0.0)]
        return math.sqrt(sum(v * v for v in e))
    b, r, h = o["base"], o["radius"], o["height"]
    rho, z = math.hypot(p[0] - b[0], p[1] - b[1]), p[2] - b[2]
    if kind == "cylinder":
        return math.hypot(max(rho - r, 0.0), max(-z, z - h, 0.0))
    if kind == "cone":  # the triangle (0,0), (r,0), (0,h) in (rho, z)
        if 0.0 <= z <= h and rho <= r * (1.0 - z / h):
            return 0.0
        q = (rho, z)
        return min(seg2(q, (0, 0), (r, 0)), seg2(q, (r, 0), (0, h)), seg2(q, (0, h), (0, 0)))
    sys.exit(f"FAIL: unknown obstacle kind {kind}")


def segment_distance(o, a, b, below=math.inf):
    """The distance from segment ab to obstacle o; for a prism, any value
    >= below when the true distance is >= below (a bound for the minimum)."""
    if o["kind"] == "prism":
        return prism_distance(o, a) if a == b else prism_segment_distance(o, a, b, below)
    return golden(lambda t: distance(o, [a[i] + t * (b[i] - a[i]) for i in range(3)]))


def golden(f):
    """The minimum of a convex function of t over [0, 1]."""
    g = (math.sqrt(5.0) - 1.0) / 2.0
    lo, hi = 0.0, 1.0
    x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
    f1, f2 = f(x1), f(x2)
    while hi - lo > 1e-12:
        if f1 <= f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - g * (hi - lo)
            f1 = f(x1)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + g * (hi - lo)
            f2 = f(x2)
    return min(f(0.0), f(1.0), f1, f2)


experiments = {e["name"]: e for e in scenario["experiments"]}
for e in experiments.values():
    w = e["world"]
    w.setdefault("obstacles", [])
    if "buildings" in w:
        prisms, lo, hi = read_buildings(w["buildings"])
        w["obstacles"] = w["obstacles"] + prisms
        w.setdefault("bounds", {"min": lo, "max": hi})
rows = list(csv.DictReader(open(run / "results.csv", newline="")))
fail, by_planner = 0, {}
for row in rows:
    e = experiments[row["experiment"]]
    stats = by_planner.setdefault(row["algorithm"], {"trials": 0, "paths": 0, "clearance": math.inf})
    stats["trials"] += 1
    if row["status"] != "ok":
        if all_ok and row["algorithm"] != may_fail:
            print(f"FAIL: trial {row['trial']} ({row['algorithm']}, seed {row['seed']}): status {row['status']}")
            fail = 1
        continue
    path = [[float(v) for v in (r["x_m"], r["y_m"], r["z_m"])]
            for r in csv.DictReader(open(run / "paths" / f"{row['trial']}.csv", newline=""))]
    lo, hi = e["world"]["bounds"]["min"], e["world"]["bounds"]["max"]
    problems = []
    if len(path) < 2 or path[0] != [float(v) for v in e["start"]]:
        problems.append("does not begin at the start")
    if math.dist(path[-1], e["goal"]) > e["goal_tolerance_m"] + 1e-9:
        problems.append("ends outside the goal tolerance")
    if any(not (lo[i] - 1e-9 <= p[i] <= hi[i] + 1e-9) for p in path for i in range(3)):
        problems.append("leaves the bounds")
    clearance = math.inf
    for k in range(len(path) - 1):
        for o in e["world"]["obstacles"]:
            clearance = min(clearance, segment_distance(o, path[k], path[k + 1], clearance))
    if clearance < e["uav_radius_m"] - TOLERANCE:
        problems.append(f"passes {clearance:.6f} m from an obstacle (radius {e['uav_radius_m']})")
    for p in problems:
        print(f"FAIL: trial {row['trial']} ({row['algorithm']}, seed {row['seed']}): path {p}")
        fail = 1
    stats["paths"] += 1
    stats["clearance"] = min(stats["clearance"], clearance)
for name, s in by_planner.items():
    print(f"{name}: {s['paths']}/{s['trials']} paths exactly clear, least clearance {s['clearance']:.4f} m")
if not rows:
    print("FAIL: no trials")
    fail = 1
sys.exit(fail)
