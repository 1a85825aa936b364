#!/usr/bin/python3
"""Cross-checks sarbench's exact coverage figures with shapely on random
polygons with holes and no-fly zones: writes a scenario, runs it with
--save-paths, then recomputes area_m2, covered_area_m2 and overlap_ratio from
the region, the zones and the saved path (footprint: the square of side sw
aligned with each leg, extended sw/2 past its ends)."""
import csv, json, math, random, subprocess, sys, tempfile, pathlib
from shapely.geometry import Polygon
from shapely.ops import unary_union

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from shapely_footprint import footprint as shared_footprint  # noqa: E402

sarbench = sys.argv[1]
rng = random.Random(20261213)
regions = []
for i in range(12):
    r0 = rng.uniform(150, 500)
    n = rng.randint(5, 18)
    outer = []
    for k in range(n):
        a = 2 * math.pi * k / n
        r = r0 * rng.uniform(0.6, 1.0)
        outer.append([round(r * math.cos(a), 3), round(r * math.sin(a), 3)])
    h = r0 * 0.1
    hx = -0.3 * r0
    hole = [[hx - h, -h], [hx - h, h], [hx + h, h], [hx + h, -h]]
    z, zx = r0 * 0.08, r0 * 0.35
    zone = [[zx - z, -z], [zx + z, -z], [zx + z, z], [zx - z, z]]
    regions.append({"name": f"p{i}", "polygon": outer, "holes": [hole], "no_fly": [zone],
                    "home": {"x_m": outer[0][0], "y_m": outer[0][1]}})
scenario = {"format_version": 1, "name": "shapely_check", "seed": 3,
            # Directions only for the patterns that have one (the others
            # would repeat the same path three times).
            "experiments": [{"name": "tracks", "kind": "coverage", "regions": regions, "sweep_width_m": [15, 30],
                             "sweep_angle_deg": [0, 37, 90], "altitude_m": 30, "speed_m_s": 8,
                             "patterns": ["parallel_line", "creeping_line"]},
                            {"name": "rings", "kind": "coverage", "regions": regions, "sweep_width_m": [15, 30],
                             "altitude_m": 30, "speed_m_s": 8,
                             "patterns": ["spiral_long_edge_first", "expanding_square"]}]}
work = pathlib.Path(tempfile.mkdtemp())
(work / "s.json").write_text(json.dumps(scenario))
subprocess.run([sarbench, "run", str(work / "s.json"), "--out", str(work / "out"), "--quiet", "--save-paths"],
               check=True, stdout=subprocess.DEVNULL)

def footprint(a, b, half):
    return shared_footprint(a, b, half, 3)

by_name = {r["name"]: r for r in regions}
worst = 0.0
checked = 0
failures = 0
for row in csv.DictReader(open(work / "out" / "results.csv")):
    if row["status"] != "ok":
        print("FAIL: trial", row["trial"], row["algorithm"], row["error"]); failures += 1; continue
    r = by_name[row["region"]]
    searchable = Polygon(r["polygon"], r["holes"]).difference(Polygon(r["no_fly"][0]))
    pts = [tuple(map(float, l)) for l in list(csv.reader(open(work / "out" / "paths" / (row["trial"] + ".csv"))))[1:]]
    sw = float(row["sweep_width_m"])
    segs = [(pts[k - 1], pts[k]) for k in range(1, len(pts)) if pts[k - 1][:2] != pts[k][:2]]
    feet = [footprint(a, b, sw / 2) for a, b in segs] or [footprint(pts[0], pts[0], sw / 2)]
    covered = unary_union(feet).intersection(searchable).area
    # Pairs that meet: a sweep over the footprints' x extents (all pairs
    # would be quadratic in the path length).
    bounds = [f.bounds for f in feet]
    order = sorted(range(len(feet)), key=lambda k: bounds[k][0])
    pairs = []
    for a, i in enumerate(order):
        bi = bounds[i]
        for j in order[a + 1:]:
            bj = bounds[j]
            if bj[0] > bi[2]:
                break
            if bj[1] <= bi[3] and bi[1] <= bj[3] and feet[i].intersects(feet[j]):
                pairs.append(feet[i].intersection(feet[j]))
    twice = unary_union([p for p in pairs if p.area > 0]).intersection(searchable).area
    area = searchable.area
    for what, mine, theirs in (("area_m2", float(row["area_m2"]), area),
                               ("covered_area_m2", float(row["covered_area_m2"]), covered),
                               ("overlap", float(row["overlap_ratio"]) * area, twice)):
        err = abs(mine - theirs) / area
        worst = max(worst, err)
        if err > 0.001:
            print(f"FAIL: trial {row['trial']} {row['algorithm']} {what}: sarbench {mine:.3f}, shapely {theirs:.3f}")
            failures += 1
    checked += 1
print(f"{checked} trials cross-checked with shapely; worst difference {worst * 100:.5f} % of the area")
sys.exit(1 if failures or checked == 0 else 0)
