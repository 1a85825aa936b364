#pragma once
// Random elevation models for the property tests: rotated grids whose
// heights are planes and gaussian bumps, drawn from one Rng.
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "core/random/rng.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench::test {

// A rotated grid of `cell` metres over [-half, half]^2 (and more), heights
// from `f` at the cell centres.
template <class F>
inline TerrainGrid random_grid(Rng& rng, double half, double cell, F f) {
  const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const double c = std::cos(angle), s = std::sin(angle);
  const std::size_t n = static_cast<std::size_t>(std::ceil(2.0 * 1.5 * half / cell)) + 2;
  // Local = o + col U + row V (cell centres); placement is its inverse.
  const Vec2 U{cell * c, cell * s}, V{-cell * s, cell * c};
  const double m = 0.5 * static_cast<double>(n - 1);
  const Vec2 o = Vec2{0.0, 0.0} - (m * U) - (m * V);
  GridPlacement p;
  const double det = U.x * V.y - V.x * U.y;
  p.cx = V.y / det, p.cy = -V.x / det, p.rx = -U.y / det, p.ry = U.x / det;
  p.c0 = -(p.cx * o.x + p.cy * o.y);
  p.r0 = -(p.rx * o.x + p.ry * o.y);
  std::vector<double> h(n * n);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 q = o + static_cast<double>(k) * U + static_cast<double>(r) * V;
      h[r * n + k] = f(q);
    }
  return TerrainGrid(n, n, std::move(h), p);
}

// A north-up grid of `cell` metres over [-half, half]^2 (and a cell more),
// heights from `f` at the cell centres.
inline TerrainGrid north_up_grid(double half, double cell, const std::function<double(Vec2)>& f) {
  const std::size_t n = static_cast<std::size_t>(std::ceil(2.0 * half / cell)) + 3;
  const Vec2 first{-half - cell, -half - cell};
  std::vector<double> h(n * n);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c)
      h[r * n + c] = f({first.x + cell * static_cast<double>(c), first.y + cell * static_cast<double>(r)});
  return TerrainGrid::north_up(n, n, std::move(h), first, cell);
}

// Planes and gaussian bumps (a few hills and hollows up to 80 m).
inline std::function<double(Vec2)> random_relief(Rng& rng, double half) {
  const double a = rng.uniform(-0.3, 0.3), b = rng.uniform(-0.3, 0.3), c = rng.uniform(0.0, 3000.0);
  std::vector<std::array<double, 4>> bumps;
  const int k = static_cast<int>(rng.below(6));
  for (int i = 0; i < k; ++i)
    bumps.push_back({rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-80.0, 80.0),
                     rng.uniform(0.1, 0.4) * half});
  return [=](Vec2 p) {
    double z = c + a * p.x + b * p.y;
    for (const auto& q : bumps) z += q[2] * std::exp(-((p.x - q[0]) * (p.x - q[0]) + (p.y - q[1]) * (p.y - q[1])) / (q[3] * q[3]));
    return z;
  };
}

}  // namespace sarbench::test
