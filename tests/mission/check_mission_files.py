"""Mission files of every coverage trial of the given scenarios, checked by
readers independent of sarbench: each .plan validates against
qgc_plan.schema.json (python3-jsonschema) and has increasing doJumpIds; each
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
