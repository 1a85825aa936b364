#include "core/coverage/swept_coverage.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <vector>

namespace sarbench {

namespace {

struct Rect {
  double x0, y0, x1, y1;
};

// Up to this many rectangles the banded pass beats the segment tree.
constexpr std::size_t kBandedMax = 96;

// The footprint of segment a-b as its four corners (counter-clockwise).
std::array<Vec2, 4> footprint(Vec2 a, Vec2 b, double half) {
  Vec2 d = b - a;
  const double len = norm(d);
  d = len > 0.0 ? (1.0 / len) * d : Vec2{1.0, 0.0};
  const Vec2 n{-d.y, d.x};
  const Vec2 p = a - half * d, q = b + half * d;
  return {p - half * n, q - half * n, q + half * n, p + half * n};
}

// Areas covered at least once and at least twice by axis-aligned
// rectangles: a sweep along x over the rectangles' edges with a segment
// tree over the (compressed) y coordinates that keeps, per node, how many
// rectangles cover it whole and the length covered once and twice below
// it. O(n log n) whatever the pattern's shape.
class CoverTree {
 public:
  explicit CoverTree(std::vector<double> ys) : ys_(std::move(ys)), n_(ys_.size() - 1), node_(4 * n_ + 4) {}
  void add(double y0, double y1, int delta) {
    const auto lo = static_cast<std::size_t>(std::lower_bound(ys_.begin(), ys_.end(), y0) - ys_.begin());
    const auto hi = static_cast<std::size_t>(std::lower_bound(ys_.begin(), ys_.end(), y1) - ys_.begin());
    if (lo < hi) update(1, 0, n_, lo, hi, delta);
  }
  double once() const { return node_[1].len1; }
  double twice() const { return node_[1].len2; }

 private:
  struct Node {
    int count = 0;
    double len1 = 0.0, len2 = 0.0;
  };
  void update(std::size_t v, std::size_t l, std::size_t r, std::size_t lo, std::size_t hi, int delta) {
    if (hi <= l || r <= lo) return;
    if (lo <= l && r <= hi) {
      node_[v].count += delta;
    } else {
      const std::size_t m = (l + r) / 2;
      update(2 * v, l, m, lo, hi, delta);
      update(2 * v + 1, m, r, lo, hi, delta);
    }
    pull(v, l, r);
  }
  void pull(std::size_t v, std::size_t l, std::size_t r) {
    Node& x = node_[v];
    const double full = ys_[r] - ys_[l];
    const bool leaf = r - l == 1;
    const double below1 = leaf ? 0.0 : node_[2 * v].len1 + node_[2 * v + 1].len1;
    const double below2 = leaf ? 0.0 : node_[2 * v].len2 + node_[2 * v + 1].len2;
    if (x.count >= 2) x.len1 = x.len2 = full;
    else if (x.count == 1) x.len1 = full, x.len2 = below1;
    else x.len1 = below1, x.len2 = below2;
  }
  std::vector<double> ys_;
  std::size_t n_;
  std::vector<Node> node_;
};

// The same two areas for a few rectangles (a pattern over a rectangle has
// tens): bands between consecutive distinct y edges, each crossed by the
// rectangles active in it (started below, not yet ended), kept in x0 order
// by insertion so that a band is one linear merge. A lawnmower has two or
// three rectangles active per band, so this is far cheaper than building
// the segment tree. A point is covered twice when a later-starting interval
// begins before the furthest end seen so far, so both lengths come from the
// same pass.
std::pair<double, double> banded_areas(std::vector<Rect>& rects) {
  // By start, then x0: each band's newcomers arrive already in x0 order.
  std::sort(rects.begin(), rects.end(),
            [](const Rect& a, const Rect& b) { return a.y0 < b.y0 || (a.y0 == b.y0 && a.x0 < b.x0); });
  const std::size_t n = rects.size();
  double ys[2 * kBandedMax];
  std::size_t m = 0;
  for (const Rect& r : rects) ys[m++] = r.y0, ys[m++] = r.y1;
  std::sort(ys, ys + m);
  m = static_cast<std::size_t>(std::unique(ys, ys + m) - ys);
  const Rect* active[kBandedMax];
  const Rect* staged[kBandedMax];
  std::size_t n_active = 0, next = 0;
  double once = 0.0, twice = 0.0;
  for (std::size_t j = 0; j + 1 < m; ++j) {
    const double lo = ys[j], hi = ys[j + 1];
    // Every edge is a band edge: an active rectangle spans the whole band.
    // Drop the ended ones and merge in the newcomers, both lists in x0 order.
    const std::size_t first_new = next;
    while (next < n && rects[next].y0 <= lo) ++next;
    std::size_t merged = 0, a = 0, b = first_new;
    while (a < n_active || b < next) {
      if (a < n_active && active[a]->y1 <= lo) {
        ++a;
      } else if (b < next && (a == n_active || rects[b].x0 < active[a]->x0)) {
        staged[merged++] = &rects[b++];
      } else {
        staged[merged++] = active[a++];
      }
    }
    std::copy(staged, staged + merged, active);
    n_active = merged;
    double end1 = -1e300, run1_start = 0.0, len1 = 0.0;  // the union, merged in x0 order
    double end2 = -1e300, run2_start = 0.0, len2 = 0.0;  // the twice-covered part, the same way
    for (std::size_t k = 0; k < n_active; ++k) {
      const double s = active[k]->x0, e = active[k]->x1;
      const double te = std::min(e, end1);  // covered by this one and an earlier one
      if (te > s) {
        if (s > end2) {
          if (end2 > run2_start) len2 += end2 - run2_start;
          run2_start = s, end2 = te;
        } else if (te > end2) {
          end2 = te;
        }
      }
      if (s > end1) {
        if (end1 > run1_start) len1 += end1 - run1_start;
        run1_start = s, end1 = e;
      } else if (e > end1) {
        end1 = e;
      }
    }
    if (end1 > run1_start) len1 += end1 - run1_start;
    if (end2 > run2_start) len2 += end2 - run2_start;
    once += len1 * (hi - lo);
    twice += len2 * (hi - lo);
  }
  return {once, twice};
}

std::pair<double, double> union_and_overlap_area(std::vector<Rect>& rects) {
  if (rects.empty()) return {0.0, 0.0};
  if (rects.size() <= kBandedMax) return banded_areas(rects);
  std::vector<double> ys;
  ys.reserve(rects.size() * 2);
  struct Event {
    double x;
    int delta;
    double y0, y1;
  };
  std::vector<Event> events;
  events.reserve(rects.size() * 2);
  for (const Rect& r : rects) {
    ys.push_back(r.y0);
    ys.push_back(r.y1);
    events.push_back({r.x0, +1, r.y0, r.y1});
    events.push_back({r.x1, -1, r.y0, r.y1});
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  if (ys.size() < 2) return {0.0, 0.0};
  std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.x < b.x; });
  CoverTree tree(std::move(ys));
  double once = 0.0, twice = 0.0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (i > 0) {
      const double dx = events[i].x - events[i - 1].x;
      once += tree.once() * dx;
      twice += tree.twice() * dx;
    }
    tree.add(events[i].y0, events[i].y1, events[i].delta);
  }
  return {once, twice};
}

// Areas covered at least once and at least twice by convex footprints,
// inside the rings (even-odd). Between consecutive event abscissae (every
// vertex and every crossing of two edges) each footprint and ring meets a
// vertical line in intervals whose ends move linearly and keep their order,
// so the covered length is linear in x there and the midpoint rule
// integrates it exactly. Only intervals are compared: nothing depends on
// the topology that makes polygon unions fragile with nearly coincident
// edges (neighbouring tracks share their long sides).
std::pair<double, double> slab_areas(const std::vector<std::array<Vec2, 4>>& feet, const std::vector<const Ring*>& rings) {
  struct Edge {
    Vec2 a, b;
    double x0, x1;
  };
  std::vector<Edge> edges;
  std::vector<double> xs;
  auto add_edge = [&](Vec2 a, Vec2 b) {
    edges.push_back({a, b, std::min(a.x, b.x), std::max(a.x, b.x)});
    xs.push_back(a.x);
  };
  for (const auto& f : feet)
    for (int i = 0; i < 4; ++i) add_edge(f[i], f[(i + 1) % 4]);
  for (const Ring* r : rings)
    for (std::size_t i = 0; i < r->size(); ++i) add_edge((*r)[i], (*r)[(i + 1) % r->size()]);
  // Edge crossings, found by a sweep over the edges sorted by their left end.
  std::vector<std::size_t> order(edges.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return edges[i].x0 < edges[j].x0; });
  for (std::size_t oi = 0; oi < order.size(); ++oi) {
    const Edge& e = edges[order[oi]];
    for (std::size_t oj = oi + 1; oj < order.size() && edges[order[oj]].x0 <= e.x1; ++oj) {
      const Edge& g = edges[order[oj]];
      const Vec2 d = e.b - e.a, h = g.b - g.a;
      const double den = d.x * h.y - d.y * h.x;
      if (den == 0.0) continue;
      const Vec2 w = g.a - e.a;
      const double t = (w.x * h.y - w.y * h.x) / den, u = (w.x * d.y - w.y * d.x) / den;
      if (t > 0.0 && t < 1.0 && u > 0.0 && u < 1.0) xs.push_back(e.a.x + t * d.x);
    }
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  // Footprints by their x extent, for the slabs.
  std::vector<std::pair<double, double>> fx;
  for (const auto& f : feet) {
    double lo = f[0].x, hi = f[0].x;
    for (const Vec2& p : f) lo = std::min(lo, p.x), hi = std::max(hi, p.x);
    fx.emplace_back(lo, hi);
  }
  std::vector<double> cuts;
  std::vector<std::pair<double, int>> events;
  double once = 0.0, twice = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double xa = xs[i], xb = xs[i + 1];
    if (!(xb - xa > 0.0)) continue;
    const double x = 0.5 * (xa + xb);
    // Where the searchable rings are at x (even-odd pairs).
    cuts.clear();
    for (const Ring* r : rings)
      for (std::size_t k = 0; k < r->size(); ++k) {
        const Vec2 a = (*r)[k], b = (*r)[(k + 1) % r->size()];
        if ((a.x < x) != (b.x < x)) cuts.push_back(a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x));
      }
    if (cuts.size() < 2) continue;
    std::sort(cuts.begin(), cuts.end());
    // Footprint intervals at x: +1 at the bottom, -1 at the top; the
    // region's inside as a second count.
    events.clear();
    for (std::size_t k = 0; k < feet.size(); ++k) {
      if (!(fx[k].first < x && x < fx[k].second)) continue;
      double lo = 1e300, hi = -1e300;
      const auto& f = feet[k];
      for (int j = 0; j < 4; ++j) {
        const Vec2 a = f[j], b = f[(j + 1) % 4];
        if ((a.x < x) != (b.x < x)) {
          const double y = a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x);
          lo = std::min(lo, y), hi = std::max(hi, y);
        }
      }
      if (hi > lo) {
        events.emplace_back(lo, +1);
        events.emplace_back(hi, -1);
      }
    }
    if (events.empty()) continue;
    for (std::size_t k = 0; k + 1 < cuts.size(); k += 2) {
      events.emplace_back(cuts[k], +1000);  // entering the searchable area
      events.emplace_back(cuts[k + 1], -1000);
    }
    std::sort(events.begin(), events.end());
    int depth = 0;
    double len1 = 0.0, len2 = 0.0;
    for (std::size_t k = 0; k + 1 < events.size(); ++k) {
      depth += events[k].second;
      const double dy = events[k + 1].first - events[k].first;
      const int feet_here = depth % 1000, inside = depth / 1000;
      if (inside > 0 && feet_here >= 1) len1 += dy;
      if (inside > 0 && feet_here >= 2) len2 += dy;
    }
    once += len1 * (xb - xa);
    twice += len2 * (xb - xa);
  }
  return {once, twice};
}

}  // namespace

CoverageFigures coverage_figures(const SearchArea& area, const Waypoints& path, double sw) {
  CoverageFigures f;
  f.area_m2 = area.searchable_area_m2;
  if (path.empty() || !(sw > 0.0) || !(f.area_m2 > 0.0)) return f;
  const double half = sw / 2.0;
  double once = 0.0, twice = 0.0;
  // Axis-aligned footprints clipped to a rectangle (every pattern over an
  // axis-aligned rectangle): a union of rectangles, far cheaper than the
  // general integration. Built straight from the path, stopping at the
  // first oblique leg.
  bool done = false;
  if (area.searchable.size() == 1 && area.searchable.front().as_rectangle()) {
    const Rectangle& box = *area.searchable.front().as_rectangle();
    std::vector<Rect> rects;
    rects.reserve(path.size());
    bool axis_parallel = true, moved = false;
    auto add = [&](Vec2 a, Vec2 b) {
      const Rect r{std::max(std::min(a.x, b.x) - half, 0.0), std::max(std::min(a.y, b.y) - half, 0.0),
                   std::min(std::max(a.x, b.x) + half, box.length_m), std::min(std::max(a.y, b.y) + half, box.breadth_m)};
      if (r.x1 > r.x0 && r.y1 > r.y0) rects.push_back(r);
    };
    for (std::size_t i = 1; i < path.size() && axis_parallel; ++i) {
      const Vec2 a = xy(path[i - 1]), b = xy(path[i]);
      if (a == b) continue;
      moved = true;
      if (a.x != b.x && a.y != b.y) axis_parallel = false;
      else add(a, b);
    }
    if (axis_parallel) {
      if (!moved) add(xy(path[0]), xy(path[0]));
      std::tie(once, twice) = union_and_overlap_area(rects);
      done = true;
    }
  }
  if (!done) {
    std::vector<std::array<Vec2, 4>> feet;
    feet.reserve(path.size());
    for (std::size_t i = 1; i < path.size(); ++i)
      if (!(xy(path[i - 1]) == xy(path[i]))) feet.push_back(footprint(xy(path[i - 1]), xy(path[i]), half));
    if (feet.empty()) feet.push_back(footprint(xy(path[0]), xy(path[0]), half));
    std::vector<const Ring*> rings;
    for (const Region& r : area.searchable) {
      rings.push_back(&r.outer());
      for (const Ring& h : r.holes()) rings.push_back(&h);
    }
    std::tie(once, twice) = slab_areas(feet, rings);
  }
  f.covered_area_m2 = std::min(once, f.area_m2);
  f.coverage_ratio = std::clamp(once / f.area_m2, 0.0, 1.0);
  f.overlap_ratio = std::clamp(twice / f.area_m2, 0.0, 1.0);
  return f;
}

double coverage_ratio(const Region& region, const Waypoints& path, double sw) {
  return coverage_figures(SearchArea::plain(region), path, sw).coverage_ratio;
}

}  // namespace sarbench
