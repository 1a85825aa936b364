#!/usr/bin/env python3
"""No saved path of a prior-aware pattern leaves its region or, with a
fleet, its vehicle's part (checked with shapely, independently of sarbench).

usage: check_prior_paths_inside.py SARBENCH

Runs generated scenarios (a parcel from a GIS file, a U-shaped area with a
hole and a no-fly zone across its boundary, home inside and outside; one
vehicle and fleets of 2 and 3, strips and balanced; gaussian and raster
priors) with `run --save-paths` and checks every path of every prior-aware
pattern: each segment within the region's outer rings (holes may be
crossed; the home legs are not in the saved path), and with a fleet within
its part, the region cut by lines along the partition direction: for
strips the equal-area cuts computed here by bisection with shapely, for
balanced the vehicles' paths in order across, none overlapping the next.
"""
import atexit, csv, json, math, os, shutil, subprocess, sys, tempfile

import numpy as np
from shapely.geometry import LineString, Point, Polygon
from shapely.prepared import prep

TOL = 1e-3  # metres
sarbench = sys.argv[1]
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
work = tempfile.mkdtemp()
atexit.register(shutil.rmtree, work, True)
failures = []


def npy(path, a):
    a = np.ascontiguousarray(a, dtype="<f8")
    np.save(path, a)


U = [[0, 0], [420, 0], [420, 260], [300, 260], [300, 90], [130, 90], [130, 260], [0, 260]]
U_HOLE = [[40, 150], [90, 150], [90, 210], [40, 210]]
U_ZONE = [[380, 120], [440, 120], [440, 180], [380, 180]]  # across the outer boundary
ny, nx = 40, 60
yy, xx = np.mgrid[0:ny, 0:nx]
raster = 0.05 + np.exp(-(((xx * 10 - 50) - 350) ** 2 + ((yy * 10 - 50) - 200) ** 2) / (2 * 90.0 ** 2))
npy(os.path.join(work, "u.npy"), raster)

cases = []
for home in ({"x_m": 10, "y_m": 10}, {"x_m": -80, "y_m": -60}):
    for prior in ({"kind": "gaussian", "centre": [350, 200], "sigma_m": 90, "grid_m": 4},
                  {"kind": "raster", "file": os.path.join(work, "u.npy"), "cell_m": 10, "centre": [250, 150],
                   "row0": "south", "crop_radius_m": 260}):
        cases.append(({"name": "u", "polygon": U, "holes": [U_HOLE], "no_fly": [U_ZONE], "home": home},
                      prior, 12, 2500, None))
cases.append(({"name": "parcel", "file": os.path.join(root, "scenarios/areas/f2c_test_field.geojson"), "home": "centre"},
              {"kind": "gaussian", "centre": [0, 0], "sigma_m": 80}, 20, 2000,
              {"lat_deg": 51.5118, "lon_deg": 6.0632, "alt_m": 0}))

checked = 0
for n, (region, prior, sw, budget, origin) in enumerate(cases):
    scenario = {"format_version": 1, "name": "inside", "seed": 1, "experiments": [{
        "name": "e", "kind": "coverage", "regions": [region], "sweep_width_m": sw, "altitude_m": 30, "speed_m_s": 8,
        "patterns": ["density_strips", "greedy_lookahead", {"name": "orienteering", "params": {"iterations": 60}}],
        "fleet": {"vehicles": [1, 2, 3], "partition": ["strips", "balanced"]},
        "target": {"prior": prior}, "budget": {"path_length_m": budget, "per": "vehicle"}}]}
    if origin:
        scenario["origin"] = origin
    path = os.path.join(work, f"s{n}.json")
    json.dump(scenario, open(path, "w"))
    out = os.path.join(work, f"out{n}")
    subprocess.run([sarbench, "run", path, "--out", out, "--save-paths", "--quiet"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    # The region in local metres: the U area is given so; the parcel's ring
    # from the GeoJSON through the local east-north-up frame of the origin
    # (WGS84 to ECEF to ENU, computed here).
    if "polygon" in region:
        outer = Polygon(region["polygon"])
        searchable = Polygon(region["polygon"], [region["holes"][0]]).difference(Polygon(region["no_fly"][0]))
    else:
        import math as m
        gj = json.load(open(region["file"]))
        ring = gj["features"][0]["geometry"]["coordinates"][0]
        lat0, lon0 = m.radians(origin["lat_deg"]), m.radians(origin["lon_deg"])
        a, f = 6378137.0, 1 / 298.257223563
        e2 = f * (2 - f)

        def ecef(lat, lon, h=0.0):
            nn = a / m.sqrt(1 - e2 * m.sin(lat) ** 2)
            return ((nn + h) * m.cos(lat) * m.cos(lon), (nn + h) * m.cos(lat) * m.sin(lon),
                    (nn * (1 - e2) + h) * m.sin(lat))
        x0, y0, z0 = ecef(lat0, lon0)
        pts = []
        for lon, lat, *_ in ring:
            x, y, z = ecef(m.radians(lat), m.radians(lon))
            dx, dy, dz = x - x0, y - y0, z - z0
            east = -m.sin(lon0) * dx + m.cos(lon0) * dy
            north = -m.sin(lat0) * m.cos(lon0) * dx - m.sin(lat0) * m.sin(lon0) * dy + m.cos(lat0) * dz
            pts.append((east, north))
        outer = Polygon(pts)
        searchable = outer
    minx, miny, maxx, maxy = outer.bounds
    direction = 0.0 if maxx - minx >= maxy - miny else 90.0
    d = (math.cos(math.radians(direction)), math.sin(math.radians(direction)))
    nrm = (-d[1], d[0])

    def across(p):
        return p[0] * nrm[0] + p[1] * nrm[1]

    def band(lo, hi):
        # The half-planes lo <= across <= hi as a large rotated box.
        big = 1e6
        c = [(-big * d[0] + lo * nrm[0], -big * d[1] + lo * nrm[1]), (big * d[0] + lo * nrm[0], big * d[1] + lo * nrm[1]),
             (big * d[0] + hi * nrm[0], big * d[1] + hi * nrm[1]), (-big * d[0] + hi * nrm[0], -big * d[1] + hi * nrm[1])]
        return Polygon(c)

    def strip_cuts(k):
        lo_all = min(across(p) for p in outer.exterior.coords) - 1
        hi_all = max(across(p) for p in outer.exterior.coords) + 1
        total = searchable.area
        cuts = []
        for j in range(1, k):
            want, lo, hi = total * j / k, lo_all, hi_all
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                if searchable.intersection(band(lo_all, mid)).area < want:
                    lo = mid
                else:
                    hi = mid
            cuts.append(0.5 * (lo + hi))
        return [lo_all] + cuts + [hi_all]

    zone = outer.buffer(TOL)
    for row in csv.DictReader(open(os.path.join(out, "results.csv"))):
        if row["status"] != "ok":
            failures.append(f"case {n} trial {row['trial']} {row['algorithm']} {row['params']}: {row['status']} {row['error']}")
            continue
        k = int(row["vehicles"] or 1)
        files = [f"{row['trial']}.csv"] if k == 1 else [f"{row['trial']}-v{v}.csv" for v in range(1, k + 1)]
        paths = []
        for fn in files:
            with open(os.path.join(out, "paths", fn)) as fh:
                pts = [(float(r["x_m"]), float(r["y_m"])) for r in csv.DictReader(fh)]
            paths.append(pts)
        sampled = {}

        def samples_of(pts):
            key = id(pts)
            if key not in sampled:
                out = []
                for p, q in zip(pts, pts[1:]):
                    steps = max(1, int(math.ceil(math.dist(p, q) / 0.25)))
                    out += [Point(p[0] + (q[0] - p[0]) * i / steps, p[1] + (q[1] - p[1]) * i / steps)
                            for i in range(steps)]
                out.append(Point(pts[-1]))
                sampled[key] = out
            return sampled[key]

        def part_ok(pts, lo, hi):
            """The path within the band lo..hi of the region, but for
            transits between two pieces of it (the part may be in pieces
            that only the region joins): every stretch outside the band
            leaves one piece and enters another (or ends the flight)."""
            part = outer.intersection(band(lo - TOL, hi + TOL))
            pieces = list(part.geoms) if hasattr(part, "geoms") else [part]
            pieces = [q for q in pieces if q.area > 1e-6]
            if not pieces or not any(q.buffer(TOL).intersects(Point(pts[0])) for q in pieces):
                return False
            # Along the path in order (points 0.25 m apart): each run of
            # points outside the part, with the pieces before and after it.
            grown = [prep(q.buffer(10 * TOL)) for q in pieces]
            where = [next((i for i, g in enumerate(grown) if g.covers(x)), None) for x in samples_of(pts)]
            before = None
            j = 0
            while j < len(where):
                if where[j] is not None:
                    before = where[j]
                    j += 1
                    continue
                start = j
                while j < len(where) and where[j] is None:
                    j += 1
                after = where[j] if j < len(where) else None
                # The budget may end the flight on such a transit: its last
                # run need not reach the other piece.
                if before is None or (after is None and j < len(where)) or before == after:
                    return False
            return True

        cuts = strip_cuts(k) if "strips" in row["params"] else None
        for v, pts in enumerate(paths):
            name = f"case {n} trial {row['trial']} {row['algorithm']} {row['params']} vehicle {v + 1}"
            checked += 1
            if len(pts) < 2:
                continue
            line = LineString(pts)
            if not zone.contains(line):
                worst = max(outer.exterior.distance(LineString([p, q]).interpolate(t, normalized=True))
                            for p, q in zip(pts, pts[1:]) for t in np.linspace(0, 1, 11)
                            if not outer.contains(LineString([p, q]).interpolate(t, normalized=True)))
                failures.append(f"{name}: leaves the region (up to {worst:.1f} m outside)")
            if cuts and k > 1 and not part_ok(pts, cuts[v], cuts[v + 1]):
                failures.append(f"{name}: leaves its part (cuts {cuts[v]:.1f} .. {cuts[v + 1]:.1f} across)")
        if cuts is None and k > 1:
            # Balanced cuts are not known here: some cuts must exist (scanned
            # upward in 2 m steps, each the lowest that keeps the vehicle below
            # in its part) that keep every vehicle in its part.
            lo_all = min(across(p) for p in outer.exterior.coords) - 1
            hi_all = max(across(p) for p in outer.exterior.coords) + 1
            lo, ok = lo_all, True
            for v, pts in enumerate(paths):
                if v == k - 1:
                    ok = len(pts) < 2 or part_ok(pts, lo, hi_all)
                    break
                c = max(lo, min(across(p) for p in pts)) if len(pts) >= 2 else lo
                while c <= hi_all and not (len(pts) < 2 or part_ok(pts, lo, c)):
                    c += 2.0
                if c > hi_all:
                    ok = False
                    break
                lo = c
            if not ok:
                failures.append(f"case {n} trial {row['trial']} {row['algorithm']} {row['params']}: no cuts across keep "
                                f"every vehicle in its part")

for f in failures:
    print("FAIL", f)
print(f"{checked} paths of prior-aware patterns checked, {len(failures)} failures")
sys.exit(1 if failures else 0)
