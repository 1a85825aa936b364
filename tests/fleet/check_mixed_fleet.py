#!/usr/bin/python3
"""Mixed fleets (fleet.vehicles as profile names) against the fleets they
must equal, on random areas with holes, zones, bases and winds: a mix of
one preset equals that many of it, a one-vehicle mix equals the profile
flying alone, the experiment's overrides reach every vehicle of a mix,
and a plane + quadrotor fleet flies each vehicle by its own model (its
missions say so).
Usage: check_mixed_fleet.py SARBENCH"""
import csv
import json
import random
import subprocess
import sys
import tempfile
from pathlib import Path

sarbench = sys.argv[1]
SKIP = {"trial", "params", "plan_time_ms", "profile", "seed"}


def run(doc, out):
    path = Path(out).with_suffix(".json")
    path.write_text(json.dumps(doc))
    subprocess.run([sarbench, "run", str(path), "--out", str(out), "--quiet", "--save-paths", "--force"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return list(csv.DictReader(open(Path(out) / "results.csv")))


def area(rng):
    w, h = rng.uniform(700, 1600), rng.uniform(400, 900)
    region = {"name": "r", "polygon": [[0, 0], [w, 0], [w, h], [0.6 * w, h], [0.5 * w, 0.6 * h], [0.4 * w, h], [0, h]],
              "home": {"x_m": rng.uniform(0, w), "y_m": rng.uniform(0, 0.3 * h)}}
    if rng.random() < 0.5:
        region["holes"] = [[[0.1 * w, 0.2 * h], [0.2 * w, 0.2 * h], [0.2 * w, 0.35 * h], [0.1 * w, 0.35 * h]]]
    if rng.random() < 0.5:
        region["no_fly"] = [[[0.7 * w, 0.3 * h], [0.8 * w, 0.3 * h], [0.8 * w, 0.45 * h], [0.7 * w, 0.45 * h]]]
    return region, w, h


def experiment(rng, region, w, h, vehicles, partition):
    e = {"name": "e", "kind": "coverage", "regions": [region], "sweep_width_m": rng.choice([30, 40, 50]),
         "altitude_m": 60, "speed_m_s": rng.choice([10, 12, 15]),
         "patterns": ["parallel_line", "creeping_line"],
         "fleet": {"vehicles": vehicles, "partition": partition},
         "target": {"prior": {"kind": "gaussian", "centre": [0.5 * w, 0.5 * h], "sigma_m": 300, "grid_m": 20}}}
    if rng.random() < 0.5:
        e["bases"] = [{"x_m": 0, "y_m": 0}, {"x_m": w, "y_m": 0}]
    if rng.random() < 0.5:
        e["wind"] = {"speed_m_s": rng.uniform(1, 6), "from_deg": rng.uniform(0, 360)}
    return e


def same(a, b, what):
    bad = 0
    if len(a) != len(b):
        print(f"FAIL {what}: {len(a)} rows against {len(b)}")
        return 1
    for x, y in zip(a, b):
        diff = [k for k in x if k not in SKIP and x[k] != y[k]]
        if diff:
            print(f"FAIL {what} trial {x['trial']}: " + ", ".join(f"{k} {x[k]} -> {y[k]}" for k in diff[:4]))
            bad += 1
    return bad


failures = 0
with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    for case in range(6):
        rng = random.Random(case)
        region, w, h = area(rng)
        partition = rng.choice(["strips", "balanced"])
        base = {"format_version": 1, "name": f"mixed{case}", "seed": 1}
        # Two of one preset: the same as vehicles 2 of it.
        plain = run({**base, "experiments": [experiment(random.Random(case), region, w, h, 2, partition)]},
                    tmp / f"plain{case}")
        mixed = run({**base, "experiments": [experiment(random.Random(case), region, w, h,
                                                        ["px4_iris_sitl", "px4_iris_sitl"], partition)]},
                    tmp / f"mixed{case}")
        failures += same(plain, mixed, f"case {case}: [iris, iris] against vehicles 2")
        # One plane in a mix: the same as the plane flying alone.
        alone = run({**base, "vehicle": {"profile": "px4_plane_sitl"},
                     "experiments": [experiment(random.Random(case), region, w, h, 1, partition)]},
                    tmp / f"alone{case}")
        one = run({**base, "experiments": [experiment(random.Random(case), region, w, h, ["px4_plane_sitl"],
                                                      partition)]}, tmp / f"one{case}")
        failures += same(alone, one, f"case {case}: [plane] against the plane alone")
        # Overrides reach every vehicle of a mix: a bigger battery, fewer sorties.
        small = run({**base, "experiments": [experiment(random.Random(case), region, w, h,
                                                        ["px4_plane_sitl", "px4_iris_sitl"], partition)]},
                    tmp / f"small{case}")
        big = run({**base, "vehicle": {"overrides": {"battery_wh": 500}},
                   "experiments": [experiment(random.Random(case), region, w, h, ["px4_plane_sitl", "px4_iris_sitl"],
                                              partition)]}, tmp / f"big{case}")
        for s, b in zip(small, big):
            if s["status"] != "ok" or b["status"] != "ok":
                print(f"FAIL case {case}: status {s['status']} / {b['status']}: {s['error']}{b['error']}")
                failures += 1
            elif not int(b["sorties"]) == 2 or not int(s["sorties"]) >= 2:
                print(f"FAIL case {case} trial {s['trial']}: sorties {s['sorties']} with 56 Wh, {b['sorties']} with 500 Wh")
                failures += 1
        # Each vehicle of the plane + quadrotor mix exports as its own type.
        out = tmp / f"plans{case}"
        out.mkdir()
        subprocess.run([sarbench, "export", "mission", str(tmp / f"big{case}"), "--trial", "0", "--format", "plan",
                        "--out", str(out / "m.plan")], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        types = {p.name: json.loads(p.read_text())["mission"]["vehicleType"] for p in out.glob("*.plan")}
        if types != {"m-v1.plan": 1, "m-v2.plan": 2}:
            print(f"FAIL case {case}: exported vehicle types {types}, expected m-v1 a plane (1), m-v2 a quadrotor (2)")
            failures += 1
        print(f"case {case} ({partition}): {len(plain)} + {len(alone)} + {len(small)} rows compared")
print("ok" if failures == 0 else f"{failures} failures")
sys.exit(1 if failures else 0)
