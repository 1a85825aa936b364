#include "core/region/search_area.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <stdexcept>

namespace sarbench {

namespace {

namespace bg = boost::geometry;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;
using BgMulti = bg::model::multi_polygon<BgPolygon>;
using BgRing = bg::model::ring<BgPoint>;

BgRing to_bg_ring(const Ring& r) {
  BgRing out;
  for (const Vec2& p : r) out.emplace_back(p.x, p.y);
  bg::correct(out);
  return out;
}

BgPolygon to_bg(const Ring& outer, const std::vector<Ring>& holes) {
  BgPolygon poly;
  for (const Vec2& p : outer) poly.outer().emplace_back(p.x, p.y);
  for (const Ring& h : holes) {
    poly.inners().emplace_back();
    for (const Vec2& p : h) poly.inners().back().emplace_back(p.x, p.y);
  }
  bg::correct(poly);
  return poly;
}

Ring from_bg(const BgRing& r) {
  Ring out;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) out.push_back({bg::get<0>(r[i]), bg::get<1>(r[i])});  // drop the closing point
  return out;
}

}  // namespace

SearchArea SearchArea::plain(Region region) {
  SearchArea a;
  a.region = region;
  a.searchable = {std::move(region)};
  a.searchable_area_m2 = a.searchable.front().area();
  return a;
}

Ring inflate_ring(const Ring& ring, double distance) {
  if (distance == 0.0) return ring;
  BgPolygon poly;
  for (const Vec2& p : ring) poly.outer().emplace_back(p.x, p.y);
  bg::correct(poly);
  BgMulti grown;
  bg::buffer(poly, grown, bg::strategy::buffer::distance_symmetric<double>(distance),
             bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(4.0),
             bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_square());
  if (grown.empty()) return ring;
  std::size_t best = 0;
  for (std::size_t i = 1; i < grown.size(); ++i)
    if (bg::area(grown[i]) > bg::area(grown[best])) best = i;
  return from_bg(grown[best].outer());
}

SearchArea make_search_area(Region region, std::vector<Ring> no_fly, double margin_m) {
  if (no_fly.empty()) {
    SearchArea a = SearchArea::plain(std::move(region));
    a.no_fly_margin_m = margin_m;
    return a;
  }
  SearchArea a;
  a.region = std::move(region);
  a.no_fly = std::move(no_fly);
  a.no_fly_margin_m = margin_m;
  BgMulti zones;
  for (const Ring& z : a.no_fly) {
    a.keep_out.push_back(inflate_ring(z, margin_m));
    BgMulti next;
    BgPolygon p;
    p.outer() = to_bg_ring(a.keep_out.back());
    bg::union_(zones, p, next);
    zones = std::move(next);
  }
  BgMulti left;
  bg::difference(to_bg(a.region.outer(), a.region.holes()), zones, left);
  for (const BgPolygon& part : left) {
    std::vector<Ring> holes;
    for (const BgRing& h : part.inners()) holes.push_back(from_bg(h));
    const Ring outer = from_bg(part.outer());
    if (outer.size() < 3 || !(bg::area(part) > 0.0)) continue;
    a.searchable.emplace_back(outer, holes);
    a.searchable_area_m2 += a.searchable.back().area();
  }
  if (a.searchable.empty() || !(a.searchable_area_m2 > 0.0))
    throw std::invalid_argument("the no-fly zones leave nothing of the area to search");
  return a;
}

bool segment_enters(const Ring& zone, Vec2 a, Vec2 b) {
  bg::model::linestring<BgPoint> seg{{a.x, a.y}, {b.x, b.y}};
  BgPolygon poly;
  poly.outer() = to_bg_ring(zone);
  if (a == b) return bg::within(BgPoint(a.x, a.y), poly);
  return bg::relate(seg, poly, bg::de9im::mask("T********"));
}

std::vector<Region> offset_inward(const std::vector<Region>& parts, double distance) {
  std::vector<Region> out;
  for (const Region& part : parts) {
    BgMulti shrunk;
    bg::buffer(to_bg(part.outer(), part.holes()), shrunk, bg::strategy::buffer::distance_symmetric<double>(-distance),
               bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(4.0),
               bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_square());
    for (const BgPolygon& p : shrunk) {
      const Ring outer = from_bg(p.outer());
      if (outer.size() < 3 || !(bg::area(p) > 1e-9)) continue;
      std::vector<Ring> holes;
      for (const BgRing& h : p.inners())
        if (h.size() >= 4) holes.push_back(from_bg(h));
      out.emplace_back(outer, holes);
    }
  }
  return out;
}

bool parts_contain(const std::vector<Region>& parts, Vec2 p, double tol) {
  for (const Region& r : parts)
    if (r.contains(p, tol)) return true;
  return false;
}

}  // namespace sarbench
