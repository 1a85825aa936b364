#pragma once
// Random search areas for the property tests: convex and star-shaped
// (non-convex) outlines, holes and no-fly zones, drawn from one Rng so that
// a test's cases depend only on its seed.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "core/random/rng.hpp"
#include "core/region/search_area.hpp"

namespace sarbench::test {

// A random star-shaped (generally non-convex) polygon around (0, 0).
inline Ring star_polygon(Rng& rng, int n, double r0) {
  Ring ring;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const double r = r0 * rng.uniform(0.6, 1.0);
    ring.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return ring;
}

// A random convex polygon around (0, 0): the hull of points on a circle.
inline Ring convex_polygon(Rng& rng, int n, double r0) {
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(rng.uniform(0.0, 2.0 * std::numbers::pi));
  std::sort(angles.begin(), angles.end());
  Ring ring;
  for (double a : angles) ring.push_back({r0 * std::cos(a), r0 * std::sin(a)});
  return ring;
}

// A random area of radius about r0 around (0, 0), convex or star-shaped,
// with a square hole near the centre and a no-fly square off-centre
// (margin 2 m); `corridor` adds a no-fly corridor that splits it in two.
struct RandomArea {
  SearchArea area;
  double r0;
};
// `more`, when given, adds zones of its own for the drawn r0 (its draws come
// after the area's, so the area is the same with or without it).
inline RandomArea random_area(Rng& rng, bool convex, bool corridor,
                              const std::function<std::vector<Ring>(double r0)>& more = {}) {
  const double r0 = rng.uniform(200.0, 600.0);
  const Ring outer = convex ? convex_polygon(rng, 5 + static_cast<int>(rng.below(12)), r0)
                            : star_polygon(rng, 5 + static_cast<int>(rng.below(20)), r0);
  const double h = r0 * 0.1;
  const Ring hole = {{-h, -h}, {-h, h}, {h, h}, {h, -h}};
  const double z = r0 * 0.08, zx = r0 * 0.35;
  std::vector<Ring> zones = {{{zx - z, -z}, {zx + z, -z}, {zx + z, z}, {zx - z, z}}};
  if (corridor) zones.push_back({{0.55 * r0, -2 * r0}, {0.6 * r0, -2 * r0}, {0.6 * r0, 2 * r0}, {0.55 * r0, 2 * r0}});
  if (more)
    for (Ring& z : more(r0)) zones.push_back(std::move(z));
  return {make_search_area(Region(outer, {hole}), zones, 2.0), r0};
}

}  // namespace sarbench::test
