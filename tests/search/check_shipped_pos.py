#!/usr/bin/env python3
"""pos <= poa (and pos_outside >= 0) on every trial of every shipped
scenario with a target.

usage: check_shipped_pos.py SARBENCH SCENARIO_DIR
"""
import atexit, csv, glob, json, os, shutil, subprocess, sys, tempfile

sarbench, folder = sys.argv[1], sys.argv[2]
work = tempfile.mkdtemp()
atexit.register(shutil.rmtree, work, True)
failures, trials, scenarios = [], 0, 0
for path in sorted(glob.glob(os.path.join(folder, "*.json"))):
    if os.path.basename(path) == "schema.json":
        continue
    text = json.load(open(path))
    if not any("target" in e for e in text.get("experiments", [])):
        continue
    scenarios += 1
    out = os.path.join(work, os.path.basename(path))
    subprocess.run([sarbench, "run", path, "--out", out, "--quiet", "--jobs", "2"], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for row in csv.DictReader(open(os.path.join(out, "results.csv"))):
        if row["status"] != "ok" or row.get("pos", "") == "":
            continue
        trials += 1
        pos, poa, outside = float(row["pos"]), float(row["poa"]), float(row["pos_outside"])
        if pos > poa + 1e-12 or outside < 0.0:
            failures.append(f"{os.path.basename(path)} trial {row['trial']} {row['algorithm']} {row['params']}: "
                            f"pos {pos} poa {poa} pos_outside {outside}")
for f in failures:
    print("FAIL", f)
print(f"{trials} trials of {scenarios} shipped scenarios with a target: {len(failures)} with pos > poa")
sys.exit(1 if failures or scenarios == 0 or trials == 0 else 0)
