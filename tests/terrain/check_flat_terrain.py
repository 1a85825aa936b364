#!/usr/bin/python3
"""A flat elevation model (a constant-height GeoTIFF written here with GDAL)
changes nothing: every shipped scenario with coverage experiments, run with
one under each coverage region at altitude_ref "home" and "terrain", gives
the rows it gives without a model, every column but the new min_agl_m /
max_agl_m (equal to the altitude) and the wall-clock one. Geographic regions
get a model in WGS84 around their area (placed through their frame), local
ones a CRS-less model in local metres.
Usage: check_flat_terrain.py SARBENCH SOURCE_DIR"""
import csv
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from osgeo import gdal, ogr, osr

gdal.UseExceptions()
sarbench, src = sys.argv[1], Path(sys.argv[2])
IGNORED = {"plan_time_ms", "min_agl_m", "max_agl_m"}
HEIGHT = 1234.5
PLANE_REFUSAL = "not modelled for fixed-wing"


def write_flat(path, x0, y0, x1, y1, cell, wgs84):
    cols, rows = int((x1 - x0) / cell) + 1, int((y1 - y0) / cell) + 1
    ds = gdal.GetDriverByName("GTiff").Create(str(path), cols, rows, 1, gdal.GDT_Float32)
    ds.SetGeoTransform([x0, cell, 0, y1, 0, -cell])
    if wgs84:
        srs = osr.SpatialReference()
        srs.ImportFromEPSG(4326)
        ds.SetProjection(srs.ExportToWkt())
    ds.GetRasterBand(1).WriteArray(np.full((rows, cols), HEIGHT, dtype=np.float32))
    ds = None


def lonlat_extent(path):
    """The vector file's extent in WGS84 lon/lat."""
    ds = ogr.Open(str(path))
    target = osr.SpatialReference()
    target.ImportFromEPSG(4326)
    target.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    box = [180.0, 90.0, -180.0, -90.0]
    for layer in ds:
        source = layer.GetSpatialRef()
        transform = None
        if source is not None and not source.IsSame(target):
            source.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
            transform = osr.CoordinateTransformation(source, target)
        for feature in layer:
            g = feature.GetGeometryRef().Clone()
            if transform:
                g.Transform(transform)
            x0, x1, y0, y1 = g.GetEnvelope()
            box = [min(box[0], x0), min(box[1], y0), max(box[2], x1), max(box[3], y1)]
    return box


def run(scenario, out):
    p = subprocess.run([sarbench, "run", str(scenario), "--out", str(out), "--quiet"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        return None, p.stderr.strip()
    return list(csv.DictReader(open(Path(out) / "results.csv"))), ""


def coverage_experiments(doc):
    return [e for e in doc.get("experiments", []) if e.get("kind", "coverage") == "coverage"]


failures = 0
checked = 0
with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    write_flat(tmp / "local.tif", -25000, -25000, 25000, 25000, 50, False)
    for scenario in sorted((src / "scenarios").glob("*.json")):
        if scenario.name == "schema.json":
            continue
        base = json.loads(scenario.read_text())
        if "terrain" in base or not coverage_experiments(base):
            continue  # reach or mission scenarios, or one with a model of its own
        plain, _ = run(scenario, tmp / f"{scenario.stem}.plain")
        for ref in ("home", "terrain"):
            doc = json.loads(json.dumps(base))
            for e_index, e in enumerate(coverage_experiments(doc)):
                e["altitude_ref"] = ref
                for r_index, region in enumerate(e["regions"]):
                    if "file" in region:
                        lon0, lat0, lon1, lat1 = lonlat_extent(scenario.parent / region["file"])
                        model = tmp / f"{scenario.stem}_{e_index}_{r_index}.tif"
                        write_flat(model, lon0 - 0.05, lat0 - 0.05, lon1 + 0.05, lat1 + 0.05, 0.0005, True)
                    elif "origin" in doc:
                        o = doc["origin"]
                        model = tmp / f"{scenario.stem}_{e_index}_{r_index}.tif"
                        write_flat(model, o["lon_deg"] - 0.2, o["lat_deg"] - 0.2, o["lon_deg"] + 0.2,
                                   o["lat_deg"] + 0.2, 0.0005, True)
                    else:
                        model = tmp / "local.tif"
                    region["terrain"] = {"file": str(model)}
            path = scenario.parent / f".flat_{ref}_{scenario.name}"  # beside it: relative files resolve
            path.write_text(json.dumps(doc))
            try:
                flat, error = run(path, tmp / f"{scenario.stem}.{ref}")
            finally:
                path.unlink()
            if flat is None and ref == "terrain" and PLANE_REFUSAL in error:
                print(f"{scenario.name} ({ref}): refused for its fixed-wing profile, as documented")
                continue
            if flat is None:
                print(f"FAIL {scenario.name} ({ref}): {error}")
                failures += 1
                continue
            if len(flat) != len(plain):
                print(f"FAIL {scenario.name} ({ref}): {len(flat)} rows against {len(plain)}")
                failures += 1
                continue
            for a, b in zip(plain, flat):
                diff = [k for k in a if k not in IGNORED and a[k] != b[k]]
                if diff:
                    print(f"FAIL {scenario.name} ({ref}) trial {a['trial']}: "
                          f"{', '.join(f'{k} {a[k]} -> {b[k]}' for k in diff[:4])}")
                    failures += 1
                if b["status"] == "ok" and a["kind"] == "coverage" and a["altitude_m"] and \
                        float(b["min_agl_m"]) != float(a["altitude_m"]):
                    print(f"FAIL {scenario.name} ({ref}) trial {a['trial']}: min_agl_m {b['min_agl_m']} "
                          f"over flat ground at {a['altitude_m']}")
                    failures += 1
            checked += 1
            print(f"{scenario.name} ({ref}): {len(flat)} rows equal to the run without a model")
if checked < 10:
    print(f"FAIL only {checked} scenario runs compared")
    failures += 1
print("ok" if failures == 0 else f"{failures} failures")
sys.exit(1 if failures else 0)
