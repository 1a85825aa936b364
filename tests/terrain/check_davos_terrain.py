#!/usr/bin/python3
"""Davos (tests/data/terrain): every terrain-following trial keeps its height
above the ground within terrain_tolerance_m of altitude_m along its saved
path (sampled every 0.5 m, so at every 10 m cell it crosses), by an
independent sampler (terrain_sampler.py: GDAL, pyproj, numpy); a
constant-height trial reports its true min_agl_m, and one low enough to
hit the slope gets status `terrain`.
Usage: check_davos_terrain.py SARBENCH SOURCE_DIR"""
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from terrain_sampler import Sampler, densify  # noqa: E402

sarbench, src = sys.argv[1], Path(sys.argv[2])
data = src / "tests" / "data" / "terrain"
scenario = json.loads((data / "davos_slope.json").read_text())
origin = scenario["origin"]
sampler = Sampler(data / "davos_slope_dem.tif", origin["lat_deg"], origin["lon_deg"])
failures = 0
with tempfile.TemporaryDirectory() as tmp:
    out = Path(tmp) / "run"
    subprocess.run([sarbench, "run", str(data / "davos_slope.json"), "--out", str(out), "--save-paths", "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(out / "results.csv")))
    follow = [r for r in rows if r["experiment"] == "follow"]
    tol = scenario["experiments"][0]["terrain_tolerance_m"]
    checked = 0
    for r in follow:
        if r["status"] != "ok":
            print(f"FAIL trial {r['trial']}: status {r['status']} {r['error']}")
            failures += 1
            continue
        home = [float(v) for v in r["home"].strip("()").split(",")]
        ground_home = float(sampler.height([home[0]], [home[1]])[0])
        path = np.loadtxt(out / "paths" / f"{r['trial']}.csv", delimiter=",", skiprows=1)
        pts = densify(path, 0.5)
        agl = pts[:, 2] + ground_home - sampler.height(pts[:, 0], pts[:, 1])
        alt = float(r["altitude_m"])
        worst = float(np.max(np.abs(agl - alt)))
        if worst > tol:
            i = int(np.argmax(np.abs(agl - alt)))
            print(f"FAIL trial {r['trial']} ({r['algorithm']}): {agl[i]:.2f} m above the ground at "
                  f"({pts[i, 0]:.1f}, {pts[i, 1]:.1f}), altitude_m {alt} +- {tol}")
            failures += 1
        if float(r["min_agl_m"]) < alt - tol - 1e-6:
            print(f"FAIL trial {r['trial']}: min_agl_m {r['min_agl_m']} below {alt - tol}")
            failures += 1
        checked += 1
    print(f"{checked} terrain-following trials within {tol} m along their paths")

    # Constant height above home: the whole flight (takeoff point at altitude,
    # the pattern, the climb to and the return at the RTL altitude).
    constant = [r for r in rows if r["experiment"] == "constant"]
    rtl = scenario["experiments"][1]["vehicle"]["overrides"]["rtl_altitude_m"]
    for r in constant:
        home = [float(v) for v in r["home"].strip("()").split(",")]
        ground_home = float(sampler.height([home[0]], [home[1]])[0])
        path = np.loadtxt(out / "paths" / f"{r['trial']}.csv", delimiter=",", skiprows=1)
        alt = float(r["altitude_m"])
        last = path[-1]
        top = max(rtl, last[2])
        flight = [[home[0], home[1], alt]] + path.tolist() + [[last[0], last[1], top], [home[0], home[1], top]]
        pts = densify(flight, 0.5)
        agl = pts[:, 2] + ground_home - sampler.height(pts[:, 0], pts[:, 1])
        true_min = float(np.min(agl))
        reported = float(r["min_agl_m"])
        if abs(true_min - reported) > 0.1:
            print(f"FAIL constant trial {r['trial']} at {alt} m: min_agl_m {reported}, the sampler's {true_min:.3f}")
            failures += 1
        want = "terrain" if true_min < 10 else "ok"
        if r["status"] != want:
            print(f"FAIL constant trial {r['trial']} at {alt} m: status {r['status']}, expected {want} (min {true_min:.1f} m)")
            failures += 1
        print(f"constant {alt} m: min_agl_m {reported:.3f} (sampler {true_min:.3f}), status {r['status']}: {r['error']}")
    if not any(r["status"] == "terrain" for r in constant):
        print("FAIL no constant-height trial hits the slope")
        failures += 1
print("ok" if failures == 0 else f"{failures} failures")
sys.exit(1 if failures else 0)
