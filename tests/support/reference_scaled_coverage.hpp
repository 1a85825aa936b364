#pragma once
// The scaled coverage computed as one interval sweep over every piece
// (core/coverage/terrain_coverage.cpp before it swept by bands), kept as
// the reference the banded sweep is checked against
// (terrain/test_scaled_coverage_bands.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

#include "core/coverage/terrain_coverage.hpp"

namespace sarbench::test {

namespace reference_detail {



struct Quad {
  std::array<Vec2, 4> p;  // convex, in the sweep frame
  std::uint32_t group;    // its segment: one sweep
  double x0, x1, y0, y1;
};

inline Quad make_quad(const std::array<Vec2, 4>& p, std::uint32_t group) {
  Quad q{p, group, p[0].x, p[0].x, p[0].y, p[0].y};
  for (const Vec2& v : p) q.x0 = std::min(q.x0, v.x), q.x1 = std::max(q.x1, v.x), q.y0 = std::min(q.y0, v.y), q.y1 = std::max(q.y1, v.y);
  return q;
}

struct Edge {
  Vec2 a, b;
  double x0, x1;
};

// Crossing of two segments strictly inside both: its abscissa into xs.
inline void crossing(Vec2 e0, Vec2 e1, Vec2 g0, Vec2 g1, std::vector<double>& xs) {
  const Vec2 d = e1 - e0, h = g1 - g0;
  double den = d.x * h.y - d.y * h.x;
  if (den == 0.0) return;
  const Vec2 w = g0 - e0;
  double tn = w.x * h.y - w.y * h.x, un = w.x * d.y - w.y * d.x;
  if (den < 0.0) den = -den, tn = -tn, un = -un;
  if (tn > 0.0 && tn < den && un > 0.0 && un < den) xs.push_back(e0.x + (tn / den) * d.x);
}

}  // namespace reference_detail

using namespace reference_detail;

inline CoverageFigures reference_scaled_coverage(const SearchArea& area, const std::vector<const Waypoints*>& paths,
                                        const std::vector<const SensorScale*>& scales, double sweep_width) {
  CoverageFigures f;
  f.area_m2 = area.searchable_area_m2;
  const bool any = std::any_of(paths.begin(), paths.end(), [](const Waypoints* p) { return !p->empty(); });
  if (!any || !(sweep_width > 0.0) || !(f.area_m2 > 0.0)) return f;
  const double half = 0.5 * sweep_width;

  // The frame: the longest leg along x, so that a track's pieces each span
  // a short range of x and a slab meets one piece of each track.
  Vec2 dir{1.0, 0.0};
  double longest = 0.0;
  for (const Waypoints* path : paths)
    for (std::size_t i = 1; i < path->size(); ++i) {
      const Vec2 d = xy((*path)[i]) - xy((*path)[i - 1]);
      if (dot(d, d) > longest) longest = dot(d, d), dir = d;
    }
  if (longest > 0.0) dir = (1.0 / std::sqrt(longest)) * dir;
  const Vec2 ey{-dir.y, dir.x};
  auto to_frame = [&](Vec2 p) { return Vec2{dot(p, dir), dot(p, ey)}; };

  std::vector<Quad> quads;
  std::uint32_t group = 0;
  auto square = [&](Vec2 c, Vec2 d, Vec2 n, double h) {
    quads.push_back(make_quad({to_frame(c - h * d - h * n), to_frame(c + h * d - h * n), to_frame(c + h * d + h * n),
                               to_frame(c - h * d + h * n)},
                              group));
  };
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const Waypoints& path = *paths[k];
    const SensorScale& sc = *scales[k];
    if (path.empty()) continue;
    bool moved = false;
    for (std::size_t i = 1; i < path.size(); ++i) {
      const Vec2 a = xy(path[i - 1]), b = xy(path[i]);
      if (a == b) continue;
      moved = true;
      const double len = norm(b - a);
      const Vec2 d = (1.0 / len) * (b - a), n{-d.y, d.x};
      const std::size_t lo = sc.first[i - 1], hi = sc.first[i];
      for (std::size_t j = lo + 1; j < hi; ++j) {
        const double h0 = half * sc.k[j - 1], h1 = half * sc.k[j];
        if (!(h0 > 0.0 || h1 > 0.0)) continue;
        const Vec2 p0 = a + sc.t[j - 1] * (b - a), p1 = a + sc.t[j] * (b - a);
        quads.push_back(make_quad({to_frame(p0 - h0 * n), to_frame(p1 - h1 * n), to_frame(p1 + h1 * n), to_frame(p0 + h0 * n)},
                                  group));
      }
      if (sc.k[lo] > 0.0) square(a, d, n, half * sc.k[lo]);
      if (sc.k[hi - 1] > 0.0) square(b, d, n, half * sc.k[hi - 1]);
      ++group;
    }
    if (!moved && sc.at_start > 0.0) square(xy(path[0]), {1.0, 0.0}, {0.0, 1.0}, half * sc.at_start), ++group;
  }
  if (quads.empty()) return f;

  std::vector<Edge> edges;
  for (const Region& r : area.searchable) {
    auto add_ring = [&](const Ring& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 a = to_frame(ring[i]), b = to_frame(ring[(i + 1) % ring.size()]);
        edges.push_back({a, b, std::min(a.x, b.x), std::max(a.x, b.x)});
      }
    };
    add_ring(r.outer());
    for (const Ring& h : r.holes()) add_ring(h);
  }

  // Events: every vertex and every crossing of two sides (footprints and
  // boundary edges whose boxes meet, found by a sweep in x0 order).
  std::vector<double> xs;
  xs.reserve(4 * quads.size() + edges.size());
  for (const Quad& q : quads)
    for (const Vec2& v : q.p) xs.push_back(v.x);
  for (const Edge& e : edges) xs.push_back(e.a.x);
  std::sort(quads.begin(), quads.end(), [](const Quad& a, const Quad& b) { return a.x0 < b.x0; });
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.x0 < b.x0; });
  {
    struct Item {
      double x0, x1, y0, y1;
      std::uint32_t index;
      bool ring;
    };
    std::vector<Item> items;
    items.reserve(quads.size() + edges.size());
    for (std::size_t q = 0, e = 0; q < quads.size() || e < edges.size();) {
      const bool ring = q == quads.size() || (e < edges.size() && edges[e].x0 < quads[q].x0);
      if (ring) {
        const Edge& g = edges[e];
        items.push_back({g.x0, g.x1, std::min(g.a.y, g.b.y), std::max(g.a.y, g.b.y), static_cast<std::uint32_t>(e++), true});
      } else {
        const Quad& g = quads[q];
        items.push_back({g.x0, g.x1, g.y0, g.y1, static_cast<std::uint32_t>(q++), false});
      }
    }
    auto sides = [&](const Item& it, std::array<std::pair<Vec2, Vec2>, 4>& out) -> int {
      if (it.ring) {
        out[0] = {edges[it.index].a, edges[it.index].b};
        return 1;
      }
      const Quad& q = quads[it.index];
      for (int j = 0; j < 4; ++j) out[j] = {q.p[j], q.p[(j + 1) % 4]};
      return 4;
    };
    std::array<std::pair<Vec2, Vec2>, 4> si, sj;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Item& a = items[i];
      const int ni = sides(a, si);
      for (std::size_t j = i + 1; j < items.size() && items[j].x0 <= a.x1; ++j) {
        const Item& b = items[j];
        if (b.y1 < a.y0 || b.y0 > a.y1 || (a.ring && b.ring)) continue;
        const int nj = sides(b, sj);
        for (int p = 0; p < ni; ++p)
          for (int q = 0; q < nj; ++q) crossing(si[p].first, si[p].second, sj[q].first, sj[q].second, xs);
      }
    }
  }
  std::sort(xs.begin(), xs.end());
  {
    const double tol = 1e-9 * std::max({1.0, std::abs(xs.front()), std::abs(xs.back())});
    std::size_t kept = 0;
    for (double x : xs)
      if (kept == 0 || x - xs[kept - 1] > tol) xs[kept++] = x;
    xs.resize(kept);
  }

  // Between consecutive events every interval end is linear in x and they
  // keep their order: the covered lengths are linear and the midpoint rule
  // is exact.
  std::vector<std::size_t> quads_on, edges_on;
  std::size_t next_quad = 0, next_edge = 0;
  std::vector<double> cuts;
  std::vector<std::tuple<std::uint32_t, double, double>> spans;
  std::vector<std::pair<double, int>> events;
  double once = 0.0, twice = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double xa = xs[i], xb = xs[i + 1];
    const double x = 0.5 * (xa + xb);
    while (next_quad < quads.size() && quads[next_quad].x0 < x) quads_on.push_back(next_quad++);
    std::erase_if(quads_on, [&](std::size_t q) { return !(quads[q].x1 > x); });
    while (next_edge < edges.size() && edges[next_edge].x0 < x) edges_on.push_back(next_edge++);
    std::erase_if(edges_on, [&](std::size_t e) { return !(edges[e].x1 > x); });
    if (quads_on.empty()) continue;
    cuts.clear();
    for (std::size_t r : edges_on) {
      const Edge& e = edges[r];
      if ((e.a.x < x) != (e.b.x < x)) cuts.push_back(e.a.y + (x - e.a.x) * (e.b.y - e.a.y) / (e.b.x - e.a.x));
    }
    if (cuts.size() < 2) continue;
    std::sort(cuts.begin(), cuts.end());
    spans.clear();
    for (std::size_t qi : quads_on) {
      const Quad& q = quads[qi];
      double lo = 1e300, hi = -1e300;
      for (int j = 0; j < 4; ++j) {
        const Vec2 a = q.p[j], b = q.p[(j + 1) % 4];
        if ((a.x < x) != (b.x < x)) {
          const double y = a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x);
          lo = std::min(lo, y), hi = std::max(hi, y);
        }
      }
      if (hi > lo) spans.emplace_back(q.group, lo, hi);
    }
    if (spans.empty()) continue;
    // One segment's pieces and end squares are one sweep: merged first.
    std::sort(spans.begin(), spans.end());
    events.clear();
    for (std::size_t s = 0; s < spans.size();) {
      const std::uint32_t g = std::get<0>(spans[s]);
      double lo = std::get<1>(spans[s]), hi = std::get<2>(spans[s]);
      for (++s; s < spans.size() && std::get<0>(spans[s]) == g; ++s) {
        if (std::get<1>(spans[s]) > hi) {
          events.emplace_back(lo, +1), events.emplace_back(hi, -1);
          lo = std::get<1>(spans[s]);
        }
        hi = std::max(hi, std::get<2>(spans[s]));
      }
      events.emplace_back(lo, +1), events.emplace_back(hi, -1);
    }
    std::sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    int feet = 0, inside = 0;
    double len1 = 0.0, len2 = 0.0, y_prev = 0.0;
    bool started = false;
    std::size_t fe = 0, ce = 0;
    while (fe < events.size() || ce < cuts.size()) {
      const bool take_cut = fe == events.size() || (ce < cuts.size() && cuts[ce] < events[fe].first);
      const double y = take_cut ? cuts[ce] : events[fe].first;
      if (started && inside > 0 && feet >= 1) {
        len1 += y - y_prev;
        if (feet >= 2) len2 += y - y_prev;
      }
      if (take_cut) inside += (ce++ % 2 == 0) ? 1 : -1;
      else feet += events[fe++].second;
      y_prev = y, started = true;
    }
    once += len1 * (xb - xa);
    twice += len2 * (xb - xa);
  }
  f.covered_area_m2 = std::min(once, f.area_m2);
  f.coverage_ratio = std::clamp(once / f.area_m2, 0.0, 1.0);
  f.overlap_ratio = std::clamp(twice / f.area_m2, 0.0, 1.0);
  return f;
}

}  // namespace sarbench::test
