#!/usr/bin/python3
"""The README's wind and vehicles table: scenarios/wind_vehicles.json run,
one row per area, wind and vehicle, with the time from the first takeoff
to the last landing (battery sorties and swaps included), the sorties, the
energy, POS and t_pos50_s (on the sorties' clock); with --figure, the
plane's skip-ordered path over SAREnv's disc in the 10 m/s north wind
drawn by `sarbench plot coverage` (its turns as flown, its sorties).

usage: bench/wind_vehicles_table.py SARBENCH [OUT_DIR] [--figure FILE.svg|png]
"""
import csv
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIO = os.path.join(HERE, "..", "scenarios", "wind_vehicles.json")
VEHICLES = {"px4_iris_sitl": "Iris", "px4_plane_sitl": "plane", "px4_standard_vtol_sitl": "VTOL"}
AREAS = {"sarenv_medium": "SAREnv medium", "zurich": "Zurich"}
SIDES = {"0": "N", "90": "E"}


def cell(row, key, fmt):
    value = row.get(key, "")
    return fmt.format(float(value)) if value not in ("", None) else ""


def area_of(experiment):
    for key in AREAS:
        if experiment.startswith(key):
            return key
    raise SystemExit(f"unknown experiment {experiment}")


def wind_of(row):
    speed = row["wind_speed_m_s"]
    return (0.0, "") if speed in ("", "0") else (float(speed), row["wind_from_deg"])


def main():
    args = [a for a in sys.argv[1:] if a != "--figure"]
    figure = sys.argv[sys.argv.index("--figure") + 1] if "--figure" in sys.argv else None
    if figure:
        args.remove(figure)
    sarbench = args[0]
    out = args[1] if len(args) > 1 else tempfile.mkdtemp()
    subprocess.run([sarbench, "run", SCENARIO, "--out", out, "--save-paths", "--quiet", "--force"], check=True,
                   stdout=subprocess.DEVNULL)
    rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
    order = list(VEHICLES)
    rows.sort(key=lambda r: (list(AREAS).index(area_of(r["experiment"])), wind_of(r), order.index(r["profile"])))
    print("| area | wind m/s from | vehicle | status | time s | sorties | energy Wh | coverage | POS | t_pos50 s |")
    print("|---|---|---|---|---:|---:|---:|---:|---:|---:|")
    last = None
    for r in rows:
        area = AREAS[area_of(r["experiment"])]
        speed, side = wind_of(r)
        wind = "calm" if speed == 0.0 else f"{speed:g} {SIDES.get(side, side + ' deg')}"
        shown_area = area if area != (last or ("", ""))[0] else ""
        shown_wind = wind if (area, wind) != last else ""
        last = (area, wind)
        print(f"| {shown_area} | {shown_wind} | {VEHICLES[r['profile']]} | {r['status']} "
              f"| {cell(r, 'total_time_s', '{:.0f}')} | {r['sorties']} | {cell(r, 'energy_wh', '{:.1f}')} "
              f"| {cell(r, 'coverage_ratio', '{:.3f}')} | {cell(r, 'pos', '{:.4f}')} "
              f"| {cell(r, 't_pos50_s', '{:.0f}')} |")
    if figure:
        plane = [r for r in rows if r["profile"] == "px4_plane_sitl" and r["experiment"] == "sarenv_medium_wind"
                 and wind_of(r) == (10.0, "0")]
        subprocess.run([sarbench, "plot", "coverage", out, "--trial", plane[0]["trial"], "--width", "1000",
                        "--out", figure], check=True)


if __name__ == "__main__":
    main()
