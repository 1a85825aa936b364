#!/usr/bin/python3
"""A flat elevation model (a constant-height GeoTIFF written here with GDAL)
changes nothing: shipped scenarios run with it, at altitude_ref "home" and
"terrain", give the rows they give without a model, every column but the
new min_agl_m / max_agl_m (equal to the altitude) and the wall-clock one.
Usage: check_flat_terrain.py SARBENCH SOURCE_DIR"""
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from osgeo import gdal

sarbench, src = sys.argv[1], Path(sys.argv[2])
IGNORED = {"plan_time_ms", "min_agl_m", "max_agl_m"}


def write_flat(path, x0, y0, x1, y1, height):
    cols, rows = int((x1 - x0) / 10) + 1, int((y1 - y0) / 10) + 1
    ds = gdal.GetDriverByName("GTiff").Create(str(path), cols, rows, 1, gdal.GDT_Float32)
    ds.SetGeoTransform([x0, 10, 0, y1, 0, -10])
    ds.GetRasterBand(1).WriteArray(np.full((rows, cols), height, dtype=np.float32))
    ds = None


def run(scenario, out):
    subprocess.run([sarbench, "run", str(scenario), "--out", str(out), "--quiet"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return list(csv.DictReader(open(Path(out) / "results.csv")))


failures = 0
cases = ["thesis_coverage.json", "battery_sorties.json", "u_shaped_area.json"]
with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    write_flat(tmp / "flat.tif", -100, -100, 2100, 1100, 1234.5)
    for name in cases:
        base = json.loads((src / "scenarios" / name).read_text())
        plain = run(src / "scenarios" / name, tmp / f"{name}.plain")
        for ref in ("home", "terrain"):
            doc = json.loads(json.dumps(base))
            doc["terrain"] = {"file": str(tmp / "flat.tif")}
            for e in doc["experiments"]:
                if e.get("kind", "coverage") == "coverage":
                    e["altitude_ref"] = ref
            path = tmp / f"{ref}_{name}"
            path.write_text(json.dumps(doc))
            flat = run(path, tmp / f"{name}.{ref}")
            if len(flat) != len(plain):
                print(f"FAIL {name} ({ref}): {len(flat)} rows against {len(plain)}")
                failures += 1
                continue
            for a, b in zip(plain, flat):
                diff = [k for k in a if k not in IGNORED and a[k] != b[k]]
                if diff:
                    print(f"FAIL {name} ({ref}) trial {a['trial']}: {', '.join(f'{k} {a[k]} -> {b[k]}' for k in diff[:4])}")
                    failures += 1
                if b["status"] == "ok" and a["altitude_m"] and b["min_agl_m"] != a["altitude_m"]:
                    print(f"FAIL {name} ({ref}) trial {a['trial']}: min_agl_m {b['min_agl_m']} over flat ground at {a['altitude_m']}")
                    failures += 1
            print(f"{name} ({ref}): {len(flat)} rows equal to the run without a model")
print("ok" if failures == 0 else f"{failures} failures")
sys.exit(1 if failures else 0)
