"""GeoJSON and KML mission exports of every coverage trial of the given
scenarios, read back by readers independent of sarbench: GDAL's ogrinfo
(gdal-bin) and geopandas (python3-geopandas, through fiona). Checked: feature
counts per role, geometry types, that the path and waypoints carry altitude,
and, converted back to the scenario's local frame with pyproj (WGS84 ->
ECEF -> east-north-up at the origin, not sarbench's GeographicLib):
- the trial's saved waypoints are a run of the exported waypoints and of the
  path's vertices, within 1 cm (horizontal and vertical);
- every area and no-fly vertex is within 1 cm of a vertex of the region as
  the scenario gives it (the thesis rectangle, or the polygons of the area
  file);
- the waypoints' arrival times increase and the last saved waypoint is
  reached at the trial's mission_time_s (1e-6 relative; a little sooner
  when detour corners round a no-fly zone follow it, as the vehicle does
  not stop there).

usage: check_gis_exports.py SARBENCH SCENARIO...
"""
import csv
import json
import math
import pathlib
import re
import subprocess
import sys
import tempfile

from mission_exports import run_and_export

import fiona
import geopandas
import numpy as np
import pyproj
import shapely

fiona.drvsupport.supported_drivers["LIBKML"] = "r"  # fiona reads KML through GDAL's LIBKML driver
CM = 0.01
TO_ECEF = pyproj.Transformer.from_crs("EPSG:4979", "EPSG:4978", always_xy=True)
problems = []
largest = {"points": 0.0}  # largest waypoint / path distance seen back in the local frame


def fail(where, what):
    problems.append(f"{where}: {what}")
    print(f"{where}: {what}")


class Enu:
    """East-north-up metres at a geodetic origin, through ECEF."""

    def __init__(self, lat, lon, alt):
        self.o = np.array(TO_ECEF.transform(lon, lat, alt))
        la, lo = math.radians(lat), math.radians(lon)
        self.r = np.array([[-math.sin(lo), math.cos(lo), 0.0],
                           [-math.sin(la) * math.cos(lo), -math.sin(la) * math.sin(lo), math.cos(la)],
                           [math.cos(la) * math.cos(lo), math.cos(la) * math.sin(lo), math.sin(la)]])
        self.alt = alt

    def local(self, lon, lat, h):
        return self.r @ (np.array(TO_ECEF.transform(lon, lat, h)) - self.o)


def to_local(enu, coords):
    """(lon, lat[, amsl]) -> local (x, y, height above the origin's altitude)."""
    out = []
    for c in coords:
        h = c[2] if len(c) > 2 else enu.alt
        x, y, _ = enu.local(c[0], c[1], h)
        out.append((x, y, h - enu.alt))
    return out


def run_of(got, want):
    """Largest distance of `want` against the best-matching run of `got`."""
    best = math.inf
    for k in range(len(got) - len(want) + 1):
        worst = max(math.dist(got[k + i], want[i]) for i in range(len(want)))
        if worst < best:
            best, at = worst, k
    if best == math.inf:
        return math.inf, -1
    largest["points"] = max(largest["points"], best)
    return best, at


def vertices_match(where, rings, source):
    if not source:
        return
    for ring in rings:
        for p in ring:
            d = min(math.hypot(p[0] - q[0], p[1] - q[1]) for q in source)
            if d > CM:
                fail(where, f"vertex ({p[0]:.3f}, {p[1]:.3f}) is {d:.4f} m from every scenario vertex")


def polygon_rings(geom):
    """Open rings of (lon, lat): polygons lie on the ground (KML's
    clampToGround reads back with z = 0), at the origin's altitude."""
    polys = list(geom.geoms) if geom.geom_type == "MultiPolygon" else [geom]
    rings = []
    for p in polys:
        rings.append([c[:2] for c in p.exterior.coords][:-1])
        rings += [[c[:2] for c in r.coords][:-1] for r in p.interiors]
    return rings


def source_vertices(scenario, manifest, region):
    """The region's vertices in the local frame, as the scenario gives them."""
    doc = json.loads(pathlib.Path(scenario).read_text())
    for e in doc["experiments"]:
        for r in e.get("regions", []):
            if r.get("name") == region or (region.startswith(r.get("name", "")) and "length_m" in r):
                if "file" in r:
                    origin = manifest["region_origins"][region]
                    enu = Enu(origin["lat_deg"], origin["lon_deg"], origin["alt_m"])
                    pts = []
                    for _, f in geopandas.read_file(pathlib.Path(scenario).parent / r["file"]).iterrows():
                        if f.geometry is not None and f.geometry.geom_type in ("Polygon", "MultiPolygon"):
                            for ring in polygon_rings(f.geometry):
                                pts += [p[:2] for p in to_local(enu, ring)]
                    return pts
                if "length_m" in r and isinstance(r["length_m"], (int, float)):
                    L, B = r["length_m"], r["breadth_m"]
                    return [(0, 0), (L, 0), (L, B), (0, B)]
    return []


def ogrinfo_geometries(path):
    """(layer, WKT) of every feature, from ogrinfo's text output."""
    text = subprocess.run(["ogrinfo", "-ro", "-al", "-q", str(path)], check=True, capture_output=True,
                          text=True).stdout
    out, layer = [], None
    for line in text.splitlines():
        m = re.match(r"Layer name: (\S+)", line)
        if m:
            layer = m.group(1)
        m = re.match(r"\s+((POINT|LINESTRING|POLYGON)( Z)? \(.*\))\s*$", line)
        if m:
            out.append((layer, shapely.wkt.loads(m.group(1))))
    return out


def check_trial(scenario, manifest, row, geojson, kml, saved):
    trial = row["trial"]
    where = f"{pathlib.Path(scenario).stem} trial {trial}"
    gj = geopandas.read_file(geojson)
    roles = list(gj["role"])
    n_zones = roles.count("no_fly")
    if roles.count("area") != 1 or roles.count("path") != 1:
        fail(where, f"GeoJSON roles {sorted(set(roles))}: not one area and one path")
        return
    types = {r: {g.geom_type for g in gj[gj["role"] == r].geometry} for r in set(roles)}
    want_types = {"area": {"Polygon"}, "no_fly": {"Polygon"}, "path": {"LineString"}, "waypoint": {"Point"}}
    for r, t in types.items():
        if t != want_types[r]:
            fail(where, f"GeoJSON {r} geometries are {t}")
    path_row = gj[gj["role"] == "path"].iloc[0]
    if not path_row.geometry.has_z or not all(g.has_z for g in gj[gj["role"] == "waypoint"].geometry):
        fail(where, "the path or a waypoint has no altitude")
    enu = Enu(path_row["origin_lat_deg"], path_row["origin_lon_deg"], path_row["origin_alt_m"])
    wps = gj[gj["role"] == "waypoint"].sort_values("index")
    if list(wps["index"]) != list(range(1, len(wps) + 1)):
        fail(where, "waypoint indices are not 1..n")
    points = to_local(enu, [list(g.coords)[0] for g in wps.geometry])
    d, k = run_of(points, saved)
    if d > CM:
        fail(where, f"GeoJSON waypoints: saved path not found within 1 cm (best {d:.4f} m)")
    times = list(wps["arrival_s"])
    if any(b < a for a, b in zip(times, times[1:])) or times[0] <= 0:
        fail(where, "arrival times do not increase from takeoff")
    elif k >= 0:
        # mission_time_s ends at rest at the last saved waypoint; when detour
        # corners round a no-fly zone follow it, the vehicle passes it sooner.
        t_last, want = times[k + len(saved) - 1], float(row["mission_time_s"])
        last = k + len(saved) == len(points)
        if (last and abs(t_last - want) > 1e-6 * want) or (not last and not want - 10.0 < t_last < want):
            fail(where, f"last saved waypoint reached at {t_last} s, mission_time_s is {want} s")
    source = source_vertices(scenario, manifest, row["region"])
    vertices_match(where + " GeoJSON area", [to_local(enu, r) for r in polygon_rings(gj[gj["role"] == "area"].iloc[0].geometry)], source)
    # ogrinfo on both files: the same counts, types and path.
    for fmt, path, layers in (("GeoJSON", geojson, None), ("KML", kml, ("area", "no_fly", "path"))):
        geoms = ogrinfo_geometries(path)
        kinds = [g.geom_type for _, g in geoms]
        want = 1 + n_zones + 1 + (0 if layers else len(wps))
        if len(geoms) != want or kinds.count("LineString") != 1 or kinds.count("Polygon") != 1 + n_zones:
            fail(where, f"ogrinfo {fmt}: {len(geoms)} features {kinds}, expected {want}")
            continue
        if layers and [l for l, _ in geoms] != ["area"] + ["no_fly"] * n_zones + ["path"]:
            fail(where, f"ogrinfo KML layers {[l for l, _ in geoms]}")
        line = next(g for _, g in geoms if g.geom_type == "LineString")
        d, _ = run_of(to_local(enu, list(line.coords)), saved)
        if d > CM:
            fail(where, f"ogrinfo {fmt} path: saved path not found within 1 cm (best {d:.4f} m)")
        for _, g in geoms:
            if g.geom_type == "Polygon":
                vertices_match(where + f" ogrinfo {fmt} polygon", [to_local(enu, r) for r in polygon_rings(g)],
                               source)
    # geopandas on the KML: its folders as layers, the path at absolute altitude.
    layers = fiona.listlayers(kml)
    if layers != ["area", "no_fly", "path"]:
        fail(where, f"KML layers {layers}")
        return
    kml_path = geopandas.read_file(kml, layer="path")
    if len(kml_path) != 1 or kml_path.iloc[0].get("altitudeMode") != "absolute" or not kml_path.geometry[0].has_z:
        fail(where, "KML path is not one LineString at absolute altitude")
    else:
        d, _ = run_of(to_local(enu, list(kml_path.geometry[0].coords)), saved)
        if d > CM:
            fail(where, f"geopandas KML path: saved path not found within 1 cm (best {d:.4f} m)")
    zones = geopandas.read_file(kml, layer="no_fly") if n_zones else []
    if len(zones) != n_zones:
        fail(where, f"KML has {len(zones)} no-fly zones, GeoJSON {n_zones}")


def main():
    sarbench, scenarios = sys.argv[1], sys.argv[2:]
    checked = sortie_trials = 0
    with tempfile.TemporaryDirectory() as tmp:
        for scenario in scenarios:
            out = run_and_export(sarbench, scenario, tmp, ("geojson", "kml"))
            manifest = json.loads((out / "r" / "manifest.json").read_text())
            with open(out / "r" / "results.csv") as f:
                rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
            for row in rows:
                if int(row["sorties"] or 1) > 1:
                    # One mission per battery sortie: every one read back
                    # (their path as a whole: check_sortie_missions.py).
                    for fmt, ext in (("geojson", "geojson"), ("kml", "kml")):
                        files = sorted((out / fmt).glob(f"{row['trial']}-s*.{ext}"))
                        if len(files) != int(row["sorties"]):
                            fail(f"{scenario} trial {row['trial']}", f"{len(files)} {fmt} sortie files, {row['sorties']} sorties")
                        for p in files:
                            if len(geopandas.read_file(p)) == 0:
                                fail(str(p), "no features")
                    sortie_trials += 1
                    continue
                with open(out / "r" / "paths" / f"{row['trial']}.csv") as f:
                    saved = [tuple(float(v) for v in r) for r in list(csv.reader(f))[1:]]
                check_trial(scenario, manifest, row, out / "geojson" / f"{row['trial']}.geojson",
                            out / "kml" / f"{row['trial']}.kml", saved)
                checked += 1
    print(f"{checked} trials: GeoJSON and KML read back by ogrinfo and geopandas, largest waypoint error "
          f"{largest['points'] * 1000:.4f} mm, {len(problems)} problems; {sortie_trials} trials in sorties read back")
    return 0 if checked > 0 and not problems else 1


if __name__ == "__main__":
    sys.exit(main())
