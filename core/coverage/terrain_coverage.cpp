#include "core/coverage/terrain_coverage.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>

namespace sarbench {

namespace {

struct Quad {
  std::array<Vec2, 4> p;  // convex, in the sweep frame
  std::uint32_t group;    // its segment: one sweep
  bool piece;             // a piece (not an end square): its group's pieces only touch
  double x0, x1, y0, y1;
};

Quad make_quad(const std::array<Vec2, 4>& p, std::uint32_t group, bool piece) {
  Quad q{p, group, piece, p[0].x, p[0].x, p[0].y, p[0].y};
  for (const Vec2& v : p) q.x0 = std::min(q.x0, v.x), q.x1 = std::max(q.x1, v.x), q.y0 = std::min(q.y0, v.y), q.y1 = std::max(q.y1, v.y);
  return q;
}

struct Edge {
  Vec2 a, b;
  double x0, x1, y0, y1;
};

// Crossing of two segments strictly inside both, at a height in [ylo, yhi]:
// its abscissa into xs. A side less than `tol` wide in x adds none: its
// crossings are within tol of its ends' abscissae, events already (and
// events closer than tol are one).
void crossing(Vec2 e0, Vec2 e1, Vec2 g0, Vec2 g1, double ylo, double yhi, double tol, std::vector<double>& xs) {
  if (!(std::abs(e1.x - e0.x) > tol && std::abs(g1.x - g0.x) > tol)) return;
  const Vec2 d = e1 - e0, h = g1 - g0;
  double den = d.x * h.y - d.y * h.x;
  if (den == 0.0) return;
  const Vec2 w = g0 - e0;
  double tn = w.x * h.y - w.y * h.x, un = w.x * d.y - w.y * d.x;
  if (den < 0.0) den = -den, tn = -tn, un = -un;
  if (!(tn > 0.0 && tn < den && un > 0.0 && un < den)) return;
  const double s = tn / den, y = e0.y + s * d.y;
  if (y >= ylo && y <= yhi) xs.push_back(e0.x + s * d.x);
}

// Where segment a-b crosses the line at height y strictly between its ends
// (none for a side less than `tol` wide, as above).
void crossing_line(Vec2 a, Vec2 b, double y, double tol, std::vector<double>& xs) {
  if (!(std::abs(b.x - a.x) > tol)) return;
  if ((a.y < y && b.y > y) || (a.y > y && b.y < y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
}

struct Sums {
  double once = 0.0, twice = 0.0;
};

// The working space of one band's sweep, reused from band to band.
struct Scratch {
  std::vector<double> xs, cuts;
  std::vector<std::size_t> quads_on, edges_on;
  std::vector<std::tuple<std::uint32_t, double, double>> spans;
  std::vector<std::pair<double, int>> events;
  std::vector<std::uint32_t> band_edges;
};

// The area once and twice swept within the band ylo <= y <= yhi: an
// interval sweep in x over the band's quads (`in`, indices into `quads`
// in x0 order) and the area's edges that reach below its top (the ones
// above do not change which side of the boundary a point of the band is
// on). Every length is clamped to the band, so the bands' sums add up to
// the whole; crossings with the band's two lines are events too.
void sweep_band(const std::vector<Quad>& quads, const std::vector<std::uint32_t>& in, const std::vector<Edge>& edges,
                double ylo, double yhi, double tol, Scratch& s, Sums& out) {
  if (in.empty()) return;
  s.band_edges.clear();
  for (std::uint32_t e = 0; e < edges.size(); ++e)
    if (edges[e].y0 <= yhi) s.band_edges.push_back(e);
  if (s.band_edges.empty()) return;

  // Events: every vertex, every crossing of two sides within the band and
  // of a side with the band's lines.
  std::vector<double>& xs = s.xs;
  xs.clear();
  for (std::uint32_t qi : in) {
    const Quad& q = quads[qi];
    for (int j = 0; j < 4; ++j) {
      const Vec2 a = q.p[j], b = q.p[(j + 1) % 4];
      xs.push_back(a.x);
      crossing_line(a, b, ylo, tol, xs), crossing_line(a, b, yhi, tol, xs);
    }
  }
  for (std::uint32_t e : s.band_edges) {
    const Edge& g = edges[e];
    xs.push_back(g.a.x);
    crossing_line(g.a, g.b, ylo, tol, xs), crossing_line(g.a, g.b, yhi, tol, xs);
  }
  // Pairs whose boxes meet the band and each other, by a sweep in x0 order
  // (`in` and band_edges both are).
  {
    auto box = [&](bool ring, std::uint32_t i) {
      if (ring) return std::array<double, 4>{edges[i].x0, edges[i].x1, edges[i].y0, edges[i].y1};
      const Quad& q = quads[i];
      return std::array<double, 4>{q.x0, q.x1, q.y0, q.y1};
    };
    struct Item {
      double x0, x1, y0, y1;
      std::uint32_t index;
      bool ring;
    };
    std::vector<Item> items;
    items.reserve(in.size() + s.band_edges.size());
    for (std::size_t q = 0, e = 0; q < in.size() || e < s.band_edges.size();) {
      const bool ring = q == in.size() || (e < s.band_edges.size() && edges[s.band_edges[e]].x0 < quads[in[q]].x0);
      const std::uint32_t i = ring ? s.band_edges[e++] : in[q++];
      const auto b = box(ring, i);
      if (b[3] < ylo || b[2] > yhi) continue;
      items.push_back({b[0], b[1], std::max(b[2], ylo), std::min(b[3], yhi), i, ring});
    }
    auto sides = [&](const Item& it, std::array<std::pair<Vec2, Vec2>, 4>& o) -> int {
      if (it.ring) {
        o[0] = {edges[it.index].a, edges[it.index].b};
        return 1;
      }
      const Quad& q = quads[it.index];
      for (int j = 0; j < 4; ++j) o[j] = {q.p[j], q.p[(j + 1) % 4]};
      return 4;
    };
    std::array<std::pair<Vec2, Vec2>, 4> si, sj;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Item& a = items[i];
      const int ni = sides(a, si);
      for (std::size_t j = i + 1; j < items.size() && items[j].x0 <= a.x1; ++j) {
        const Item& b = items[j];
        if (b.y1 < a.y0 || b.y0 > a.y1 || (a.ring && b.ring)) continue;
        // Two pieces of one segment follow each other along it: they share
        // a side at most, their sides never cross.
        if (!a.ring && !b.ring && quads[a.index].piece && quads[b.index].piece &&
            quads[a.index].group == quads[b.index].group)
          continue;
        const int nj = sides(b, sj);
        for (int p = 0; p < ni; ++p)
          for (int q = 0; q < nj; ++q) crossing(si[p].first, si[p].second, sj[q].first, sj[q].second, ylo, yhi, tol, xs);
      }
    }
  }
  std::sort(xs.begin(), xs.end());
  {
    std::size_t kept = 0;
    for (double x : xs)
      if (kept == 0 || x - xs[kept - 1] > tol) xs[kept++] = x;
    xs.resize(kept);
  }

  // Between consecutive events every interval end is linear in x and they
  // keep their order: the covered lengths are linear and the midpoint rule
  // is exact.
  s.quads_on.clear(), s.edges_on.clear();
  std::size_t next_quad = 0, next_edge = 0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double xa = xs[i], xb = xs[i + 1];
    const double x = 0.5 * (xa + xb);
    while (next_quad < in.size() && quads[in[next_quad]].x0 < x) s.quads_on.push_back(in[next_quad++]);
    std::erase_if(s.quads_on, [&](std::size_t q) { return !(quads[q].x1 > x); });
    while (next_edge < s.band_edges.size() && edges[s.band_edges[next_edge]].x0 < x) s.edges_on.push_back(s.band_edges[next_edge++]);
    std::erase_if(s.edges_on, [&](std::size_t e) { return !(edges[e].x1 > x); });
    if (s.quads_on.empty()) continue;
    s.cuts.clear();
    for (std::size_t r : s.edges_on) {
      const Edge& e = edges[r];
      if ((e.a.x < x) != (e.b.x < x)) s.cuts.push_back(e.a.y + (x - e.a.x) * (e.b.y - e.a.y) / (e.b.x - e.a.x));
    }
    if (s.cuts.empty()) continue;
    std::sort(s.cuts.begin(), s.cuts.end());
    s.spans.clear();
    for (std::size_t qi : s.quads_on) {
      const Quad& q = quads[qi];
      double lo = 1e300, hi = -1e300;
      for (int j = 0; j < 4; ++j) {
        const Vec2 a = q.p[j], b = q.p[(j + 1) % 4];
        if ((a.x < x) != (b.x < x)) {
          const double y = a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x);
          lo = std::min(lo, y), hi = std::max(hi, y);
        }
      }
      lo = std::max(lo, ylo), hi = std::min(hi, yhi);
      if (hi > lo) s.spans.emplace_back(q.group, lo, hi);
    }
    if (s.spans.empty()) continue;
    // One segment's pieces and end squares are one sweep: merged first.
    std::sort(s.spans.begin(), s.spans.end());
    s.events.clear();
    for (std::size_t k = 0; k < s.spans.size();) {
      const std::uint32_t g = std::get<0>(s.spans[k]);
      double lo = std::get<1>(s.spans[k]), hi = std::get<2>(s.spans[k]);
      for (++k; k < s.spans.size() && std::get<0>(s.spans[k]) == g; ++k) {
        if (std::get<1>(s.spans[k]) > hi) {
          s.events.emplace_back(lo, +1), s.events.emplace_back(hi, -1);
          lo = std::get<1>(s.spans[k]);
        }
        hi = std::max(hi, std::get<2>(s.spans[k]));
      }
      s.events.emplace_back(lo, +1), s.events.emplace_back(hi, -1);
    }
    std::sort(s.events.begin(), s.events.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    int feet = 0, inside = 0;
    double len1 = 0.0, len2 = 0.0, y_prev = 0.0;
    bool started = false;
    std::size_t fe = 0, ce = 0;
    while (fe < s.events.size() || ce < s.cuts.size()) {
      const bool take_cut = fe == s.events.size() || (ce < s.cuts.size() && s.cuts[ce] < s.events[fe].first);
      const double y = std::clamp(take_cut ? s.cuts[ce] : s.events[fe].first, ylo, yhi);
      if (started && inside > 0 && feet >= 1) {
        len1 += y - y_prev;
        if (feet >= 2) len2 += y - y_prev;
      }
      if (take_cut) inside += (ce++ % 2 == 0) ? 1 : -1;
      else feet += s.events[fe++].second;
      y_prev = y, started = true;
    }
    out.once += len1 * (xb - xa);
    out.twice += len2 * (xb - xa);
  }
}

}  // namespace

CoverageFigures scaled_coverage_figures(const SearchArea& area, const std::vector<const Waypoints*>& paths,
                                        const std::vector<const SensorScale*>& scales, double sweep_width) {
  return scaled_coverage_figures(area, paths, scales, sweep_width, 0);
}

CoverageFigures scaled_coverage_figures(const SearchArea& area, const std::vector<const Waypoints*>& paths,
                                        const std::vector<const SensorScale*>& scales, double sweep_width,
                                        std::size_t bands) {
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
  {
    std::size_t n = 0;
    for (const SensorScale* sc : scales) n += sc->t.size() + 2 * sc->segments() + 1;
    quads.reserve(n);
  }
  std::uint32_t group = 0;
  auto square = [&](Vec2 c, Vec2 d, Vec2 n, double h) {
    quads.push_back(make_quad({to_frame(c - h * d - h * n), to_frame(c + h * d - h * n), to_frame(c + h * d + h * n),
                               to_frame(c - h * d + h * n)},
                              group, false));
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
                                  group, true));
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
        edges.push_back({a, b, std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)});
      }
    };
    add_ring(r.outer());
    for (const Ring& h : r.holes()) add_ring(h);
  }
  if (edges.empty()) return f;
  std::sort(quads.begin(), quads.end(), [](const Quad& a, const Quad& b) { return a.x0 < b.x0; });
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.x0 < b.x0; });

  // Events closer than this are one (rounding, not geometry).
  double x_min = quads.front().x0, x_max = x_min, y_min = quads.front().y0, y_max = quads.front().y1;
  for (const Quad& q : quads)
    x_min = std::min(x_min, q.x0), x_max = std::max(x_max, q.x1), y_min = std::min(y_min, q.y0), y_max = std::max(y_max, q.y1);
  for (const Edge& e : edges) x_min = std::min(x_min, e.x0), x_max = std::max(x_max, e.x1);
  const double tol = 1e-9 * std::max({1.0, std::abs(x_min), std::abs(x_max)});

  // Horizontal bands of the sweep frame, each swept on its own: a slab of
  // a band holds only the few footprints that reach into it, and its
  // events are only theirs. About one typical footprint high (a track and
  // its neighbours).
  if (bands == 0) {
    std::vector<double> heights;
    heights.reserve(quads.size());
    for (const Quad& q : quads) heights.push_back(q.y1 - q.y0);
    std::nth_element(heights.begin(), heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2), heights.end());
    const double typical = heights[heights.size() / 2];
    const double n = typical > 0.0 ? std::ceil((y_max - y_min) / typical) : 1.0;
    bands = static_cast<std::size_t>(std::clamp(n, 1.0, std::max(1.0, static_cast<double>(quads.size() / 4))));
  }
  const double height = (y_max - y_min) / static_cast<double>(bands);
  auto line = [&](std::size_t b) { return b == bands ? y_max : y_min + height * static_cast<double>(b); };
  std::vector<std::vector<std::uint32_t>> in(bands);
  for (std::uint32_t q = 0; q < quads.size(); ++q) {
    // The bands the box meets (a neighbour's too where it ends on a line).
    auto band_of = [&](double y) {
      const double b = height > 0.0 ? std::floor((y - y_min) / height) : 0.0;
      return static_cast<std::size_t>(std::clamp(b, 0.0, static_cast<double>(bands - 1)));
    };
    const std::size_t b0 = band_of(quads[q].y0) - (band_of(quads[q].y0) > 0 ? 1 : 0);
    const std::size_t b1 = std::min(bands - 1, band_of(quads[q].y1) + 1);
    for (std::size_t b = b0; b <= b1; ++b)
      if (quads[q].y1 >= line(b) && quads[q].y0 <= line(b + 1)) in[b].push_back(q);
  }
  Scratch scratch;
  Sums sums;
  for (std::size_t b = 0; b < bands; ++b) sweep_band(quads, in[b], edges, line(b), line(b + 1), tol, scratch, sums);

  f.covered_area_m2 = std::min(sums.once, f.area_m2);
  f.coverage_ratio = std::clamp(sums.once / f.area_m2, 0.0, 1.0);
  f.overlap_ratio = std::clamp(sums.twice / f.area_m2, 0.0, 1.0);
  return f;
}

}  // namespace sarbench
