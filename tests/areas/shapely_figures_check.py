#!/usr/bin/python3
"""Cross-checks coverage_figures with shapely (GEOS) on the full-coverage
property test's random non-star areas (and a few multi-part ones): the
sample executable writes each case's parts, inflated no-fly zones, sweep
width, path and our figures; here the searchable area is rebuilt (parts
minus holes minus zones) and the covered area recomputed as the union of
the footprints (the square of side sw along each leg, extended sw/2 past
its ends) intersected with it. Both must agree within 1e-4 of the area."""
import json, math, subprocess, sys, tempfile, pathlib
from shapely.geometry import Polygon
from shapely.ops import unary_union

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from shapely_footprint import footprint as shared_footprint  # noqa: E402

sample = sys.argv[1]
work = pathlib.Path(tempfile.mkdtemp())
subprocess.run([sample, str(work / "sample.json")], check=True)
cases = json.loads((work / "sample.json").read_text())["cases"]

def footprint(a, b, half):
    return shared_footprint(a, b, half, 6)

worst = 0.0
failures = 0
for c in cases:
    parts = unary_union([Polygon(p["outer"], p["holes"]) for p in c["parts"]])
    searchable = parts.difference(unary_union([Polygon(z) for z in c["keep_out"]])) if c["keep_out"] else parts
    pts = c["path"]
    half = c["sweep_width_m"] / 2
    feet = [footprint(pts[k - 1], pts[k], half) for k in range(1, len(pts)) if pts[k - 1] != pts[k]]
    if not feet and pts:
        feet = [footprint(pts[0], pts[0], half)]
    covered = unary_union(feet).intersection(searchable).area if feet else 0.0
    area = searchable.area
    d_area = abs(area - c["area_m2"]) / area
    d_cov = abs(covered - c["covered_area_m2"]) / area
    worst = max(worst, d_area, d_cov)
    if d_area > 1e-4 or d_cov > 1e-4:
        failures += 1
        print(f"FAIL {c['pattern']} on {c['name']}, sweep {c['sweep_width_m']:.3f} m: area {c['area_m2']:.3f} "
              f"(shapely {area:.3f}), covered {c['covered_area_m2']:.3f} (shapely {covered:.3f})")
print(f"{len(cases)} cases; largest difference {worst:.3g} of the area")
sys.exit(1 if failures or len(cases) < 100 else 0)
