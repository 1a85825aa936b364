#!/usr/bin/python3
"""Upper bounds of pos for a path-length budget (docs/search.md, "Bounds";
the same formulas as core/search/search_bound.cpp, whose unit test checks
them): `area`, the fractional knapsack of the heaviest cells filling the
swept area A = 2 r L + k pi r^2; `centres`, the heaviest N cells with
N = floor((2 (r + c/sqrt2) L + k pi (r + c/sqrt2)^2) / c^2). r is the
detection reach (disc: its radius; footprint: half its diagonal), k the
number of vehicles, L their total path length.

usage: search_bounds.py [--crop M] [--length M] [--radius M] [--cell M] MAP.npy ...
prints one line per map: the map, the area bound and the centres bound.
"""
import argparse
import math
import sys

import numpy as np


def cropped(a, cell=30.0, crop=1800.0):
    """The map normalised to 1, then cells whose centres lie beyond `crop` m
    of the centre set to 0 (as crop_radius_m does)."""
    rows, cols = a.shape
    xs = -0.5 * cell * cols + (np.arange(cols) + 0.5) * cell
    ys = -0.5 * cell * rows + (np.arange(rows) + 0.5) * cell
    gx, gy = np.meshgrid(xs, ys)
    a = a / a.sum()
    return a if crop is None else np.where(np.hypot(gx, gy) > crop, 0.0, a)


def bounds(mass, cell, length, reach, paths=1):
    area = 2 * reach * length + paths * math.pi * reach * reach
    big = reach + cell / math.sqrt(2)
    n = (2 * big * length + paths * math.pi * big * big) / (cell * cell)
    m = np.sort(np.asarray(mass, dtype=np.float64).ravel())[::-1]
    k = area / (cell * cell)
    whole = min(int(math.floor(k)), m.size)
    a_bound = float(m[:whole].sum() + (k - whole) * m[whole] if whole < m.size else m.sum())
    c_bound = float(m[:min(int(math.floor(n)), m.size)].sum())
    return {"area": a_bound, "centres": c_bound, "swept_area_m2": area, "centres_max": n}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--crop", type=float, default=1800.0)
    ap.add_argument("--length", type=float, default=100000.0)
    ap.add_argument("--radius", type=float, default=80 * math.tan(0.5 * 45 * math.pi / 180))
    ap.add_argument("--cell", type=float, default=30.0)
    ap.add_argument("maps", nargs="+")
    a = ap.parse_args()
    print("| map | area bound | centres bound | A (m^2) | N |")
    print("|---|---|---|---|---|")
    for p in a.maps:
        b = bounds(cropped(np.load(p), a.cell, a.crop), a.cell, a.length, a.radius)
        print("| %s | %.4f | %.4f | %.0f | %.0f |" % (p, b["area"], b["centres"], b["swept_area_m2"], b["centres_max"]))


if __name__ == "__main__":
    sys.exit(main())
