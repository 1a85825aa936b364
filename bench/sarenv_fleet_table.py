#!/usr/bin/python3
"""SAREnv's multi-drone evaluation on every map: scenarios/sarenv_fleet.json
(fleets of 1, 2 and 5 in strips, 100 km for the whole fleet, the medium
crop, disc of 33.14 m) run on each map_<n>.npy of SARENV_DIR, pos per
pattern beside SAREnv's best published baseline for that map and fleet
size (published_n<k>_budget100000.csv), and whether the best prior-aware
planner scores at least every full-coverage pattern and that baseline.

usage: bench/sarenv_fleet_table.py SARBENCH SARENV_DIR [--evaluate centres|area] [--jobs J]
"""
import argparse
import csv
import glob
import json
import os
import re
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
PRIOR_AWARE = ["density_strips", "greedy_lookahead", "orienteering"]


def published(sarenv_dir, k):
    best = {}
    path = os.path.join(sarenv_dir, "published_n%d_budget100000.csv" % k)
    if not os.path.exists(path):
        return best
    for row in csv.DictReader(open(path)):
        d, score = int(row["Dataset"]), float(row["Likelihood Score"])
        if score > best.get(d, (None, -1.0))[1]:
            best[d] = (row["Algorithm"], score)
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sarbench")
    ap.add_argument("sarenv_dir")
    ap.add_argument("--evaluate", choices=["centres", "area"], default="centres")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    scenario = json.load(open(os.path.join(HERE, "..", "scenarios", "sarenv_fleet.json")))
    maps = sorted(glob.glob(os.path.join(a.sarenv_dir, "map_*.npy")), key=lambda p: int(re.findall(r"\d+", p)[-1]))
    best = {k: published(a.sarenv_dir, k) for k in (1, 2, 5)}
    out = tempfile.mkdtemp()
    rows = []
    for m in maps:
        n = int(re.findall(r"\d+", os.path.basename(m))[-1])
        s = json.loads(json.dumps(scenario))
        e = s["experiments"][0]
        e["target"]["prior"]["file"] = os.path.abspath(m)
        e["target"]["prior"]["evaluate"] = a.evaluate
        e.pop("reference", None)
        f = os.path.join(out, "map_%d.json" % n)
        json.dump(s, open(f, "w"))
        res = os.path.join(out, "map_%d" % n)
        subprocess.run([a.sarbench, "run", f, "--out", res, "--force", "--quiet", "--jobs", str(a.jobs)], check=True,
                       stdout=subprocess.DEVNULL)
        pos = {}
        for r in csv.DictReader(open(os.path.join(res, "results.csv"))):
            pos[(int(r["vehicles"]), r["algorithm"])] = float(r["pos"])
        rows.append((n, pos))
    names = scenario["experiments"][0]["patterns"]
    full = [p for p in names if p not in PRIOR_AWARE]
    print("| map | drones | " + " | ".join(names) + " | SAREnv best | best prior-aware vs every full-coverage | vs SAREnv best |")
    print("|" + "---|" * (len(names) + 5))
    holds_full = holds_sarenv = cases = 0
    gains = {}
    for n, pos in rows:
        for k in (1, 2, 5):
            if (k, names[0]) not in pos:
                continue
            aware = max(pos[(k, p)] for p in PRIOR_AWARE if (k, p) in pos)
            top_full = max(pos[(k, p)] for p in full)
            ref = best[k].get(n)
            cases += 1
            holds_full += aware >= top_full
            ok_ref = ref is None or aware >= ref[1]
            holds_sarenv += ok_ref
            if ref:
                gains.setdefault(k, []).append(aware / ref[1] - 1)
            print("| %d | %d | %s | %s | %s | %s |" % (
                n, k, " | ".join("%.4f" % pos[(k, p)] for p in names),
                "%.4f (%s)" % (ref[1], ref[0]) if ref else "-",
                "holds" if aware >= top_full else "**not** (%.4f < %.4f)" % (aware, top_full),
                "%+.1f %%" % (100 * (aware / ref[1] - 1)) if ref else "-"))
    print()
    print("%d map x fleet cases (%s): best prior-aware >= every full-coverage pattern in %d, >= SAREnv's best in %d; "
          "mean gain over SAREnv's best: %s" % (
              cases, a.evaluate, holds_full, holds_sarenv,
              ", ".join("%d drone(s) %+.1f %%" % (k, 100 * sum(g) / len(g)) for k, g in sorted(gains.items()))))


if __name__ == "__main__":
    main()
