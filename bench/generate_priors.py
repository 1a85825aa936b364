#!/usr/bin/python3
"""Seeded test priors on SAREnv's grid (660 x 660 cells of 30 m, centred on
the origin, row 0 the southern row, normalised to 1; a scenario's
crop_radius_m crops them as it crops SAREnv's maps). Four families, the
seed choosing the family (seed % 4) and everything else:

  rings     ISRID distance rings (a hiker category's quartiles) round an
            initial planning point up to 400 m from the centre, with a
            heading bias (1 + a cos(angle - heading));
  gaussians 1 to 6 gaussians, anisotropic and rotated, centres within
            3 km of the centre, sigmas 150 m to 2.5 km;
  linear    2 to 8 trails or streams: random polylines (3 to 10 legs of
            0.3 to 3 km) one or two cells wide, each with its own weight,
            over a ring background of 10 to 40 %;
  blend     a random mixture of the three.

usage: generate_priors.py OUT_DIR N [FIRST_SEED]   writes prior_<seed>.npy
"""
import math
import os
import sys

import numpy as np

CELL = 30.0
SIZE = 660
# ISRID hiker distance quartiles (25, 50, 75, 95 %), metres, as
# core/search/probability_grid.cpp has them.
QUARTILES = [(600, 1800, 3200, 9900), (1100, 3100, 5800, 18300), (1600, 3200, 6500, 19300), (1300, 2100, 6600, 13100)]
FAMILIES = ["rings", "gaussians", "linear", "blend"]


def _centres():
    c = -0.5 * CELL * SIZE + (np.arange(SIZE) + 0.5) * CELL
    return np.meshgrid(c, c)  # x by column, y by row (row 0 south)


def rings(rng, gx, gy):
    q = QUARTILES[rng.integers(len(QUARTILES))]
    ipp = rng.uniform(-1, 1, 2) * 400.0
    d = np.hypot(gx - ipp[0], gy - ipp[1])
    levels = [0.0, 0.25, 0.5, 0.75, 0.95]
    knots = [0.0] + list(q)
    dens = np.zeros_like(d)
    for i in range(4):
        inside = (d >= knots[i]) & (d < knots[i + 1])
        dens[inside] = (levels[i + 1] - levels[i]) / (knots[i + 1] - knots[i])
    tail = d >= knots[4]
    dens[tail] = (0.20 / (q[3] - q[2]))
    dens = dens / (2 * math.pi * np.maximum(d, 0.5 * CELL))  # radial density to areal
    heading, a = rng.uniform(0, 2 * math.pi), rng.uniform(0, 0.8)
    return dens * (1 + a * np.cos(np.arctan2(gy - ipp[1], gx - ipp[0]) - heading))


def gaussians(rng, gx, gy):
    out = np.zeros_like(gx)
    for _ in range(rng.integers(1, 7)):
        cx, cy = rng.uniform(-3000, 3000, 2)
        sx, sy = rng.uniform(150, 2500, 2)
        th = rng.uniform(0, math.pi)
        u = (gx - cx) * math.cos(th) + (gy - cy) * math.sin(th)
        v = -(gx - cx) * math.sin(th) + (gy - cy) * math.cos(th)
        out += rng.uniform(0.2, 1.0) * np.exp(-0.5 * ((u / sx) ** 2 + (v / sy) ** 2)) / (sx * sy)
    return out


def _polyline_cells(rng):
    """Cells (row, col) of a random polyline, one or two cells wide."""
    width = int(rng.integers(1, 3))
    p = rng.uniform(-3000, 3000, 2)
    heading = rng.uniform(0, 2 * math.pi)
    cells = set()
    for _ in range(rng.integers(3, 11)):
        heading += rng.normal(0, 0.6)
        length = rng.uniform(300, 3000)
        q = p + length * np.array([math.cos(heading), math.sin(heading)])
        steps = int(length / (0.25 * CELL)) + 1
        for t in np.linspace(0, 1, steps):
            x, y = p + t * (q - p)
            c = int(math.floor(x / CELL + 0.5 * SIZE))
            r = int(math.floor(y / CELL + 0.5 * SIZE))
            for dc in range(width):
                for dr in range(width):
                    if 0 <= r + dr < SIZE and 0 <= c + dc < SIZE:
                        cells.add((r + dr, c + dc))
        p = q
    return cells


def linear(rng, gx, gy):
    back = rings(rng, gx, gy)
    share = rng.uniform(0.1, 0.4)
    back = share * back / back.sum()
    feat = np.zeros_like(gx)
    for _ in range(rng.integers(2, 9)):
        cells = _polyline_cells(rng)
        if not cells:
            continue
        rr, cc = zip(*cells)
        feat[list(rr), list(cc)] += rng.uniform(0.2, 1.0) / len(cells)
    if feat.sum() > 0:
        feat = (1 - share) * feat / feat.sum()
    return back + feat


def make_prior(seed):
    """The prior of `seed`: (family, 660 x 660 array, row 0 south, sum 1)."""
    rng = np.random.default_rng(seed)
    gx, gy = _centres()
    family = FAMILIES[seed % 4]
    if family == "blend":
        parts = [f(rng, gx, gy) for f in (rings, gaussians, linear)]
        w = rng.dirichlet([1.0, 1.0, 1.0])
        a = sum(wi * p / p.sum() for wi, p in zip(w, parts))
    else:
        a = {"rings": rings, "gaussians": gaussians, "linear": linear}[family](rng, gx, gy)
    a = np.asarray(a, dtype=np.float64)
    return family, a / a.sum()


def main():
    out, n = sys.argv[1], int(sys.argv[2])
    first = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    os.makedirs(out, exist_ok=True)
    for seed in range(first, first + n):
        family, a = make_prior(seed)
        np.save(os.path.join(out, "prior_%d.npy" % seed), a)
        print("prior_%d.npy %s" % (seed, family))


if __name__ == "__main__":
    main()
