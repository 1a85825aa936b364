#!/usr/bin/python3
"""Mission files over terrain (issue 29, acceptance 4), read by tools
independent of sarbench: the Davos slope (tests/data/terrain) flown
following the terrain and at constant heights above home, every ok trial
exported as .plan, KML and GeoJSON. Every .plan validates against
qgc_plan.schema.json; GDAL's OGR reads the KML and geopandas the GeoJSON;
every waypoint's absolute altitude equals the model's ground under its
lat/lon (GDAL + pyproj straight from WGS84 into the raster's CRS,
terrain_sampler.py) + altitude_m within 0.1 m for the terrain-following
trials (ground at home + altitude_m for the constant ones), the takeoff
and home too, and the .plan's Altitude (QGroundControl's "calculated above
terrain" mode 3) is that height above the ground. The exported plans,
imported back by a mission experiment over the same model, fly the
trials' mission, return and flight times within 1e-6. A terrain file
gone since the run: exit 2, one line.
Usage: check_terrain_exports.py SARBENCH SCHEMA SOURCE_DIR"""
import csv
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import geopandas
import jsonschema
from osgeo import ogr

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "terrain"))
from terrain_sampler import Sampler  # noqa: E402

sarbench, schema_path, src = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3]).resolve()
data = src / "tests" / "data" / "terrain"
scenario = json.loads((data / "davos_slope.json").read_text())
origin = scenario["origin"]
sampler = Sampler(data / "davos_slope_dem.tif", origin["lat_deg"], origin["lon_deg"])
validator = jsonschema.Draft202012Validator(json.loads(schema_path.read_text()))
TOL = 0.1
failures = 0
worst = {"plan": 0.0, "kml": 0.0, "geojson": 0.0}


def fail(msg):
    global failures
    failures += 1
    print("FAIL", msg)


def ground(lon, lat):
    return float(sampler.height_lonlat([lon], [lat])[0])


def check_height(fmt, where, lon, lat, alt, want_above_ground=None, want_amsl=None):
    """alt (AMSL) against the model's ground there + the height, or an AMSL value."""
    want = ground(lon, lat) + want_above_ground if want_amsl is None else want_amsl
    err = abs(alt - want)
    worst[fmt] = max(worst[fmt], err)
    if err > TOL:
        fail(f"{where}: altitude {alt:.3f} m, expected {want:.3f} m (model ground {ground(lon, lat):.3f} m)")


def check_files(tmp, stem, r, alt_m, follow):
    """One mission's .plan, KML and GeoJSON."""
    # .plan: the schema, mode 3 (or 1 at constant height above home),
    # the home on the ground, every waypoint at the ground + altitude_m.
    doc = json.loads((tmp / "plan" / f"{stem}.plan").read_text())
    errors = list(validator.iter_errors(doc))
    if errors:
        fail(f"{stem}.plan: {errors[0].message}")
    m = doc["mission"]
    home_lat, home_lon, home_alt = m["plannedHomePosition"]
    check_height("plan", f"{stem}.plan home", home_lon, home_lat, home_alt, 0.0)
    mode = 3 if follow else 1
    if m["globalPlanAltitudeMode"] != mode:
        fail(f"{stem}.plan: globalPlanAltitudeMode {m['globalPlanAltitudeMode']}, expected {mode}")
    plan_waypoints = []
    for it in m["items"]:
        if it["frame"] == 2:
            continue
        lat, lon, a = it["params"][4:7]
        if it["AltitudeMode"] != mode or it["frame"] != (0 if follow else 3):
            fail(f"{stem}.plan item {it['doJumpId']}: AltitudeMode {it['AltitudeMode']} frame {it['frame']}")
            continue
        amsl = a if follow else home_alt + a
        if follow:
            if it["AMSLAltAboveTerrain"] != a:
                fail(f"{stem}.plan item {it['doJumpId']}: AMSLAltAboveTerrain {it['AMSLAltAboveTerrain']} != {a}")
            # Altitude: the height above the model's ground under the item.
            if abs(it["Altitude"] - (a - ground(lon, lat))) > TOL:
                fail(f"{stem}.plan item {it['doJumpId']}: Altitude {it['Altitude']}, "
                     f"ground {ground(lon, lat):.3f}, AMSL {a}")
        where = f"{stem}.plan item {it['doJumpId']} (command {it['command']})"
        if follow:
            check_height("plan", where, lon, lat, amsl, alt_m)
        else:
            check_height("plan", where, lon, lat, amsl, want_amsl=home_alt + alt_m)
        if it["command"] == 16:
            plan_waypoints.append((lon, lat, amsl))
    if stem == r["trial"] and len(plan_waypoints) < int(r["waypoints"]):
        fail(f"{stem}.plan: {len(plan_waypoints)} waypoints, fewer than the trial's {r['waypoints']}")

    # KML through OGR: the path, absolute, home on the ground, the
    # takeoff's top and every waypoint at the ground + altitude_m.
    ds = ogr.Open(str(tmp / "kml" / f"{stem}.kml"))
    layer = ds.GetLayerByName("path")
    feature = layer.GetNextFeature()
    if feature.GetField("altitudeMode") != "absolute":
        fail(f"{stem}.kml: altitudeMode {feature.GetField('altitudeMode')}")
    line = feature.GetGeometryRef()
    pts = [line.GetPoint(i) for i in range(line.GetPointCount())]
    if len(pts) != len(plan_waypoints) + 3:
        fail(f"{stem}.kml: {len(pts)} path points for {len(plan_waypoints)} waypoints")
    for i, (lon, lat, a) in enumerate(pts):
        where = f"{stem}.kml path point {i}"
        if i in (0, len(pts) - 1):
            check_height("kml", where, lon, lat, a, 0.0)
        elif follow:
            check_height("kml", where, lon, lat, a, alt_m)
        else:
            check_height("kml", where, lon, lat, a, want_amsl=home_alt + alt_m)

    # GeoJSON through geopandas: 3D waypoints, AMSL, the mode named.
    frame = geopandas.read_file(tmp / "geojson" / f"{stem}.geojson")
    wps = frame[frame["role"] == "waypoint"]
    if len(wps) != len(plan_waypoints) or not all(wps.geometry.has_z):
        fail(f"{stem}.geojson: {len(wps)} 3D waypoints for {len(plan_waypoints)}")
    if set(wps["altitude_frame"]) != {"amsl"} or \
            set(wps["altitude_mode"]) != {"above_terrain" if follow else "relative_to_home"}:
        fail(f"{stem}.geojson: altitude_frame {set(wps['altitude_frame'])}, mode {set(wps['altitude_mode'])}")
    for index, g in zip(wps["index"], wps.geometry):
        where = f"{stem}.geojson waypoint {index}"
        if follow:
            check_height("geojson", where, g.x, g.y, g.z, alt_m)
        else:
            check_height("geojson", where, g.x, g.y, g.z, want_amsl=home_alt + alt_m)


with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    out = tmp / "r"
    subprocess.run([sarbench, "run", str(data / "davos_slope.json"), "--out", str(out), "--save-paths", "--quiet"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for fmt in ("plan", "kml", "geojson"):
        subprocess.run([sarbench, "export", "mission", str(out), "--all", "--format", fmt, "--out-dir", str(tmp / fmt)],
                       check=True, stderr=subprocess.DEVNULL)
    rows = {r["trial"]: r for r in csv.DictReader(open(out / "results.csv"))}
    ok = [r for r in rows.values() if r["status"] == "ok"]
    counts = {"follow": 0, "constant": 0}
    for r in ok:
        trial, alt_m = r["trial"], float(r["altitude_m"])
        follow = r["experiment"] == "follow"
        counts[r["experiment"]] += 1

        # A trial flown in battery sorties exports one mission per sortie.
        stems = [p.stem for p in sorted((tmp / "plan").glob(f"{trial}-s*.plan"))] or [trial]
        for stem in stems:
            check_files(tmp, stem, r, alt_m, follow)
    if counts["follow"] < 40 or counts["constant"] < 1:
        fail(f"too few trials checked: {counts}")
    print(f"{counts['follow']} terrain-following and {counts['constant']} constant-height trials; largest altitude "
          f"error against the model: .plan {worst['plan']:.4f} m, KML {worst['kml']:.4f} m, "
          f"GeoJSON {worst['geojson']:.4f} m")

    # Imported back over the same model: the same times (1e-6), terrain-
    # following trials as .plan and WPL (the constant-height one is flown in
    # battery sorties: no one mission is the whole flight).
    picked = [r for r in ok if r["experiment"] == "follow"][:4]
    mdir = tmp / "import"
    mdir.mkdir()
    names = []
    for k, r in enumerate(picked):
        fmt, ext = ("plan", ".plan") if k % 2 == 0 else ("wpl", ".waypoints")
        name = f"trial{r['trial']}{ext}"
        subprocess.run([sarbench, "export", "mission", str(out), "--trial", r["trial"], "--format", fmt,
                        "--out", str(mdir / name)], check=True, stderr=subprocess.DEVNULL)
        names.append(name)
    region = dict(scenario["experiments"][0]["regions"][0])
    region["file"] = str(data / region["file"])
    for r, name in zip(picked, names):
        exp = scenario["experiments"][0 if r["experiment"] == "follow" else 1]
        imported = {
            "format_version": 1, "name": "reimport", "seed": 1, "origin": origin,
            "terrain": {"file": str(data / "davos_slope_dem.tif")},
            "experiments": [{"name": "m", "kind": "mission", "missions": [name], "regions": [region],
                             "sweep_width_m": 20, "vehicle": exp["vehicle"]}]}
        (mdir / f"{name}.json").write_text(json.dumps(imported))
        res = mdir / f"r_{name}"
        p = subprocess.run([sarbench, "run", str(mdir / f"{name}.json"), "--out", str(res), "--quiet"],
                           capture_output=True, text=True)
        if p.returncode != 0:
            fail(f"{name} imported: exit {p.returncode}: {p.stderr.strip()}")
            continue
        back = list(csv.DictReader(open(res / "results.csv")))[0]
        for column in ("mission_time_s", "rtl_time_s", "flight_time_s"):
            want, got = float(r[column]), float(back[column])
            if abs(got - want) > 1e-6 * want:
                fail(f"{name} imported: {column} {got}, the trial's {want}")
        print(f"{name} imported back: flight_time_s {float(back['flight_time_s']):.6f} "
              f"(trial {r['trial']}: {float(r['flight_time_s']):.6f}), status {back['status']}")

    # The terrain file gone since the run: exit 2, one line, no file.
    copy = tmp / "copy"
    shutil.copytree(data, copy)
    run = tmp / "r2"
    subprocess.run([sarbench, "run", str(copy / "davos_slope.json"), "--out", str(run), "--save-paths", "--quiet"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    (copy / "davos_slope_dem.tif").unlink()
    for fmt, ext in (("plan", ".plan"), ("kml", ".kml")):
        p = subprocess.run([sarbench, "export", "mission", str(run), "--trial", "0", "--format", fmt,
                            "--out", str(tmp / f"gone{ext}")], capture_output=True, text=True)
        lines = p.stderr.strip().split("\n")
        if p.returncode != 2 or len(lines) != 1 or "davos_slope_dem.tif" not in lines[0] or (tmp / f"gone{ext}").exists():
            fail(f"terrain file gone ({fmt}): exit {p.returncode}, stderr {p.stderr!r}")
        else:
            print(f"terrain file gone ({fmt}): exit 2: {lines[0]}")
print("ok" if failures == 0 else f"{failures} failures")
sys.exit(1 if failures else 0)
