#pragma once
// Random search areas that are NOT star-shaped, for the full-coverage
// property tests: rectilinear polygons grown by random walks on a grid,
// combs with 2-6 teeth, U and L shapes at random proportions, each rotated
// by a random angle, with 0-3 rectangular holes and 0-2 no-fly squares
// (anywhere: inside, across the boundary, beside a hole). Drawn from one
// Rng, so a test's cases depend only on its seed.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/coverage/pattern_registry.hpp"
#include "core/random/rng.hpp"
#include "core/region/search_area.hpp"

namespace sarbench::test {

enum class NonStarKind { walk, comb, u_shape, l_shape };
inline const char* kind_name(NonStarKind k) {
  switch (k) {
    case NonStarKind::walk: return "walk";
    case NonStarKind::comb: return "comb";
    case NonStarKind::u_shape: return "U";
    case NonStarKind::l_shape: return "L";
  }
  return "?";
}

namespace detail_nonstar {

// The outline of a set of unit grid cells that is one edge-connected piece
// without holes and without cells touching only at a corner: the boundary
// edges chained counter-clockwise, collinear vertices dropped.
inline Ring cells_outline(const std::set<std::pair<int, int>>& cells) {
  auto in = [&](int x, int y) { return cells.count({x, y}) > 0; };
  // Directed edges with the interior on the left, keyed by their start.
  std::vector<std::pair<std::pair<int, int>, std::pair<int, int>>> edges;
  for (const auto& [x, y] : cells) {
    if (!in(x, y - 1)) edges.push_back({{x, y}, {x + 1, y}});
    if (!in(x + 1, y)) edges.push_back({{x + 1, y}, {x + 1, y + 1}});
    if (!in(x, y + 1)) edges.push_back({{x + 1, y + 1}, {x, y + 1}});
    if (!in(x - 1, y)) edges.push_back({{x, y + 1}, {x, y}});
  }
  std::vector<std::pair<int, int>> chain = {edges.front().first};
  std::pair<int, int> at = edges.front().second;
  while (at != chain.front()) {
    chain.push_back(at);
    for (const auto& e : edges)
      if (e.first == at) {
        at = e.second;
        break;
      }
  }
  Ring ring;
  const std::size_t n = chain.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto p = chain[(i + n - 1) % n], q = chain[i], r = chain[(i + 1) % n];
    const bool straight = (p.first == q.first && q.first == r.first) || (p.second == q.second && q.second == r.second);
    if (!straight) ring.push_back({static_cast<double>(q.first), static_cast<double>(q.second)});
  }
  return ring;
}

// A polyomino grown by a random walk on an n x n grid, with enclosed empty
// cells filled and corner-only contacts removed (retried until it has none).
inline Ring walk_polygon(Rng& rng) {
  for (;;) {
    const int n = 4 + static_cast<int>(rng.below(7));
    const int target = n * n / 2 + static_cast<int>(rng.below(static_cast<std::uint64_t>(n)));
    std::set<std::pair<int, int>> cells;
    int x = n / 2, y = n / 2;
    cells.insert({x, y});
    for (int step = 0; step < 40 * n * n && static_cast<int>(cells.size()) < target; ++step) {
      const int d = static_cast<int>(rng.below(4));
      const int nx = x + (d == 0) - (d == 1), ny = y + (d == 2) - (d == 3);
      if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
      x = nx, y = ny;
      cells.insert({x, y});
    }
    // Fill what the outside cannot reach (holes of the polyomino).
    std::set<std::pair<int, int>> outside;
    std::vector<std::pair<int, int>> todo = {{-1, -1}};
    while (!todo.empty()) {
      const auto c = todo.back();
      todo.pop_back();
      if (c.first < -1 || c.second < -1 || c.first > n || c.second > n) continue;
      if (cells.count(c) || outside.count(c)) continue;
      outside.insert(c);
      todo.push_back({c.first + 1, c.second});
      todo.push_back({c.first - 1, c.second});
      todo.push_back({c.first, c.second + 1});
      todo.push_back({c.first, c.second - 1});
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (!outside.count({i, j})) cells.insert({i, j});
    bool pinched = false;
    for (int i = -1; i < n && !pinched; ++i)
      for (int j = -1; j < n && !pinched; ++j) {
        const bool a = cells.count({i, j}), b = cells.count({i + 1, j}), c = cells.count({i, j + 1}),
                   d = cells.count({i + 1, j + 1});
        if ((a && d && !b && !c) || (b && c && !a && !d)) pinched = true;
      }
    if (pinched || cells.size() < 3) continue;
    Ring ring = cells_outline(cells);
    if (ring.size() >= 6) return ring;  // not a plain rectangle
  }
}

// A bar along the bottom with 2-6 teeth rising from it.
inline Ring comb_polygon(Rng& rng) {
  const int teeth = 2 + static_cast<int>(rng.below(5));
  const double bar = rng.uniform(0.1, 0.4), height = rng.uniform(0.6, 1.6);
  std::vector<double> widths, gaps;
  for (int i = 0; i < teeth; ++i) widths.push_back(rng.uniform(0.05, 0.3));
  for (int i = 0; i + 1 < teeth; ++i) gaps.push_back(rng.uniform(0.05, 0.3));
  Ring ring = {{0.0, 0.0}};
  double x = 0.0;
  for (int i = 0; i < teeth; ++i) x += widths[i] + (i + 1 < teeth ? gaps[i] : 0.0);
  ring.push_back({x, 0.0});
  // Up the last tooth, then back along the tops and gaps.
  double right = x;
  for (int i = teeth - 1; i >= 0; --i) {
    const double top = bar + height * rng.uniform(0.4, 1.0);
    ring.push_back({right, top});
    ring.push_back({right - widths[i], top});
    right -= widths[i];
    if (i > 0) {
      ring.push_back({right, bar});
      right -= gaps[i - 1];
      ring.push_back({right, bar});
    }
  }
  return ring;
}

inline Ring u_polygon(Rng& rng) {
  const double w = 1.0, h = rng.uniform(0.4, 1.5);
  const double left = rng.uniform(0.1, 0.4), right = rng.uniform(0.1, 0.4), floor = rng.uniform(0.1, 0.6) * h;
  return {{0, 0}, {w, 0}, {w, h}, {w - right, h}, {w - right, floor}, {left, floor}, {left, h}, {0, h}};
}

inline Ring l_polygon(Rng& rng) {
  const double w = 1.0, h = rng.uniform(0.4, 1.5);
  const double arm = rng.uniform(0.1, 0.7), leg = rng.uniform(0.1, 0.7) * h;
  return {{0, 0}, {w, 0}, {w, leg}, {arm, leg}, {arm, h}, {0, h}};
}

inline Ring transformed(const Ring& ring, double scale, double angle, Vec2 shift) {
  const double c = std::cos(angle), s = std::sin(angle);
  Ring out;
  for (const Vec2& p : ring) out.push_back({shift.x + scale * (c * p.x - s * p.y), shift.y + scale * (s * p.x + c * p.y)});
  return out;
}

inline Ring square(Vec2 c, double half_w, double half_h, double angle) {
  return transformed({{-half_w, -half_h}, {half_w, -half_h}, {half_w, half_h}, {-half_w, half_h}}, 1.0, angle, c);
}

}  // namespace detail_nonstar

struct NonStarArea {
  SearchArea area;
  double size = 0.0;  // the longer side of the bounding box before rotation
  NonStarKind kind = NonStarKind::walk;
  std::string describe() const {
    return std::string(kind_name(kind)) + " of " + std::to_string(area.region.outer().size()) + " vertices, " +
           std::to_string(area.region.holes().size()) + " holes, " + std::to_string(area.no_fly.size()) + " zones";
  }
};

// One random area of the given kind, about `size` metres across (200-800 m
// unless given), rotated by a random angle (a quarter of them axis-aligned).
inline NonStarArea nonstar_area(Rng& rng, NonStarKind kind) {
  using namespace detail_nonstar;
  Ring unit;
  switch (kind) {
    case NonStarKind::walk: unit = walk_polygon(rng); break;
    case NonStarKind::comb: unit = comb_polygon(rng); break;
    case NonStarKind::u_shape: unit = u_polygon(rng); break;
    case NonStarKind::l_shape: unit = l_polygon(rng); break;
  }
  double extent = 0.0;
  for (const Vec2& p : unit)
    for (const Vec2& q : unit) extent = std::max({extent, std::abs(p.x - q.x), std::abs(p.y - q.y)});
  const double size = rng.uniform(200.0, 800.0);
  const double angle = rng.below(4) == 0 ? 0.0 : rng.uniform(0.0, 2.0 * std::numbers::pi);
  const Vec2 shift{rng.uniform(-300.0, 300.0), rng.uniform(-300.0, 300.0)};
  const Ring outer = transformed(unit, size / extent, angle, shift);
  const Region bare(outer);
  const Box2 box = bare.bounds();
  auto random_point = [&] {
    return Vec2{rng.uniform(box.min.x, box.max.x), rng.uniform(box.min.y, box.max.y)};
  };
  // Holes: rectangles wholly inside, apart from the boundary and each other
  // (some very near it: the gap is drawn down to 0.5 % of the size).
  std::vector<Ring> holes;
  const int n_holes = static_cast<int>(rng.below(4));
  for (int tries = 0; static_cast<int>(holes.size()) < n_holes && tries < 200; ++tries) {
    const Ring h = square(random_point(), size * rng.uniform(0.02, 0.08), size * rng.uniform(0.02, 0.08),
                          rng.below(2) ? angle : rng.uniform(0.0, std::numbers::pi));
    std::vector<Ring> with = holes;
    with.push_back(h);
    if (!polygon_problem(outer, with).empty()) continue;
    bool apart = true;
    for (const Vec2& p : h) apart = apart && bare.boundary_distance(p) > 0.005 * size;
    if (apart) holes.push_back(h);
  }
  // No-fly squares: anywhere near the area, so some cross its boundary or
  // lie against a hole; redrawn when they would leave nothing to search.
  const int n_zones = static_cast<int>(rng.below(3));
  const double margin = rng.below(2) ? 0.0 : rng.uniform(0.5, 5.0);
  for (int tries = 0; tries < 50; ++tries) {
    std::vector<Ring> zones;
    for (int i = 0; i < n_zones; ++i) {
      const Vec2 c = random_point();
      zones.push_back(square(c, size * rng.uniform(0.03, 0.1), size * rng.uniform(0.03, 0.1),
                             rng.below(2) ? angle : rng.uniform(0.0, std::numbers::pi)));
    }
    try {
      SearchArea area = make_search_area(Region(outer, holes), zones, margin);
      if (area.searchable_area_m2 < 0.2 * bare.area()) continue;
      return {std::move(area), size, kind};
    } catch (const std::invalid_argument&) {
      continue;
    }
  }
  return {make_search_area(Region(outer, holes), {}, 0.0), size, kind};
}

// The kinds in turn: case n is kind n % 4.
inline NonStarArea nonstar_area(Rng& rng, int n) { return nonstar_area(rng, static_cast<NonStarKind>(n % 4)); }

// A sweep width from 1/40 to 1/4 of the area's size, log-uniform.
inline double nonstar_sweep(Rng& rng, const NonStarArea& a) {
  return a.size * std::exp(rng.uniform(std::log(1.0 / 40.0), std::log(0.25)));
}

// The full-coverage property cases: `areas` random areas (kind n % 4, a
// sweep from nonstar_sweep) x every full-coverage pattern, with a random
// direction for half of the directional ones; f(n, area, sweep, entry,
// direction). The same seed gives the same cases wherever they are drawn
// (the property test, its length check, the shapely sample).
template <class F>
void for_each_full_coverage_case(std::uint64_t seed, int areas, const F& f) {
  Rng rng(seed);
  for (int n = 0; n < areas; ++n) {
    const NonStarArea a = nonstar_area(rng, n);
    const double sw = nonstar_sweep(rng, a);
    for (const PatternEntry& e : pattern_entries()) {
      if (!e.full_coverage) continue;
      const std::optional<double> deg =
          e.directional && rng.below(2) ? std::optional<double>(rng.uniform(0.0, 180.0)) : std::nullopt;
      f(n, a, sw, e, deg);
    }
  }
}

}  // namespace sarbench::test
