#include "core/coverage/swept_coverage.hpp"

#include <algorithm>
#include <tuple>
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <cmath>
#include <vector>

namespace sarbench {

namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;  // clockwise, closed
using BgMulti = bg::model::multi_polygon<BgPolygon>;

struct Rect {
  double x0, y0, x1, y1;
};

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
// rectangles: a sweep over x slabs, counting the rectangles over each y.
std::pair<double, double> union_and_overlap_area(const std::vector<Rect>& rects) {
  std::vector<double> xs;
  xs.reserve(rects.size() * 2);
  for (const Rect& r : rects) {
    xs.push_back(r.x0);
    xs.push_back(r.x1);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<std::pair<double, int>> events;
  double once = 0.0, twice = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double xa = xs[i], xb = xs[i + 1];
    events.clear();
    for (const Rect& r : rects)
      if (r.x0 <= xa && r.x1 >= xb) {
        events.emplace_back(r.y0, +1);
        events.emplace_back(r.y1, -1);
      }
    if (events.empty()) continue;
    std::sort(events.begin(), events.end());
    double len1 = 0.0, len2 = 0.0;
    int depth = 0;
    for (std::size_t k = 0; k + 1 < events.size(); ++k) {
      depth += events[k].second;
      const double dy = events[k + 1].first - events[k].first;
      if (depth >= 1) len1 += dy;
      if (depth >= 2) len2 += dy;
    }
    once += len1 * (xb - xa);
    twice += len2 * (xb - xa);
  }
  return {once, twice};
}

BgPolygon to_polygon(const Ring& outer, const std::vector<Ring>& holes) {
  // Boost.Geometry's default polygon is clockwise with clockwise-reversed
  // (counter-clockwise) holes; our outer ring is counter-clockwise.
  BgPolygon poly;
  for (auto it = outer.rbegin(); it != outer.rend(); ++it) poly.outer().emplace_back(it->x, it->y);
  for (const Ring& h : holes) {
    poly.inners().emplace_back();
    for (auto it = h.rbegin(); it != h.rend(); ++it) poly.inners().back().emplace_back(it->x, it->y);
  }
  bg::correct(poly);
  return poly;
}

// Union of many polygons by halves: keeps each union small.
BgMulti union_of(std::vector<BgMulti>& parts, std::size_t lo, std::size_t hi) {
  if (hi - lo == 1) return parts[lo];
  const std::size_t mid = lo + (hi - lo) / 2;
  const BgMulti a = union_of(parts, lo, mid), b = union_of(parts, mid, hi);
  BgMulti out;
  bg::union_(a, b, out);
  return out;
}

}  // namespace

CoverageFigures coverage_figures(const SearchArea& area, const Waypoints& path, double sw) {
  CoverageFigures f;
  f.area_m2 = area.searchable_area_m2;
  if (path.empty() || !(sw > 0.0) || !(f.area_m2 > 0.0)) return f;
  const double half = sw / 2.0;
  std::vector<std::pair<Vec2, Vec2>> segments;
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!(xy(path[i - 1]) == xy(path[i]))) segments.emplace_back(xy(path[i - 1]), xy(path[i]));
  if (segments.empty()) segments.emplace_back(xy(path[0]), xy(path[0]));

  const bool axis_parallel = std::all_of(segments.begin(), segments.end(), [](const auto& s) {
    return s.first.x == s.second.x || s.first.y == s.second.y;
  });
  double once = 0.0, twice = 0.0;
  if (area.searchable.size() == 1 && area.searchable.front().as_rectangle() && axis_parallel) {
    // Axis-aligned footprints clipped to the rectangle: the union of
    // rectangles is a sweep, far cheaper than general polygon operations.
    const Rectangle& box = *area.searchable.front().as_rectangle();
    std::vector<Rect> rects;
    rects.reserve(segments.size());
    for (const auto& [a, b] : segments) {
      Rect r{std::min(a.x, b.x) - half, std::min(a.y, b.y) - half, std::max(a.x, b.x) + half, std::max(a.y, b.y) + half};
      r = {std::max(r.x0, 0.0), std::max(r.y0, 0.0), std::min(r.x1, box.length_m), std::min(r.y1, box.breadth_m)};
      if (r.x1 > r.x0 && r.y1 > r.y0) rects.push_back(r);
    }
    std::tie(once, twice) = union_and_overlap_area(rects);
  } else {
    std::vector<BgMulti> parts;
    std::vector<BgPolygon> polys;
    std::vector<bg::model::box<BgPoint>> boxes;
    for (const auto& [a, b] : segments) {
      const auto c = footprint(a, b, half);
      polys.push_back(to_polygon({c.begin(), c.end()}, {}));
      parts.push_back(BgMulti{polys.back()});
      boxes.push_back(bg::return_envelope<bg::model::box<BgPoint>>(polys.back()));
    }
    BgMulti searchable;
    for (const Region& r : area.searchable) searchable.push_back(to_polygon(r.outer(), r.holes()));
    BgMulti inside;
    bg::intersection(union_of(parts, 0, parts.size()), searchable, inside);
    once = bg::area(inside);
    // Swept twice or more: the union of the pairwise overlaps.
    std::vector<BgMulti> overlaps;
    for (std::size_t i = 0; i < polys.size(); ++i)
      for (std::size_t j = i + 1; j < polys.size(); ++j) {
        if (!bg::intersects(boxes[i], boxes[j])) continue;
        BgMulti o;
        bg::intersection(polys[i], polys[j], o);
        if (!o.empty() && bg::area(o) > 0.0) overlaps.push_back(std::move(o));
      }
    if (!overlaps.empty()) {
      BgMulti twice_inside;
      bg::intersection(union_of(overlaps, 0, overlaps.size()), searchable, twice_inside);
      twice = bg::area(twice_inside);
    }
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
