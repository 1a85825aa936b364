#!/usr/bin/env python3
"""Every saved reach path of a run is clear of every obstacle of its
scenario by at least the UAV radius, checked without FCL: the distance from
a point to each solid (cylinder, cone, sphere, box) from first principles,
minimised exactly along each segment by a golden-section search (each solid
is convex, so the distance is a convex function along a segment and the
search converges to its minimum). Also: every waypoint inside the bounds,
the path from the start to within the goal tolerance, and every trial solved
when --all-ok is given. Prints one line per planner.
Usage: check_reach_paths_exact.py SCENARIO RUN_DIR [--all-ok]"""
import csv
import json
import math
import pathlib
import sys

scenario, run = json.loads(pathlib.Path(sys.argv[1]).read_text()), pathlib.Path(sys.argv[2])
all_ok = "--all-ok" in sys.argv[3:]
TOLERANCE = 1e-5  # FCL's GJK tolerance, the only slack the checker has


def seg2(p, a, b):
    ab = (b[0] - a[0], b[1] - a[1])
    l2 = ab[0] ** 2 + ab[1] ** 2
    t = 0.0 if l2 == 0 else min(1.0, max(0.0, ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / l2))
    return math.hypot(p[0] - a[0] - t * ab[0], p[1] - a[1] - t * ab[1])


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


def segment_distance(o, a, b):
    f = lambda t: distance(o, [a[i] + t * (b[i] - a[i]) for i in range(3)])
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
rows = list(csv.DictReader(open(run / "results.csv", newline="")))
fail, by_planner = 0, {}
for row in rows:
    e = experiments[row["experiment"]]
    stats = by_planner.setdefault(row["algorithm"], {"trials": 0, "paths": 0, "clearance": math.inf})
    stats["trials"] += 1
    if row["status"] != "ok":
        if all_ok:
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
    clearance = min(segment_distance(o, path[k], path[k + 1])
                    for o in e["world"]["obstacles"] for k in range(len(path) - 1))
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
