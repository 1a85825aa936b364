#!/usr/bin/env python3
"""scenarios/schema.json names what the registries hold: its pattern,
planner, generator, experiment-kind, vehicle-profile and best_angle_objective enums must
equal the names the sarbench binary lists (built-ins only, no plugins), as
sets. Fails naming
the differences, so that a pattern registered beside its code without the
schema updated (or the reverse) is caught.
Usage: check_registry_enums.py SARBENCH SOURCE_DIR"""
import json
import pathlib
import re
import subprocess
import sys
import tempfile

sarbench, root = sys.argv[1], pathlib.Path(sys.argv[2])
schema = json.loads((root / "scenarios" / "schema.json").read_text())
defs = schema["$defs"]


def listed(command):
    """Entry names of `sarbench <command>`: the lines that start an entry."""
    out = subprocess.run([sarbench, command], check=True, capture_output=True, text=True).stdout
    return [m.group(1) for m in re.finditer(r"^([A-Za-z0-9_@.\-]+)(?: \(plugin [^)]*\))?: ", out, re.M)]


def kinds():
    """The known kinds, from the parser's message for an unknown one."""
    scenario = {"format_version": 1, "name": "kinds", "seed": 1,
                "experiments": [{"kind": "no_such_kind_zz"}]}
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(scenario, f)
    run = subprocess.run([sarbench, "validate", f.name], capture_output=True, text=True)
    pathlib.Path(f.name).unlink()
    m = re.search(r"known kinds: ([^\n]*)", run.stdout + run.stderr)
    if not m:
        sys.exit(f"FAIL: no 'known kinds' in sarbench validate's output:\n{run.stdout}{run.stderr}")
    return [k.strip() for k in m.group(1).split(",")]


def profiles():
    """The presets `sarbench profiles` prints: each starts an unindented line."""
    out = subprocess.run([sarbench, "profiles"], check=True, capture_output=True, text=True).stdout
    return [m.group(1) for m in re.finditer(r"^([a-z0-9_]+)[ (]", out, re.M)]


def objective_enums(node, path="schema"):
    """Every best_angle_objective enum of the schema (one per kind that has
    the key), by its place in the schema."""
    found = {}
    if isinstance(node, dict):
        for key, value in node.items():
            if key == "best_angle_objective" and isinstance(value, dict) and "enum" in value:
                found[f"objectives ({path})"] = value["enum"]
            else:
                found.update(objective_enums(value, f"{path}/{key}"))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            found.update(objective_enums(value, f"{path}/{i}"))
    return found


objectives_in_schema = objective_enums(schema)
if not objectives_in_schema:
    sys.exit("FAIL: schema.json has no best_angle_objective enum")
schema_sets = {
    "patterns": defs["pattern_name"]["enum"],
    "planners": defs["planner"]["oneOf"][0]["enum"],
    "planners (object form)": defs["planner"]["oneOf"][1]["properties"]["name"]["enum"],
    "generators": [g["properties"]["kind"]["const"] for g in defs["generator"]["oneOf"]],
    "kinds": defs["experiment"]["properties"]["kind"]["enum"],
    "profiles": defs["profile_name"]["enum"],
    **objectives_in_schema,
}
binary_sets = {
    "patterns": listed("patterns"),
    "planners": listed("planners"),
    "planners (object form)": listed("planners"),
    "generators": listed("generators"),
    "kinds": kinds(),
    "profiles": profiles(),
    **{what: listed("objectives") for what in objectives_in_schema},
}
failures = 0
for what, in_schema in schema_sets.items():
    in_binary = binary_sets[what]
    if not in_binary:
        print(f"FAIL {what}: sarbench lists none")
        failures += 1
    elif set(in_schema) != set(in_binary):
        failures += 1
        print(f"FAIL {what}: schema.json and sarbench differ")
        for n in sorted(set(in_binary) - set(in_schema)):
            print(f"  registered but not in schema.json: {n}")
        for n in sorted(set(in_schema) - set(in_binary)):
            print(f"  in schema.json but not registered: {n}")
    else:
        print(f"ok {what}: {', '.join(in_binary)}")
sys.exit(1 if failures else 0)
