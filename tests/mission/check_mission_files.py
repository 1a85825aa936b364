"""Mission files of every coverage trial of the given scenarios, checked by
readers independent of sarbench: each .plan validates against
qgc_plan.schema.json (python3-jsonschema), has increasing doJumpIds and,
in QGroundControl's "calculated above terrain" mode (3), AMSLAltAboveTerrain
equal to the AMSL altitude params[6] and a matching globalPlanAltitudeMode; each
WPL file has the QGC WPL 110 header and rows of exactly 12 tab-separated
fields (what pymavlink's MAVWPLoader requires), numbered from 0.

usage: check_mission_files.py SARBENCH SCHEMA SCENARIO...
"""
import json
import pathlib
import sys
import tempfile

from mission_exports import run_and_export

import jsonschema


def check_plan(path, validator):
    doc = json.loads(path.read_text())
    errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.path))
    for e in errors[:3]:
        print(f"{path}: {'/'.join(map(str, e.path))}: {e.message}")
    # What JSON Schema cannot say: in mode 3 AMSLAltAboveTerrain is the
    # AMSL altitude params[6], and a plan with one mode states it globally.
    items = doc["mission"]["items"]
    modes = {it["AltitudeMode"] for it in items if "AltitudeMode" in it}
    for it in items:
        if it.get("AltitudeMode") == 3 and it["AMSLAltAboveTerrain"] != it["params"][6]:
            print(f"{path}: item {it['doJumpId']}: AMSLAltAboveTerrain {it['AMSLAltAboveTerrain']} is not params[6]")
            return False
    if len(modes) == 1 and doc["mission"].get("globalPlanAltitudeMode") not in (0, *modes):
        print(f"{path}: globalPlanAltitudeMode {doc['mission'].get('globalPlanAltitudeMode')} with items in mode {modes}")
        return False
    ids = [it["doJumpId"] for it in doc["mission"]["items"]]
    if ids != list(range(1, len(ids) + 1)):
        print(f"{path}: doJumpId is not 1..n")
        return False
    return not errors


def check_wpl(path):
    lines = path.read_text().split("\n")
    if lines[0] != "QGC WPL 110" or lines[-1] != "":
        print(f"{path}: bad header or no final newline")
        return False
    for number, line in enumerate(lines[1:-1]):
        fields = line.split("\t")
        if len(fields) != 12 or int(fields[0]) != number:
            print(f"{path}: row {number}: {len(fields)} fields")
            return False
        [float(f) for f in fields]
    return True


def main():
    sarbench, schema_path, scenarios = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3:]
    schema = json.loads(schema_path.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    ok = True
    plans = wpls = 0
    with tempfile.TemporaryDirectory() as tmp:
        for scenario in scenarios:
            out = run_and_export(sarbench, scenario, tmp, ("plan", "wpl"))
            for p in sorted((out / "plan").glob("*.plan")):
                ok &= check_plan(p, validator)
                plans += 1
            for p in sorted((out / "wpl").glob("*.waypoints")):
                ok &= check_wpl(p)
                wpls += 1
            # The schema has teeth: broken copies of a plan are rejected.
            first = sorted((out / "plan").glob("*.plan"))[0]
            for what, breaks in (("no geoFence", lambda d: d.pop("geoFence")),
                                 ("no rallyPoints", lambda d: d.pop("rallyPoints")),
                                 ("mission version 1", lambda d: d["mission"].update(version=1)),
                                 ("latitude 95", lambda d: d["mission"]["items"][-2]["params"].__setitem__(4, 95)),
                                 ("6 params", lambda d: d["mission"]["items"][0]["params"].pop()),
                                 ("an AltitudeMode in the other frame", lambda d: d["mission"]["items"][-2].update(
                                     frame=3 if d["mission"]["items"][-2]["frame"] == 0 else 0)),
                                 ("AltitudeMode 5", lambda d: d["mission"]["items"][-2].update(AltitudeMode=5)),
                                 ("AltitudeMode 3 without AMSLAltAboveTerrain", lambda d: d["mission"]["items"][-2].update(
                                     AltitudeMode=3, frame=0, AMSLAltAboveTerrain=None)),
                                 ("globalPlanAltitudeMode 7", lambda d: d["mission"].update(globalPlanAltitudeMode=7)),
                                 ("survey version 4", lambda d: d["mission"]["items"].append(
                                     {"type": "ComplexItem", "complexItemType": "survey", "version": 4,
                                      "TransectStyleComplexItem": {}}))):
                doc = json.loads(first.read_text())
                breaks(doc)
                if validator.is_valid(doc):
                    print(f"{first}: the schema accepts a plan with {what}")
                    ok = False
    print(f"{plans} .plan files validated, {wpls} WPL files checked")
    if plans == 0 or plans != wpls:
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
