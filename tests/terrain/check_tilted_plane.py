#!/usr/bin/python3
"""Terrain following over tilted planes z = a x + b y + c (GeoTIFFs written
here with GDAL, random a and b, several seeds): the path length, the
mission and return times (the climbing and descending legs, the RTL climb
and descent) and the energy of a parallel_line match a computation from
first principles within 0.5 %: on a plane the followed path is the
pattern lifted onto it (no added points), each leg a straight 3D segment
flown rest to rest (corner model `stop`) under the horizontal and the
climb/descent limits (an S-curve with jerk), its energy the power model of
docs/energy.md integrated over that profile in 1 ms steps.
Usage: check_tilted_plane.py SARBENCH SOURCE_DIR"""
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

sarbench = sys.argv[1]
G = 9.80665
# px4_iris_sitl (docs/kinematics.md, docs/energy.md)
P = dict(vxy=12, axy=3, jerk=4, tko=1.5, climb=3, desc=1, aup=4, adn=3, land=0.7, hi=10, lo=5, landing=5,
         rtl_v=5, rtl_alt=30, m=1.5, A=0.2027, rho=1.225, fm=0.6, eff=0.603, tip=80, cda=0.05)
W = P["m"] * G
HOVER_IDEAL = W * math.sqrt(W / (2 * P["rho"] * P["A"]))
P0 = HOVER_IDEAL * (1 / P["fm"] - 1)


def power(vh, vz, ah, az):
    v2 = vh * vh + vz * vz
    v = math.sqrt(v2)
    drag = 0.5 * P["rho"] * P["cda"] * v2
    dh, dz = (drag * vh / v, drag * vz / v) if v > 0 else (0.0, 0.0)
    th, tz = P["m"] * ah + dh, W + P["m"] * az + dz
    T = math.hypot(th, tz)
    v0sq = T / (2 * P["rho"] * P["A"])
    # induced velocity: w^2 (vh^2 + (vz + w)^2) = v0^4, by bisection on w > 0 from above
    lo, hi = 0.0, math.sqrt(v0sq) + abs(vz) + 10
    for _ in range(60):
        w = 0.5 * (lo + hi)
        if w * w * (vh * vh + (vz + w) ** 2) > v0sq * v0sq:
            hi = w
        else:
            lo = w
    w = 0.5 * (lo + hi)
    shaft = T * w + P0 * (1 + 3 * vh * vh / P["tip"] ** 2) + W * vz + drag * v + max(0.0, P["m"] * (ah * vh + az * vz))
    return max(0.0, shaft) / P["eff"]


def ramp(V, A, J):
    """Time and distance of an S-curve from rest to V."""
    if V >= A * A / J:
        t = V / A + A / J
    else:
        t = 2 * math.sqrt(V / J)
    return t, 0.5 * V * t


def peak(length, V, A, J):
    """Peak speed of a rest-to-rest move of `length` capped at V."""
    t, d = ramp(V, A, J)
    if 2 * d <= length:
        return V
    vp = (-(A / J) + math.sqrt((A / J) ** 2 + 4 * length / A)) / (2 / A)
    if vp >= A * A / J:
        return vp
    return (length * length * J / 4) ** (1 / 3)


def move_time(length, V, A, J):
    if length <= 0:
        return 0.0
    vp = peak(length, V, A, J)
    t, d = ramp(vp, A, J)
    return 2 * t + (length - 2 * d) / vp


def ramp_energy(vp, A, J, dirh, dirz, up):
    """Energy of the S-curve from rest to vp (up) or vp to rest along (dirh, dirz), 1 ms steps."""
    if vp >= A * A / J:
        t1, t2 = A / J, vp / A - A / J
    else:
        t1, t2 = math.sqrt(vp / J), 0.0
    T = 2 * t1 + t2
    n = max(200, int(T / 1e-3))
    dt = T / n
    e = 0.0
    for k in range(n):
        t = (k + 0.5) * dt
        if t < t1:
            a, v = J * t, 0.5 * J * t * t
        elif t < t1 + t2:
            a, v = J * t1, 0.5 * J * t1 * t1 + J * t1 * (t - t1)
        else:
            s = T - t
            a, v = J * s, vp - 0.5 * J * s * s
        if not up:  # braking: the same profile mirrored, deceleration along the direction
            a = -a
        e += power(v * dirh, v * dirz, a * dirh, a * dirz) * dt
    return e


def move_energy(length, V, A, J, dirh, dirz):
    if length <= 0:
        return 0.0
    vp = peak(length, V, A, J)
    t, d = ramp(vp, A, J)
    cruise = (length - 2 * d) / vp
    return (ramp_energy(vp, A, J, dirh, dirz, True) + ramp_energy(vp, A, J, dirh, dirz, False) +
            power(vp * dirh, vp * dirz, 0, 0) * cruise)


def segment_limits(dx, dy, dz, vxy, axy):
    ell = math.sqrt(dx * dx + dy * dy + dz * dz)
    h, vz = math.hypot(dx, dy) / ell, dz / ell
    V, A = math.inf, math.inf
    if h > 1e-12:
        V, A = vxy / h, axy / h
    if vz > 1e-12:
        V, A = min(V, P["climb"] / vz), min(A, P["aup"] / vz)
    elif vz < -1e-12:
        V, A = min(V, P["desc"] / -vz), min(A, P["adn"] / -vz)
    return ell, V, A, h, vz


def descent(alt):
    """Descent from alt to touchdown with the landing slowdown, plus the landing time: time, energy."""
    hi, lo, vdn, vl = P["hi"], P["lo"], P["desc"], P["land"]
    speed = lambda h: vdn if h >= hi else vl if h <= lo else vl + (vdn - vl) * (h - lo) / (hi - lo)
    t = e = 0.0
    if alt > hi:
        t += (alt - hi) / vdn
        e += power(0, -vdn, 0, 0) * (alt - hi) / vdn
    n = 20000
    top = min(alt, hi)
    for k in range(n):
        h = lo + (top - lo) * (k + 0.5) / n
        dt = (top - lo) / n / speed(h)
        t += dt
        e += power(0, -speed(h), 0, 0) * dt
    t += min(alt, lo) / vl
    e += power(0, -vl, 0, 0) * min(alt, lo) / vl
    v0 = speed(alt)
    rt, rd = ramp(v0, P["adn"], P["jerk"])
    t += rt - rd / v0
    e += ramp_energy(v0, P["adn"], P["jerk"], 0.0, -1.0, True) - power(0, -v0, 0, 0) * rd / v0
    return t + P["landing"], e + power(0, 0, 0, 0) * P["landing"]


def expected(a, b, alt, speed, length, breadth, sw):
    z = lambda x, y: a * x + b * y + alt  # above the home's ground, home at (0, 0)
    ys = [sw / 2 + k * sw for k in range(int(round(breadth / sw)))]
    pts = []
    for k, y in enumerate(ys):
        xs = [sw / 2, length - sw / 2] if k % 2 == 0 else [length - sw / 2, sw / 2]
        pts += [(x, y) for x in xs]
    flown = [(0.0, 0.0)] + pts
    J = P["jerk"]
    out = dict(path=0.0, climb_s=0.0, descent_s=0.0, level_s=0.0, pattern_j=0.0)
    vxy = min(speed, P["vxy"])
    for i, ((x0, y0), (x1, y1)) in enumerate(zip(flown[:-1], flown[1:])):
        dz = z(x1, y1) - z(x0, y0)
        ell, V, A, h, vz = segment_limits(x1 - x0, y1 - y0, dz, vxy, P["axy"])
        if ell == 0:
            continue
        t = move_time(ell, V, A, J)
        out["climb_s" if dz > 1e-9 else "descent_s" if dz < -1e-9 else "level_s"] += t
        out["pattern_j"] += move_energy(ell, V, A, J, h, vz)
        if i > 0:
            out["path"] += ell
    takeoff_s = move_time(alt, P["tko"], P["aup"], J)
    takeoff_j = move_energy(alt, P["tko"], P["aup"], J, 0.0, 1.0)
    last = pts[-1]
    zl = z(*last)
    rtl = max(P["rtl_alt"], zl)
    climb_s = move_time(rtl - zl, P["climb"], P["aup"], J)
    climb_j = move_energy(rtl - zl, P["climb"], P["aup"], J, 0.0, 1.0)
    d = math.hypot(*last)
    cruise_s = move_time(d, P["rtl_v"], P["axy"], J)
    cruise_j = move_energy(d, P["rtl_v"], P["axy"], J, 1.0, 0.0)
    desc_s, desc_j = descent(rtl)
    out["mission_s"] = takeoff_s + out["climb_s"] + out["descent_s"] + out["level_s"]
    out["rtl_s"] = climb_s + cruise_s + desc_s
    out["energy_wh"] = (takeoff_j + out["pattern_j"] + climb_j + cruise_j + desc_j) / 3600
    return out


def write_plane(path, a, b, c):
    cols, rows = 40, 20  # 10 m cells over x -50..350, y -50..150 (local metres, no CRS)
    x0, y1 = -50.0, 150.0
    xc = x0 + 10 * (np.arange(cols) + 0.5)
    yc = y1 - 10 * (np.arange(rows) + 0.5)
    X, Y = np.meshgrid(xc, yc)
    ds = gdal.GetDriverByName("GTiff").Create(str(path), cols, rows, 1, gdal.GDT_Float64)
    ds.SetGeoTransform([x0, 10, 0, y1, 0, -10])
    ds.GetRasterBand(1).WriteArray(a * X + b * Y + c)
    ds = None


failures = 0
with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    for seed in range(5):
        rng = random.Random(seed)
        a, b = rng.uniform(-0.35, 0.35), rng.uniform(-0.35, 0.35)
        c = rng.uniform(200, 2500)
        alt, speed = rng.choice([25, 40, 60]), rng.choice([5, 8, 10])
        dem = tmp / f"plane{seed}.tif"
        write_plane(dem, a, b, c)
        scenario = {
            "format_version": 1, "name": f"plane{seed}", "terrain": {"file": str(dem)},
            "vehicle": {"profile": "px4_iris_sitl", "overrides": {"corner_model": "stop", "battery_wh": 1000}},
            "experiments": [{"name": "follow", "kind": "coverage", "altitude_ref": "terrain",
                             "regions": [{"name": "r", "length_m": 300, "breadth_m": 100, "home": "A"}],
                             "sweep_width_m": 10, "altitude_m": alt, "speed_m_s": speed,
                             "patterns": ["parallel_line"]}]}
        sp = tmp / f"plane{seed}.json"
        sp.write_text(json.dumps(scenario))
        out = tmp / f"out{seed}"
        subprocess.run([sarbench, "run", str(sp), "--out", str(out), "--quiet"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        row = next(csv.DictReader(open(out / "results.csv")))
        want = expected(a, b, alt, speed, 300, 100, 10)
        got = dict(path=float(row["path_length_m"]), mission_s=float(row["mission_time_s"]),
                   rtl_s=float(row["rtl_time_s"]), energy_wh=float(row["energy_wh"]))
        line = []
        for k in ("path", "mission_s", "rtl_s", "energy_wh"):
            dev = got[k] / want[k] - 1
            line.append(f"{k} {got[k]:.2f} vs {want[k]:.2f} ({100 * dev:+.3f} %)")
            if abs(dev) > 0.005:
                failures += 1
        if row["status"] != "ok" or int(row["waypoints"]) != 20:
            print(f"FAIL seed {seed}: status {row['status']}, {row['waypoints']} waypoints (a plane adds none)")
            failures += 1
        print(f"seed {seed} a={a:.3f} b={b:.3f} alt={alt} v={speed}: climbing legs {want['climb_s']:.1f} s, "
              f"descending {want['descent_s']:.1f} s; " + "; ".join(line))
print("ok" if failures == 0 else f"{failures} failures")
sys.exit(1 if failures else 0)
