#!/usr/bin/env python3
"""Rebuilds kirchberg_buildings.geojson: the building footprints of the
OpenStreetMap extract that Debian's python-osmnx-doc package ships
(examples/tests/input_data/planet_10.068,48.135_10.071,48.137.osm, a
snapshot of 2020-08-10 of Kirchberg an der Iller, Germany), read with
GDAL's OSM driver (ogr2ogr). Keeps each way's id, its building tag and,
where mapped, building:levels; the geometry as OSM has it, except that
GDAL's -makevalid splits the one self-intersecting outline (way
275490781, a bow tie in OSM) into its two polygons.
Usage: make_kirchberg_extract.py [OSM_FILE] > kirchberg_buildings.geojson"""
import json
import re
import subprocess
import sys

osm = sys.argv[1] if len(sys.argv) > 1 else (
    "/usr/share/doc/python-osmnx-doc/examples/tests/input_data/planet_10.068,48.135_10.071,48.137.osm")
raw = subprocess.run(
    ["ogr2ogr", "-f", "GeoJSON", "-makevalid", "/vsistdout/", osm, "-sql",
     "SELECT osm_way_id, building, other_tags FROM multipolygons WHERE building IS NOT NULL"],
    check=True, capture_output=True, text=True).stdout
features = []
for f in json.loads(raw)["features"]:
    p = f["properties"]
    props = {"osm_way_id": int(p["osm_way_id"]), "building": p["building"]}
    levels = re.search(r'"building:levels"=>"([^"]*)"', p.get("other_tags") or "")
    if levels:
        props["building:levels"] = int(levels.group(1))
    features.append({"type": "Feature", "properties": props, "geometry": f["geometry"]})
features.sort(key=lambda f: f["properties"]["osm_way_id"])
out = {"type": "FeatureCollection",
       "name": "kirchberg_buildings",
       "attribution": "(c) OpenStreetMap contributors, ODbL 1.0, https://www.openstreetmap.org/copyright",
       "features": features}
sys.stdout.write(json.dumps(out, indent=None, separators=(",", ":")).replace('{"type":"Feature"', '\n{"type":"Feature"') + "\n")
