#!/usr/bin/python3
"""The README's terrain table: scenarios/davos_terrain.json run, one row
per experiment, pattern and sweep direction (the spirals and the expanding
square have none), with the flight time, energy, coverage and GSD at the
true footprint, POS, t_pos50_s and the height above the ground.

usage: bench/davos_table.py SARBENCH [OUT_DIR]
"""
import csv
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIO = os.path.join(HERE, "..", "scenarios", "davos_terrain.json")


def cell(row, key, fmt):
    value = row.get(key, "")
    return fmt.format(float(value)) if value not in ("", None) else ""


def main():
    sarbench = sys.argv[1]
    out = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp()
    subprocess.run([sarbench, "run", SCENARIO, "--out", out, "--save-paths", "--quiet", "--force"], check=True,
                   stdout=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
    print("| experiment | pattern | direction | status | flight s | energy Wh | coverage | GSD cm/px (min-max) "
          "| POS | t_pos50 s | min AGL m | max AGL m |")
    print("|---|---|---|---|---:|---:|---:|---|---:|---:|---:|---:|")
    seen = set()
    for r in rows:
        key = (r["experiment"], r["algorithm"], r["sweep_angle_deg"])
        if key in seen:
            continue  # the patterns without a direction, flown once per direction asked
        seen.add(key)
        gsd = ""
        if r.get("gsd_min_cm_px"):
            gsd = f"{float(r['gsd_min_cm_px']):.2f}-{float(r['gsd_max_cm_px']):.2f}"
        elif r.get("gsd_cm_px"):
            gsd = f"{float(r['gsd_cm_px']):.2f}"
        print(f"| {r['experiment']} | {r['algorithm']} | {r['sweep_angle_deg']} | {r['status']} "
              f"| {cell(r, 'flight_time_s', '{:.0f}')} | {cell(r, 'energy_wh', '{:.1f}')} "
              f"| {cell(r, 'coverage_ratio', '{:.4f}')} | {gsd} | {cell(r, 'pos', '{:.4f}')} "
              f"| {cell(r, 't_pos50_s', '{:.0f}')} | {cell(r, 'min_agl_m', '{:.1f}')} | {cell(r, 'max_agl_m', '{:.1f}')} |")


if __name__ == "__main__":
    main()
