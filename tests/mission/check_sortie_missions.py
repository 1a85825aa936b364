"""A trial flown in battery sorties exports one mission per sortie: the
13-sortie trial of tests/data/sorties_13.json gives <name>-s1..s13.plan,
each valid against qgc_plan.schema.json; the first takes off at home,
each next where the last landed (RTL: its own takeoff; NAV_LAND: that
point); and their waypoints on the pattern, read back to local metres
(WGS84 -> ECEF -> east-north-up at the mission origin, independent of
sarbench's GeographicLib frame), are the trial's saved path in order, from
its first waypoint to its last, split where each sortie stopped.

With "vtol" (tests/data/vtol_sorties.json: a VTOL in 3 sorties, in wind)
every sortie's mission is a VTOL's: vehicleType 22, VTOL_TAKEOFF (84)
first at its takeoff point, VTOL_LAND (85) last at its base, no other
takeoff, land or RTL.

usage: check_sortie_missions.py SARBENCH SCHEMA SCENARIO [SORTIES [vtol]]
"""
import csv
import json
import math
import pathlib
import subprocess
import sys
import tempfile

import jsonschema

A, F = 6378137.0, 1 / 298.257223563
E2 = F * (2 - F)


def ecef(lat, lon, h):
    la, lo = math.radians(lat), math.radians(lon)
    n = A / math.sqrt(1 - E2 * math.sin(la) ** 2)
    return ((n + h) * math.cos(la) * math.cos(lo), (n + h) * math.cos(la) * math.sin(lo), (n * (1 - E2) + h) * math.sin(la))


def enu(origin, lat, lon, h):
    x0, y0, z0 = ecef(*origin)
    x, y, z = ecef(lat, lon, h)
    dx, dy, dz = x - x0, y - y0, z - z0
    la, lo = math.radians(origin[0]), math.radians(origin[1])
    e = -math.sin(lo) * dx + math.cos(lo) * dy
    n = -math.sin(la) * math.cos(lo) * dx - math.sin(la) * math.sin(lo) * dy + math.cos(la) * dz
    return e, n


def fail(text):
    print("FAIL:", text)
    sys.exit(1)


def main():
    sarbench, schema, scenario = sys.argv[1], json.loads(pathlib.Path(sys.argv[2]).read_text()), sys.argv[3]
    expected = int(sys.argv[4]) if len(sys.argv) > 4 else 13
    vtol = len(sys.argv) > 5 and sys.argv[5] == "vtol"
    validator = jsonschema.Draft202012Validator(schema)
    tmp = pathlib.Path(tempfile.mkdtemp())
    subprocess.run([sarbench, "run", scenario, "--save-paths", "-q", "--out", str(tmp / "r")], check=True,
                   stdout=subprocess.DEVNULL)
    row = next(csv.DictReader(open(tmp / "r" / "results.csv")))
    if row["status"] != "ok":
        fail(f"the trial did not end ok: {row['error']}")
    sorties = int(row["sorties"])
    if sorties != expected:
        fail(f"expected a {expected}-sortie trial, got {sorties}")
    (tmp / "m").mkdir()
    subprocess.run([sarbench, "export", "mission", str(tmp / "r"), "--trial", "0", "--format", "plan", "--out",
                    str(tmp / "m" / "t.plan")], check=True, stderr=subprocess.DEVNULL)
    files = sorted((tmp / "m").glob("*.plan"), key=lambda p: int(p.stem.split("-s")[1]))
    if [p.name for p in files] != [f"t-s{k}.plan" for k in range(1, expected + 1)]:
        fail(f"files: {[p.name for p in files]}")
    manifest = json.loads((tmp / "r" / "manifest.json").read_text())
    o = manifest.get("mission_origin") or {}
    origin = (o.get("lat_deg", 47.397742), o.get("lon_deg", 8.545594), o.get("alt_m", 488.0))
    path = [(float(r["x_m"]), float(r["y_m"])) for r in csv.DictReader(open(tmp / "r" / "paths" / "0.csv"))]
    cum = [0.0]
    for a, b in zip(path, path[1:]):
        cum.append(cum[-1] + math.dist(a, b))

    def arc(p, start):
        """The arc length of p on the path at or after `start`, or None."""
        for k in range(len(path) - 1):
            if cum[k + 1] < start - 1e-6:
                continue
            a, b = path[k], path[k + 1]
            d = (b[0] - a[0], b[1] - a[1])
            L2 = d[0] ** 2 + d[1] ** 2
            t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / L2))
            q = (a[0] + t * d[0], a[1] + t * d[1])
            if math.dist(p, q) < 1e-3 and cum[k] + t * math.sqrt(L2) >= start - 1e-6:
                return cum[k] + t * math.sqrt(L2)
        return None

    home = enu(origin, *origin)
    takeoff = home
    at, lands = 0.0, 0
    for f in files:
        doc = json.loads(f.read_text())
        errors = list(validator.iter_errors(doc))
        if errors:
            fail(f"{f.name}: {errors[0].message}")
        hp = doc["mission"]["plannedHomePosition"]
        start = enu(origin, hp[0], hp[1], origin[2])
        if math.dist(start, takeoff) > 1e-3:
            fail(f"{f.name} takes off at {start}, not where the last landed ({takeoff})")
        items = doc["mission"]["items"]
        last = items[-1]
        if vtol:
            if doc["mission"]["vehicleType"] != 22:
                fail(f"{f.name}: vehicleType {doc['mission']['vehicleType']}, not 22 (VTOL)")
            first_item = items[0]
            if first_item["command"] != 84:
                fail(f"{f.name} starts with command {first_item['command']}, not VTOL_TAKEOFF (84)")
            if math.dist(enu(origin, first_item["params"][4], first_item["params"][5], origin[2]), start) > 1e-3:
                fail(f"{f.name}: its VTOL_TAKEOFF is not at its takeoff point")
            if last["command"] != 85:
                fail(f"{f.name} ends with command {last['command']}, not VTOL_LAND (85)")
            if [it["command"] for it in items if it["command"] in (20, 21, 22, 84, 85)] != [84, 85]:
                fail(f"{f.name}: takeoff, land or RTL items other than one VTOL_TAKEOFF and one VTOL_LAND")
            takeoff = enu(origin, last["params"][4], last["params"][5], origin[2])
            if math.dist(takeoff, start) > 1e-3:
                lands += 1
        elif last["command"] == 20:
            takeoff = start
        elif last["command"] == 21:
            lands += 1
            takeoff = enu(origin, last["params"][4], last["params"][5], origin[2])
        else:
            fail(f"{f.name} ends with command {last['command']}, not RTL or LAND")
        # At their own height: the frame is a tangent plane, not a map projection.
        points = [enu(origin, it["params"][4], it["params"][5], origin[2] + it["params"][6])
                  for it in items if it["command"] == 16]
        on = [p for p in points if arc(p, at) is not None]
        if not on:
            fail(f"{f.name} flies none of the path")
        first = arc(on[0], at)
        if abs(first - at) > 1e-3:
            fail(f"{f.name} resumes at {first:.3f} m along the path, not where the last stopped ({at:.3f} m)")
        for p in on:
            s = arc(p, at)
            if s is None:
                fail(f"{f.name}: {p} leaves the path")
            at = s
    if lands == 0:
        fail("no sortie lands at the other base (the scenario's two bases should both be used)")
    if abs(at - cum[-1]) > 1e-3:
        fail(f"the sorties stop at {at:.3f} m of the {cum[-1]:.3f} m path")
    print(f"{expected} {'VTOL ' if vtol else ''}sorties exported, each valid and taking off where the last landed ({lands} land at another base); "
          f"together they fly the {cum[-1]:.0f} m path")


if __name__ == "__main__":
    main()
