#include "core/coverage/swept_coverage.hpp"

#include <algorithm>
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

// Union area of axis-aligned rectangles: sweep over x slabs, merging the
// y intervals of the rectangles spanning each slab. Exact up to rounding.
double union_area(const std::vector<Rect>& rects) {
  std::vector<double> xs;
  xs.reserve(rects.size() * 2);
  for (const Rect& r : rects) {
    xs.push_back(r.x0);
    xs.push_back(r.x1);
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<std::pair<double, double>> spans;
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    const double xa = xs[i], xb = xs[i + 1];
    spans.clear();
    for (const Rect& r : rects)
      if (r.x0 <= xa && r.x1 >= xb) spans.emplace_back(r.y0, r.y1);
    if (spans.empty()) continue;
    std::sort(spans.begin(), spans.end());
    double covered = 0.0, lo = spans.front().first, hi = spans.front().second;
    for (const auto& [y0, y1] : spans) {
      if (y0 > hi) {
        covered += hi - lo;
        lo = y0;
      }
      hi = std::max(hi, y1);
    }
    covered += hi - lo;
    area += covered * (xb - xa);
  }
  return area;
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

double covered_area(const Region& region, const Waypoints& path, double sw) {
  if (path.empty() || !(sw > 0.0)) return 0.0;
  const double half = sw / 2.0;
  std::vector<std::pair<Vec2, Vec2>> segments;
  if (path.size() == 1) segments.emplace_back(xy(path[0]), xy(path[0]));
  for (std::size_t i = 1; i < path.size(); ++i)
    if (!(xy(path[i - 1]) == xy(path[i]))) segments.emplace_back(xy(path[i - 1]), xy(path[i]));
  if (segments.empty()) segments.emplace_back(xy(path[0]), xy(path[0]));

  const bool axis_parallel = std::all_of(segments.begin(), segments.end(), [](const auto& s) {
    return s.first.x == s.second.x || s.first.y == s.second.y;
  });
  if (region.as_rectangle() && axis_parallel) {
    // Axis-aligned footprints clipped to the rectangle: the union of
    // rectangles is a sweep, far cheaper than general polygon operations.
    const Rectangle& box = *region.as_rectangle();
    std::vector<Rect> rects;
    rects.reserve(segments.size());
    for (const auto& [a, b] : segments) {
      Rect r{std::min(a.x, b.x) - half, std::min(a.y, b.y) - half, std::max(a.x, b.x) + half, std::max(a.y, b.y) + half};
      r = {std::max(r.x0, 0.0), std::max(r.y0, 0.0), std::min(r.x1, box.length_m), std::min(r.y1, box.breadth_m)};
      if (r.x1 > r.x0 && r.y1 > r.y0) rects.push_back(r);
    }
    return union_area(rects);
  }
  std::vector<BgMulti> parts;
  parts.reserve(segments.size());
  for (const auto& [a, b] : segments) {
    const auto c = footprint(a, b, half);
    BgPolygon p = to_polygon({c.begin(), c.end()}, {});
    parts.push_back(BgMulti{p});
  }
  const BgMulti swept = union_of(parts, 0, parts.size());
  BgMulti inside;
  bg::intersection(swept, to_polygon(region.outer(), region.holes()), inside);
  return bg::area(inside);
}

double coverage_ratio(const Region& region, const Waypoints& path, double sw) {
  const double area = region.area();
  if (!(area > 0.0)) return 0.0;
  return std::clamp(covered_area(region, path, sw) / area, 0.0, 1.0);
}

}  // namespace sarbench
