#!/usr/bin/python3
"""The terrain figures (docs/terrain.md, docs/analysis.md) checked against
independent computations:
- plot coverage over a folded plane (two tilted planes meeting at x = 150,
  a GeoTIFF written here with GDAL): the embedded hillshade PNG, decoded
  here (zlib, PNG's Paeth filter) and placed by its transform and the map's
  scale, has on each side the closed-form hillshade of that side's plane
  (sun 315 deg, 45 deg) and gdaldem's value; every contour point lies at a
  multiple of the interval; --no-terrain and a flat scenario draw neither;
- plot profile on the Davos slope (tests/data/terrain): every vertex of
  the flight's polylines lies on the saved path's height profile (home's
  ground + z along the ground track), every ground vertex on the model as
  terrain_sampler.py (GDAL, pyproj) samples it, the return at its RTL
  altitude, the lowest point the CSV's min_agl_m and the independent
  sampler's, for a terrain-following trial, a constant-height one and one
  that flies into the slope (status terrain);
- a fleet: a panel per vehicle, --vehicle K one;
- bad input (flat terrain, no saved paths, unknown trial or vehicle): exit 2, one line;
- no text overlaps (svg_text_layout.py).
Usage: check_terrain_plots.py SARBENCH SOURCE_DIR"""
import base64
import csv
import json
import math
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import numpy as np
from osgeo import gdal

sys.path.insert(0, str(Path(__file__).resolve().parent))
from terrain_sampler import Sampler  # noqa: E402

sarbench, src = sys.argv[1], Path(sys.argv[2])
layout_check = src / "tests" / "analysis" / "svg_text_layout.py"
NS = "{http://www.w3.org/2000/svg}"
failures = 0


def fail(msg):
    global failures
    failures += 1
    print("FAIL " + msg)


def run(*args, check=True):
    return subprocess.run([sarbench, *map(str, args)], capture_output=True, text=True, check=check)


def esri_hillshade(a, b, az=315.0, alt=45.0):
    """ESRI's formula from slope and aspect (rows running south)."""
    zen = math.radians(90 - alt)
    az_math = math.radians((360 - az + 90) % 360)
    dzdx, dzdy = a, -b
    slope = math.atan(math.hypot(dzdx, dzdy))
    aspect = math.atan2(dzdy, -dzdx) % (2 * math.pi)
    return max(0.0, math.cos(zen) * math.cos(slope) + math.sin(zen) * math.sin(slope) * math.cos(az_math - aspect))


def decode_png(data):
    """8-bit grey + alpha PNG -> (height, width, 2) array."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(data):
        n = int.from_bytes(data[pos:pos + 4], "big")
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h = int.from_bytes(body[:4], "big"), int.from_bytes(body[4:8], "big")
            assert body[8] == 8 and body[9] == 4, "8-bit grey + alpha"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = 2 * w
    out = np.zeros((h, stride), dtype=np.int32)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)]
        for x in range(stride):
            a = out[y, x - 2] if x >= 2 else 0
            b = out[y - 1, x] if y else 0
            c = out[y - 1, x - 2] if x >= 2 and y else 0
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                q = a + b - c
                pa, pb, pc = abs(q - a), abs(q - b), abs(q - c)
                p = a if pa <= pb and pa <= pc else b if pb <= pc else c
            out[y, x] = (line[x] + p) & 255
    return out.reshape(h, w, 2)


def scale_of(root, ident):
    for d in root.iter(NS + "desc"):
        if d.get("id") == ident:
            v = d.text.split()
            return float(v[1]), float(v[2]), float(v[4]), float(v[5])
    return None


def points(el):
    return np.array([[float(v) for v in p.split(",")] for p in el.get("points").split()])


def by_id(root, ident):
    for el in root.iter():
        if el.get("id") == ident:
            return el
    return None


def layout_ok(path):
    r = subprocess.run(["/usr/bin/python3", str(layout_check), str(path)], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"text layout of {path.name}: {r.stdout.strip()} {r.stderr.strip()}")


def bad(args, want):
    r = run(*args, check=False)
    lines = [l for l in r.stderr.strip().splitlines() if l]
    if r.returncode != 2 or len(lines) != 1 or want not in lines[0]:
        fail(f"{' '.join(map(str, args[:3]))}: exit {r.returncode}, stderr {r.stderr.strip()!r} (want exit 2, one line with {want!r})")


with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    # --- A folded plane: z = a1 x + b1 y west of x = 150, a2 x + b2 y (continuous) east of it.
    # (The same y slope on both sides keeps the fold continuous.)
    a1, b1, a2, c = 0.25, -0.15, -0.3, 900.0
    b2 = b1
    cols, rows, x0, y1 = 40, 20, -50.0, 150.0
    X, Y = np.meshgrid(x0 + 10 * (np.arange(cols) + 0.5), y1 - 10 * (np.arange(rows) + 0.5))
    Z = np.where(X < 150, c + a1 * X + b1 * Y, c + a1 * 150 + a2 * (X - 150) + b2 * Y)
    dem = tmp / "fold.tif"
    ds = gdal.GetDriverByName("GTiff").Create(str(dem), cols, rows, 1, gdal.GDT_Float64)
    ds.SetGeoTransform([x0, 10, 0, y1, 0, -10])
    ds.GetRasterBand(1).WriteArray(Z)
    ds = None

    def height(x, y):
        return np.where(x < 150, c + a1 * x + b1 * y, c + a1 * 150 + a2 * (x - 150) + b2 * y)

    def scenario(name, terrain=True, fleet=None):
        e = {"name": "e", "kind": "coverage", "altitude_ref": "terrain" if terrain else "home",
             "regions": [{"name": "r", "length_m": 300, "breadth_m": 100, "home": "A"}],
             "sweep_width_m": 20, "altitude_m": 40, "speed_m_s": 8, "patterns": ["parallel_line"]}
        if fleet:
            e["fleet"] = {"vehicles": fleet}
        s = {"format_version": 1, "name": name, "vehicle": {"profile": "px4_iris_sitl", "overrides": {"battery_wh": 1000, "rtl_altitude_m": 120}},
             "experiments": [e]}
        if terrain:
            s["terrain"] = {"file": str(dem)}
        p = tmp / f"{name}.json"
        p.write_text(json.dumps(s))
        return p

    run("run", scenario("fold"), "--out", tmp / "fold", "--save-paths", "--quiet")
    run("plot", "coverage", tmp / "fold", "--out", tmp / "fold.svg")
    root = ET.parse(tmp / "fold.svg").getroot()
    img = by_id(root, "hillshade")
    if img is None:
        fail("plot coverage over a model draws no hillshade")
    else:
        px = decode_png(base64.b64decode(img.get("href").split(",", 1)[1]))
        m = [float(v) for v in re.match(r"matrix\(([^)]*)\)", img.get("transform")).group(1).split()]
        sx0, sx, sy0, sy = scale_of(root, "map-scale")
        gd = tmp / "fold_hs.tif"
        subprocess.run(["gdaldem", "hillshade", "-az", "315", "-alt", "45", "-compute_edges", "-q", str(dem), str(gd)],
                       check=True)
        hs_ds = gdal.Open(str(gd))  # held: a band outlives no dataset
        gdal_hs = hs_ds.GetRasterBand(1).ReadAsArray().astype(float)
        hs_ds = None
        want = {True: 255 * esri_hillshade(a1, b1), False: 255 * esri_hillshade(a2, b2)}
        checked = 0
        for j in range(px.shape[0]):
            for i in range(px.shape[1]):
                if px[j, i, 1] == 0:
                    continue
                # The pixel's centre: SVG px by the image's transform, local metres by the map's scale.
                u, v = i + 0.5, j + 0.5
                X_, Y_ = m[0] * u + m[2] * v + m[4], m[1] * u + m[3] * v + m[5]
                x, y = (X_ - sx0) / sx, (Y_ - sy0) / sy
                if abs(x - 150) < 15:
                    continue  # the cells whose 3 x 3 neighbourhood spans the fold
                g = px[j, i, 0]
                w = want[x < 150]
                if abs(g - w) > 0.51:
                    fail(f"hillshade at ({x:.1f}, {y:.1f}): {g}, closed form {w:.2f}")
                # gdaldem on the same cell (north-up, no CRS: local = raster coordinates).
                col, row = int((x - x0) // 10), int((y1 - y) // 10)
                # (gdaldem's -compute_edges extrapolates the corner cells otherwise.)
                corner = col in (0, cols - 1) and row in (0, rows - 1)
                if 0 <= col < cols and 0 <= row < rows and not corner and abs(g - gdal_hs[row, col]) > 1.6:
                    fail(f"hillshade at ({x:.1f}, {y:.1f}): {g}, gdaldem {gdal_hs[row, col]}")
                checked += 1
        print(f"hillshade: {checked} pixels of a folded plane equal the closed form "
              f"({want[True]:.1f} west, {want[False]:.1f} east) and gdaldem")
        if checked < 300:
            fail(f"only {checked} hillshade pixels checked")
        # Contours: every point at a multiple of the interval.
        legend = re.search(r"contours every ([0-9.]+) m", (tmp / "fold.svg").read_text())
        interval = float(legend.group(1))
        cont = by_id(root, "contours")
        n = 0
        for path in cont.iter(NS + "path"):
            nums = [float(v) for v in re.findall(r"-?[0-9.]+", path.get("d"))]
            xy = np.array(nums).reshape(-1, 2)
            x, y = (xy[:, 0] - sx0) / sx, (xy[:, 1] - sy0) / sy
            keep = np.abs(x - 150) > 10
            z = height(x[keep], y[keep])
            err = np.abs(z / interval - np.round(z / interval)) * interval
            tol = 0.01 / abs(sx) * 0.5 + 1e-3  # coordinates printed to 0.01 px
            if err.size and err.max() > tol:
                fail(f"a contour point {err.max():.4f} m off its level (interval {interval})")
            n += int(keep.sum())
        print(f"contours every {interval:g} m: {n} points on their levels")
    layout_ok(tmp / "fold.svg")
    run("plot", "coverage", tmp / "fold", "--no-terrain", "--out", tmp / "fold_plain.svg")
    plain = (tmp / "fold_plain.svg").read_text()
    if "hillshade" in plain or 'id="contours"' in plain:
        fail("--no-terrain still draws the terrain")
    run("run", scenario("flat", terrain=False), "--out", tmp / "flat", "--save-paths", "--quiet")
    run("plot", "coverage", tmp / "flat", "--out", tmp / "flat.svg")
    if "hillshade" in (tmp / "flat.svg").read_text():
        fail("a flat scenario draws a hillshade")

    # --- Bad input.
    bad(["plot", "profile", tmp / "flat", "--out", tmp / "x.svg"], "flat ground")
    run("run", scenario("nopaths"), "--out", tmp / "nopaths", "--quiet")
    bad(["plot", "profile", tmp / "nopaths", "--out", tmp / "x.svg"], "--save-paths")
    bad(["plot", "profile", tmp / "fold", "--trial", "7", "--out", tmp / "x.svg"], "no trial 7")
    bad(["plot", "profile", tmp / "fold", "--vehicle", "2", "--out", tmp / "x.svg"], "--vehicle 2")

    # --- A fleet: a panel per vehicle.
    run("run", scenario("fleet", fleet=2), "--out", tmp / "fleet", "--save-paths", "--quiet")
    run("plot", "profile", tmp / "fleet", "--out", tmp / "fleet.svg")
    froot = ET.parse(tmp / "fleet.svg").getroot()
    if by_id(froot, "pattern-1") is None or by_id(froot, "pattern-2") is None:
        fail("a fleet's profile lacks a vehicle's panel")
    layout_ok(tmp / "fleet.svg")
    run("plot", "profile", tmp / "fleet", "--vehicle", "2", "--out", tmp / "fleet2.svg")
    f2 = (tmp / "fleet2.svg").read_text()
    if by_id(ET.parse(tmp / "fleet2.svg").getroot(), "pattern-2") is not None or "vehicle 2: height" not in f2:
        fail("--vehicle 2 does not draw vehicle 2 alone")
    # Vehicle 2's pattern heights against its saved path (above its own base's ground).
    v2 = np.loadtxt(tmp / "fleet" / "paths" / "0-v2.csv", delimiter=",", skiprows=1, ndmin=2)
    pts = points(by_id(ET.parse(tmp / "fleet2.svg").getroot(), "pattern-1"))
    sx0, sx, sy0, sy = scale_of(ET.parse(tmp / "fleet2.svg").getroot(), "scale-1")
    agl = (pts[:, 1] - sy0) / sy  # heights AMSL
    # The model between cell centres (bilinear, as terrain following flies it), not the fold itself.
    z_amsl = Sampler(dem).height(v2[:, 0], v2[:, 1]) + 40
    if abs(np.max(agl) - np.max(z_amsl)) > 0.05 or abs(np.min(agl) - np.min(z_amsl)) > 0.05:
        fail(f"vehicle 2's pattern spans {np.min(agl):.2f}-{np.max(agl):.2f} m, its path {np.min(z_amsl):.2f}-{np.max(z_amsl):.2f} m")

    # --- Davos: profiles against the saved paths and an independent sampler.
    data = src / "tests" / "data" / "terrain"
    sc = json.loads((data / "davos_slope.json").read_text())
    sampler = Sampler(data / "davos_slope_dem.tif", sc["origin"]["lat_deg"], sc["origin"]["lon_deg"])
    out = tmp / "davos"
    run("run", data / "davos_slope.json", "--out", out, "--save-paths", "--quiet")
    rows_ = {r["trial"]: r for r in csv.DictReader(open(out / "results.csv"))}
    # follow: parallel_line at 40 m above the terrain; constant: 250 m above home, and 40 m, which hits the slope.
    cases = {"0": 30.0, "49": 260.0, "48": 260.0}  # the RTL altitude: px4_iris_sitl's 30 m, the constant experiment's override
    for trial, rtl_setting in cases.items():
        r = rows_[trial]
        svg = tmp / f"profile_{trial}.svg"
        run("plot", "profile", out, "--trial", trial, "--out", svg)
        layout_ok(svg)
        root = ET.parse(svg).getroot()
        sx0, sx, sy0, sy = scale_of(root, "scale-1")
        to_d = lambda p: (p[:, 0] - sx0) / sx  # noqa: E731
        to_h = lambda p: (p[:, 1] - sy0) / sy  # noqa: E731
        tol_h = 0.006 / abs(sy) + 0.006 / abs(sx) * 1.5 + 0.01
        home = np.array([float(v) for v in r["home"].strip("()").split(",")])
        g_home = float(sampler.height([home[0]], [home[1]])[0])
        path = np.loadtxt(out / "paths" / f"{trial}.csv", delimiter=",", skiprows=1, ndmin=2)
        # The ground track: home -> first waypoint (no zones: straight) -> the path -> home.
        track = np.vstack([home, path[:, :2], home])
        seg = np.hypot(*np.diff(track, axis=0).T)
        D = np.concatenate([[0], np.cumsum(seg)])
        Dw = D[1:-1]  # the waypoints' distances
        z_amsl = g_home + path[:, 2]
        # Pattern: every vertex on the saved path's profile.
        pat = points(by_id(root, "pattern-1"))
        err = np.abs(to_h(pat) - np.interp(to_d(pat), Dw, z_amsl))
        if err.max() > tol_h:
            fail(f"trial {trial}: a pattern vertex {err.max():.3f} m off the saved path (tolerance {tol_h:.3f})")
        # Ground: every vertex on the model, at its place along the track.
        gnd = points(by_id(root, "ground-1"))
        d = np.clip(to_d(gnd), 0, D[-1])
        gx, gy = np.interp(d, D, track[:, 0]), np.interp(d, D, track[:, 1])
        gerr = np.abs(to_h(gnd) - sampler.height(gx, gy))
        if gerr.max() > tol_h + 0.01:
            fail(f"trial {trial}: a ground vertex {gerr.max():.3f} m off the model")
        # The clearance line: the ground raised by min_clearance_m (10 m, px4_iris_sitl's).
        cl = by_id(root, "clearance-1")
        dy = float(re.match(r"translate\(0 ([-0-9.]+)\)", cl.get("transform")).group(1))
        if cl.get("href") != "#ground-1" or abs(dy - 10 * sy) > 0.006:
            fail(f"trial {trial}: the clearance line is raised {dy / sy:.3f} m, not 10")
        # The return: up to the RTL altitude over the last waypoint, then level home.
        rtl = max(rtl_setting, path[-1, 2])
        ret = points(by_id(root, "return-1"))
        level = ret[to_d(ret) > Dw[-1] + 1]
        if level.size == 0 or np.abs(to_h(level) - (g_home + rtl)).max() > tol_h:
            fail(f"trial {trial}: the return is not level at {g_home + rtl:.1f} m")
        # The lowest point above the ground: the CSV's and the independent sampler's (every 0.5 m).
        low = by_id(root, "lowest-1")
        agl_svg = float(low.get("data-agl-m"))
        flown = np.vstack([np.r_[home, path[0, 2]], path, np.r_[path[-1, :2], rtl], np.r_[home, rtl]])
        dense = [flown[0]]
        for p, q in zip(flown[:-1], flown[1:]):
            k = max(1, int(math.ceil(math.hypot(*(q - p)[:2]) / 0.5)))
            dense += [p + (q - p) * t / k for t in range(1, k + 1)]
        dense = np.array(dense)
        indep = dense[:, 2] + g_home - sampler.height(dense[:, 0], dense[:, 1])
        if abs(agl_svg - float(r["min_agl_m"])) > 0.05 or abs(agl_svg - indep.min()) > 0.3:
            fail(f"trial {trial}: lowest {agl_svg} m above the ground; CSV {r['min_agl_m']}, sampler {indep.min():.3f}")
        print(f"trial {trial} ({r['experiment']}, {r['status']}): {len(pat)} pattern and {len(gnd)} ground vertices on "
              f"the path and the model (to {max(err.max(), gerr.max()):.3f} m); lowest {agl_svg:.2f} m above the ground "
              f"(CSV {float(r['min_agl_m']):.2f}, sampler {indep.min():.2f}); return level at {rtl:.1f} m above home")
    if rows_["48"]["status"] != "terrain" or float(by_id(ET.parse(tmp / "profile_48.svg").getroot(), "lowest-1").get("data-agl-m")) >= 0:
        fail("trial 48 should fly into the slope")

print("FAILED" if failures else "ok")
sys.exit(1 if failures else 0)
