#pragma once
// Independent checks of a coverage path against its area, for the property
// tests: zones kept out of, the boundary seen, and how much of the path is
// transit rather than search. Sampled on rasters and along the rings, not
// with the polygon operations the patterns use.
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "core/coverage/swept_coverage.hpp"
#include "core/region/search_area.hpp"

namespace sarbench::test {

// No segment passes through a keep-out zone's interior (touching is allowed).
inline bool path_clear_of_zones(const SearchArea& area, const Waypoints& w) {
  for (const Ring& z : area.keep_out) {
    const Ring inner = inflate_ring(z, -1e-4);
    for (std::size_t k = 1; k < w.size(); ++k)
      if (segment_enters(inner, xy(w[k - 1]), xy(w[k]))) return false;
  }
  return true;
}

namespace detail_checks {

inline bool in_quad(const std::array<Vec2, 4>& q, Vec2 p, double tol) {
  for (int i = 0; i < 4; ++i) {
    const Vec2 a = q[i], b = q[(i + 1) % 4], e = b - a;
    const double len = norm(e);
    if (len == 0.0) continue;
    if ((e.x * (p.y - a.y) - e.y * (p.x - a.x)) / len < -tol) return false;
  }
  return true;
}

// The path's footprints bucketed on a grid of `cell` metres.
struct FootprintIndex {
  double cell;
  std::vector<std::array<Vec2, 4>> quads;
  std::unordered_map<long long, std::vector<std::size_t>> buckets;
  static long long key(long long i, long long j) { return i * 4000037LL + j; }
  FootprintIndex(const Waypoints& w, double sw) : cell(sw) {
    auto add = [&](Vec2 a, Vec2 b) {
      quads.push_back(leg_footprint(a, b, sw / 2.0));
      const auto& q = quads.back();
      double x0 = q[0].x, x1 = x0, y0 = q[0].y, y1 = y0;
      for (const Vec2& p : q) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
      for (long long i = static_cast<long long>(std::floor(x0 / cell)); i <= static_cast<long long>(std::floor(x1 / cell)); ++i)
        for (long long j = static_cast<long long>(std::floor(y0 / cell)); j <= static_cast<long long>(std::floor(y1 / cell)); ++j)
          buckets[key(i, j)].push_back(quads.size() - 1);
    };
    if (w.size() == 1) add(xy(w[0]), xy(w[0]));
    for (std::size_t k = 1; k < w.size(); ++k) add(xy(w[k - 1]), xy(w[k]));
  }
  bool seen(Vec2 p, double tol) const {
    const auto it = buckets.find(key(static_cast<long long>(std::floor(p.x / cell)), static_cast<long long>(std::floor(p.y / cell))));
    if (it == buckets.end()) return false;
    for (std::size_t q : it->second)
      if (in_quad(quads[q], p, tol)) return true;
    return false;
  }
};

}  // namespace detail_checks

// The longest stretch of the searchable area's boundary (outer rings, holes,
// the inflated zones where they bound it) outside every footprint, sampled
// every sweep / 20.
inline double longest_unseen_boundary(const SearchArea& area, const Waypoints& w, double sw) {
  const detail_checks::FootprintIndex index(w, sw);
  const double step = sw / 20.0, tol = 1e-6 * sw;
  double worst = 0.0;
  auto ring = [&](const Ring& r) {
    std::vector<char> seen;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 a = r[i], b = r[(i + 1) % r.size()];
      const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / step)));
      for (int k = 0; k < n; ++k) seen.push_back(index.seen(a + (static_cast<double>(k) / n) * (b - a), tol));
    }
    // The longest run of unseen samples, wrapping round; lengths measured
    // as sample counts times the step (an upper bound on each edge's).
    const std::size_t m = seen.size();
    std::size_t run = 0, best = 0;
    for (std::size_t k = 0; k < 2 * m; ++k) {
      run = seen[k % m] ? 0 : run + 1;
      best = std::max(best, std::min(run, m));
    }
    worst = std::max(worst, static_cast<double>(best) * step);
  };
  for (const Region& part : area.searchable) {
    ring(part.outer());
    for (const Ring& h : part.holes()) ring(h);
  }
  return worst;
}

// The length of the path's transits: segments whose footprint sees less than
// a quarter of its own area of searchable ground not seen before, or lies
// less than half over searchable ground (a pass through a passage narrower
// than half a sweep, over a hole, beside a zone, outside the area); flown in
// order, on a raster of sweep / 8 cells.
inline double transit_length(const SearchArea& area, const Waypoints& w, double sw) {
  Box2 box = area.searchable.front().bounds();
  for (const Region& p : area.searchable) {
    const Box2 b = p.bounds();
    box.min.x = std::min(box.min.x, b.min.x), box.min.y = std::min(box.min.y, b.min.y);
    box.max.x = std::max(box.max.x, b.max.x), box.max.y = std::max(box.max.y, b.max.y);
  }
  const double c = sw / 8.0;
  const long nx = static_cast<long>(std::ceil(box.width() / c)) + 1, ny = static_cast<long>(std::ceil(box.height() / c)) + 1;
  // 0 outside, 1 searchable unseen, 2 seen.
  std::vector<char> cells(static_cast<std::size_t>(nx * ny), 0);
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i)
      if (parts_contain(area.searchable, {box.min.x + (i + 0.5) * c, box.min.y + (j + 0.5) * c}, 0.0))
        cells[static_cast<std::size_t>(j * nx + i)] = 1;
  double transit = 0.0;
  for (std::size_t k = 1; k < w.size(); ++k) {
    const Vec2 a = xy(w[k - 1]), b = xy(w[k]);
    const double len = norm(b - a);
    const auto q = leg_footprint(a, b, sw / 2.0);
    double x0 = q[0].x, x1 = x0, y0 = q[0].y, y1 = y0;
    for (const Vec2& p : q) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    long fresh = 0, over = 0, total = 0;
    const long i0 = std::max(0L, static_cast<long>(std::floor((x0 - box.min.x) / c)));
    const long i1 = std::min(nx - 1, static_cast<long>(std::floor((x1 - box.min.x) / c)));
    const long j0 = std::max(0L, static_cast<long>(std::floor((y0 - box.min.y) / c)));
    const long j1 = std::min(ny - 1, static_cast<long>(std::floor((y1 - box.min.y) / c)));
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        char& cell = cells[static_cast<std::size_t>(j * nx + i)];
        if (!detail_checks::in_quad(q, {box.min.x + (i + 0.5) * c, box.min.y + (j + 0.5) * c}, 0.0)) continue;
        ++total;
        if (cell != 0) ++over;
        if (cell == 1) {
          cell = 2;
          ++fresh;
        }
      }
    // Cells beyond the raster (outside the area's box) count in the total.
    total = std::max(total, static_cast<long>(len * sw / (c * c)));
    if (static_cast<double>(fresh) * c * c < 0.25 * len * sw || 2 * over < total) transit += len;
  }
  return transit;
}

}  // namespace sarbench::test
