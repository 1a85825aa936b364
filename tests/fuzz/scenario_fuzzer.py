#!/usr/bin/python3
"""Scenario fuzzer: seeded random scenarios drawn from the whole format,
run by a sarbench built with AddressSanitizer and UBSan
(-DSARBENCH_SANITIZE=ON). Each scenario is validated, run (--save-paths,
--save-curves), reported, plotted and exported as missions; any sanitizer
report, signal or exit code other than 0, 1 (no trial ok) and 2 (refused
input) is a failure, and the scenario is kept in FAILDIR to become a
regression test. A command still running after --timeout seconds is
stopped and reported as slow (its scenario kept in FAILDIR too): a
performance finding, not a memory error, so it does not fail the run.

The scenarios mix: rectangles, polygons (convex, star-shaped, rectilinear
walks, combs) with holes and no-fly zones and margins, circles, GIS files;
homes, bases, fleets (1-4 vehicles, strips or balanced), small batteries
(sorties), budgets (path length or flight time), priors (uniform, gaussian,
isrid, SAREnv .npy rasters), detection models, cameras, sweep angles
(numbers and "best"), every coverage pattern with random parameters, the
mission kind with QGroundControl's test missions, and reach experiments
with every planner (optimising ones with a random objective) over presets,
random obstacles and generated worlds.
Sizes are kept small so that a scenario runs in about a second.

usage: scenario_fuzzer.py SARBENCH SOURCE_DIR --count N [--seed S] [--faildir DIR]
"""
import argparse
import json
import math
import os
import pathlib
import random
import shutil
import subprocess
import sys
import tempfile

PATTERNS = ["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first",
            "expanding_square", "sector_search", "density_strips", "greedy_lookahead", "orienteering"]
PLANNERS = ["thesis_rrt", "thesis_rrt_biased", "thesis_rrt_goal", "rrt", "rrt_star", "ompl_rrt", "ompl_rrt_connect",
            "ompl_rrt_star", "ompl_informed_rrt_star", "ompl_sorrt_star", "ompl_rrt_sharp", "ompl_lbtrrt",
            "ompl_bit_star", "ompl_abit_star", "ompl_ait_star", "ompl_prm_star", "ompl_lazy_prm_star", "ompl_fmt",
            "ompl_kpiece1", "ompl_biest", "ompl_sbl"]
# Those that take an objective (the others refuse one).
OPTIMISING = {"rrt_star", "ompl_rrt_star", "ompl_informed_rrt_star", "ompl_sorrt_star", "ompl_rrt_sharp",
              "ompl_lbtrrt", "ompl_bit_star", "ompl_abit_star", "ompl_prm_star"}


def reach_planner(name, rng):
    p = {"name": name, "max_iterations": 1500, "time_limit_s": 0.5}
    if name in OPTIMISING:
        objective = rng.choice(["first_solution", "path_length", "flight_time"])
        if objective != "first_solution":
            p["objective"] = objective
            if rng.random() < 0.5:
                p["progress_every_iterations"] = rng.choice([1, 50, 500])
    return p


def star(rng, r0, n):
    return [[round(r0 * rng.uniform(0.5, 1.0) * math.cos(2 * math.pi * k / n), 3),
             round(r0 * rng.uniform(0.5, 1.0) * math.sin(2 * math.pi * k / n), 3)] for k in range(n)]


def comb(rng, size):
    teeth = rng.randint(2, 5)
    w = size / (2 * teeth)
    ring = [[0, 0], [size, 0]]
    x = size
    for t in range(teeth):
        top = rng.uniform(0.4, 1.0) * size
        ring += [[x, top], [x - w, top]]
        x -= w
        if t + 1 < teeth:
            ring += [[x, 0.2 * size], [x - w, 0.2 * size]]
            x -= w
    return [[round(a, 3), round(b, 3)] for a, b in ring]


def rotated(ring, deg, dx, dy):
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    return [[round(dx + c * x - s * y, 3), round(dy + s * x + c * y, 3)] for x, y in ring]


def square(cx, cy, h):
    return [[cx - h, cy - h], [cx + h, cy - h], [cx + h, cy + h], [cx - h, cy + h]]


def region(rng, i, src):
    kind = rng.choice(["rect", "star", "comb", "u", "circle", "file", "rect_poly"])
    size = rng.uniform(150, 900)
    r = {"name": f"r{i}"}
    if kind == "rect":
        r.update(length_m=round(size, 2), breadth_m=round(size * rng.uniform(0.3, 1.0), 2),
                 home=rng.choice(["A", "B", "C", "D", "centre"]))
        return r, size
    if kind == "circle":
        r["circle"] = {"centre": [0, 0], "radius_m": round(size / 2, 2)}
        return r, size
    if kind == "file":
        r["file"] = str(pathlib.Path(src) / "scenarios" / "areas" / rng.choice(
            ["f2c_test_field.geojson", "search_area_valley.geojson", "search_area_zurich.geojson"]))
        return r, 2000.0
    if kind == "star":
        outer = star(rng, size / 2, rng.randint(5, 14))
    elif kind == "comb":
        outer = rotated(comb(rng, size), rng.uniform(0, 360), 0, 0)
    elif kind == "u":
        f = rng.uniform(0.2, 0.7)
        outer = rotated([[0, 0], [size, 0], [size, size], [0.7 * size, size], [0.7 * size, f * size],
                         [0.3 * size, f * size], [0.3 * size, size], [0, size]], rng.uniform(0, 360), 0, 0)
    else:
        outer = rotated([[0, 0], [size, 0], [size, 0.6 * size], [0, 0.6 * size]], rng.choice([0, 90, rng.uniform(0, 360)]), 0, 0)
    r["polygon"] = outer
    xs, ys = [p[0] for p in outer], [p[1] for p in outer]
    cx, cy = sum(xs) / len(xs), sum(ys) / len(ys)
    if kind == "star" and rng.random() < 0.5:
        r["holes"] = [square(cx, cy, size * 0.05)]
    if rng.random() < 0.5:
        zx = cx + rng.uniform(-0.3, 0.3) * size
        zy = cy + rng.uniform(-0.3, 0.3) * size
        r["no_fly"] = [square(zx, zy, size * rng.uniform(0.03, 0.1))]
    if rng.random() < 0.5:
        r["home"] = {"x_m": round(cx + rng.uniform(-0.6, 0.6) * size, 2), "y_m": round(cy + rng.uniform(-0.6, 0.6) * size, 2)}
    return r, size


def pattern(rng):
    name = rng.choice(PATTERNS)
    if rng.random() < 0.7:
        return name
    params = {}
    if name == "sector_search":
        params = {"sectors": rng.choice([1, 3, 4, 6]), "orientation_deg": round(rng.uniform(0, 360), 1)}
    elif name == "greedy_lookahead":
        params = {"depth": rng.randint(1, 3), "step": rng.choice([0.5, 1, 1.5])}
    elif name == "density_strips":
        params = {"directions": rng.choice([2, 4, 8]), "bridge_tiles": rng.randint(0, 4)}
    elif name == "orienteering":
        params = {"directions": rng.choice([1, 2, 4]), "lattice": rng.choice([0, 1]), "early": rng.choice([0, 1]),
                  "iterations": rng.choice([10, 100, 300])}
    return {"name": name, "params": params} if params else name


def coverage(rng, n, src):
    regions, sizes = zip(*[region(rng, i, src) for i in range(rng.randint(1, 2))])
    size = min(sizes)
    e = {"name": f"c{n}", "kind": "coverage", "regions": list(regions),
         "altitude_m": rng.choice([20, 40, 60, [30, 50]]), "speed_m_s": rng.choice([5, 8, 12, [6, 10]]),
         "patterns": list({json.dumps(p): p for p in (pattern(rng) for _ in range(rng.randint(1, 4)))}.values())}
    if rng.random() < 0.2:
        e["camera"] = {"sensor_width_mm": 6.17, "sensor_height_mm": 4.55, "focal_length_mm": rng.choice([4.5, 8.8]),
                       "image_width_px": 4000, "side_overlap_pct": rng.choice([20, 60]), "front_overlap_pct": 70}
    else:
        e["sweep_width_m"] = rng.choice([round(size * rng.uniform(0.03, 0.2), 2), [round(size * 0.05, 2), round(size * 0.12, 2)]])
    if rng.random() < 0.3:
        e["sweep_angle_deg"] = rng.choice([0, 37, "best", [0, "best"]])
    if rng.random() < 0.3:
        e["no_fly_margin_m"] = rng.choice([0, 2, 5])
    if rng.random() < 0.3:
        e["fleet"] = {"vehicles": rng.choice([2, 3, [1, 4]]), "partition": rng.choice(["strips", "balanced"])}
    if rng.random() < 0.3 and len(regions) == 1 and "file" not in regions[0]:
        # A point of the area and its middle: both inside its bounds.
        r = regions[0]
        if "polygon" in r:
            xs, ys = [q[0] for q in r["polygon"]], [q[1] for q in r["polygon"]]
            a, b = r["polygon"][0], [(min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2]
        elif "circle" in r:
            a, b = [0, 0], [0, r["circle"]["radius_m"] * 0.5]
        else:
            a, b = [0, 0], [r["length_m"] / 2, r["breadth_m"] / 2]
        e["bases"] = [{"x_m": round(a[0], 2), "y_m": round(a[1], 2)}, {"x_m": round(b[0], 2), "y_m": round(b[1], 2)}]
    needs_prior = any((p if isinstance(p, str) else p["name"]) in ("density_strips", "greedy_lookahead", "orienteering") for p in e["patterns"])
    if needs_prior or rng.random() < 0.4:
        prior = rng.choice(["uniform", "gaussian", "isrid", "raster"])
        if prior == "uniform":
            p = "uniform"
        elif prior == "gaussian":
            p = {"kind": "gaussian", "centre": [0, 0], "sigma_m": round(size * rng.uniform(0.1, 0.5), 1)}
        elif prior == "isrid":
            p = {"kind": "isrid", "ipp": [0, 0], "terrain": rng.choice(["flat", "mountainous"]),
                 "climate": rng.choice(["temperate", "dry"])}
        else:
            p = {"kind": "raster", "file": str(pathlib.Path(src) / "scenarios" / "sarenv" / "map_1.npy"),
                 "cell_m": rng.choice([5, 30]), "centre": [0, 0], "row0": "south"}
        det = rng.choice(["footprint", {"kind": "footprint", "pd": 0.7}, {"kind": "disc", "fov_deg": 45},
                          {"kind": "inverse_cube"}])
        e["target"] = {"prior": p, "detection": det, "targets_per_trial": rng.choice([1, 50, 400])}
        e["seeds"] = rng.choice([1, 2])
        if rng.random() < 0.6:
            e["budget"] = rng.choice([{"path_length_m": round(size * rng.uniform(2, 20))},
                                      {"flight_time_s": round(size * rng.uniform(0.5, 3))}])
    return e


def reach(rng, n):
    world = rng.choice([{"preset": "thesis"},
                        {"bounds": {"min": [0, 0, 0], "max": [100, 100, 40]},
                         "obstacles": [{"kind": "cylinder", "base": [50, 50, 0], "radius": 8, "height": 30},
                                       {"kind": "sphere", "centre": [30, 70, 15], "radius": 6},
                                       {"kind": "box", "centre": [70, 30, 10], "size": [10, 6, 20], "yaw_deg": 30}]},
                        {"bounds": {"min": [0, 0, 0], "max": [100, 100, 40]},
                         "generators": [{"kind": rng.choice(["forest", "urban"])}]}])
    return {"name": f"w{n}", "kind": "reach", "seeds": 2, "world": world, "start": [5, 5, 5], "goal": [90, 90, 20],
            "goal_tolerance_m": 4,
            "planners": [reach_planner(p, random.Random(f"{n}:{p}")) for p in rng.sample(PLANNERS, 2)]}


def scenario(rng, k, src):
    exps = [coverage(rng, 0, src)]
    if rng.random() < 0.25:
        exps.append(reach(rng, 1))
    if rng.random() < 0.15:
        exps.append({"name": "m", "kind": "mission",
                     "missions": [str(pathlib.Path(src) / "tests" / "data" / "qgc" / "SectionTest.plan")],
                     "regions": [{"name": "around", "polygon": [[-40, -120], [350, -120], [350, 70], [-40, 70]]}],
                     "sweep_width_m": 20, "altitude_m": 20, "speed_m_s": 5, "patterns": ["parallel_line"]})
    s = {"format_version": 1, "name": f"fuzz{k}", "seed": rng.randrange(1 << 31), "experiments": exps}
    if any("file" in r for e in exps for r in e.get("regions", [])) or any(e["kind"] == "mission" for e in exps):
        s["origin"] = {"lat_deg": 47.3769, "lon_deg": 8.5417, "alt_m": 400}
    if rng.random() < 0.3:
        s["vehicle"] = {"profile": "px4_iris_sitl", "overrides": {"battery_wh": rng.choice([20, 40, 100])}}
    return s


def run(cmd, timeout):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stderr
    except subprocess.TimeoutExpired:
        return "timeout", ""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sarbench")
    ap.add_argument("source")
    ap.add_argument("--count", type=int, default=40)
    ap.add_argument("--seed", type=int, default=20261218)
    ap.add_argument("--faildir", default="fuzz_failures")
    ap.add_argument("--timeout", type=float, default=120)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    a.source = str(pathlib.Path(a.source).resolve())
    env_bad = ("AddressSanitizer", "runtime error:", "LeakSanitizer", "UndefinedBehaviorSanitizer")
    failures, slow, refused, no_ok = [], [], 0, 0
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(a.count):
            s = scenario(rng, k, a.source)
            path = pathlib.Path(tmp) / f"fuzz{k}.json"
            path.write_text(json.dumps(s, indent=1))
            out = pathlib.Path(tmp) / f"out{k}"
            steps = [[a.sarbench, "validate", str(path)],
                     [a.sarbench, "run", str(path), "--out", str(out), "-q", "--save-paths", "--save-curves"]]
            problem = None
            for cmd in steps:
                rc, err = run(cmd, a.timeout)
                if rc == "timeout":
                    slow.append(f"{path.name}: {cmd[1]} still running after {a.timeout:g} s")
                    print(f"SLOW {slow[-1]}", flush=True)
                    os.makedirs(a.faildir, exist_ok=True)
                    shutil.copy(path, pathlib.Path(a.faildir) / path.name)
                    break
                if rc not in (0, 1, 2) or any(b in err for b in env_bad):
                    problem = f"{cmd[1]}: exit {rc}: {err.strip()[-400:]}"
                    break
                if rc == 2:
                    refused += 1
                    break
                if cmd[1] == "run" and rc == 1:
                    no_ok += 1
            if problem is None and (out / "results.csv").exists() and not (slow and slow[-1].startswith(path.name)):
                for cmd in ([a.sarbench, "report", str(out)],
                            [a.sarbench, "export", "mission", str(out), "--all", "--format", "plan", "--out-dir", str(out / "m")],
                            [a.sarbench, "plot", "coverage", str(out), "--trial", "0", "--out", str(out / "c.svg")]):
                    rc, err = run(cmd, a.timeout)
                    if rc == "timeout" or rc not in (0, 1, 2) or any(b in err for b in env_bad):
                        problem = f"{' '.join(cmd[1:3])}: exit {rc}: {err.strip()[-400:]}"
                        break
            if problem:
                os.makedirs(a.faildir, exist_ok=True)
                shutil.copy(path, pathlib.Path(a.faildir) / path.name)
                failures.append(f"{path.name}: {problem}")
                print(f"FAIL {path.name}: {problem}", flush=True)
            shutil.rmtree(out, ignore_errors=True)
    print(f"{a.count} scenarios (seed {a.seed}): {len(failures)} failures, {len(slow)} slow, {refused} refused as bad "
          f"input, {no_ok} runs without an ok trial")
    # A generator that mostly makes refused scenarios tests nothing.
    if refused > a.count // 4:
        print("FAIL: too many scenarios refused; the generator drifts from the format")
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
