#include "core/region/search_area.hpp"

// Boost.Geometry 1.74's rescale policy trips GCC 12's -Wmaybe-uninitialized
// inside its own headers (a false positive in the set operations); the
// warning is silenced for them only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#pragma GCC diagnostic pop
#include <algorithm>
#include <cmath>
#include <limits>
#include <iterator>
#include <sstream>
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

// A ring without repeated or collinear vertices. Boost.Geometry's mitred
// buffer intersects the offset lines of consecutive edges and asserts they
// cross; with parallel neighbours (a vertex on a straight edge) it computes
// garbage in a release build, which drops parts of the result.
Ring cleaned_ring(const Ring& ring) {
  Ring r;
  for (const Vec2& p : ring)
    if (r.empty() || norm(p - r.back()) > 1e-9) r.push_back(p);
  while (r.size() > 1 && norm(r.front() - r.back()) <= 1e-9) r.pop_back();
  // Collinear within a relative 1e-9 (the sine of the turn), repeated
  // until none is left.
  for (bool changed = true; changed && r.size() > 3;) {
    changed = false;
    Ring kept;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 a = kept.empty() ? r[(i + r.size() - 1) % r.size()] : kept.back(), b = r[i], c = r[(i + 1) % r.size()];
      const Vec2 u = b - a, v = c - b;
      if (r.size() - (i + 1 - kept.size()) > 3 && std::abs(u.x * v.y - u.y * v.x) <= 1e-9 * norm(u) * norm(v)) {
        changed = true;  // b lies on the line a-c: dropped
        continue;
      }
      kept.push_back(b);
    }
    r = std::move(kept);
  }
  return r;
}

BgPolygon clean_polygon(const Ring& ring) {
  BgPolygon poly;
  for (const Vec2& p : cleaned_ring(ring)) poly.outer().emplace_back(p.x, p.y);
  bg::correct(poly);
  return poly;
}

// The ring with every edge moved outward (distance > 0) or inward, each
// vertex where its two edges' moved lines meet: the exact mitred offset
// while the distance stays far below the shortest edge.
Ring offset_edges(const Ring& r, double distance) {
  const std::size_t n = r.size();
  const double side = signed_area(r) > 0.0 ? 1.0 : -1.0;  // outward: right of a counter-clockwise edge
  auto normal = [&](std::size_t i) {
    const Vec2 e = r[(i + 1) % n] - r[i];
    const double len = norm(e);
    return Vec2{side * e.y / len, -side * e.x / len};
  };
  Ring out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 n1 = normal((i + n - 1) % n), n2 = normal(i);
    // At `distance` from both moved lines: v + distance (n1 + n2) / (1 + n1.n2).
    const double c = 1.0 + dot(n1, n2);
    out.push_back(c < 1e-6 ? r[i] + distance * n2 : r[i] + (distance / c) * (n1 + n2));
  }
  return out;
}

double shortest_edge(const Ring& r) {
  double s = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < r.size(); ++i) s = std::min(s, norm(r[(i + 1) % r.size()] - r[i]));
  return s;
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
  // Boost.Geometry's buffer (Debian 12's 1.74) returns nothing for some
  // offsets near 1e-7 of the ring's size (a 24 x 1588 m corridor shrunk by
  // 7.9e-5 m), which left the ring as it was: the transit router's "a hair
  // smaller" zones were not, and legs ending on a zone's edge found no way
  // round it. So small offsets are computed edge by edge.
  const Ring clean = cleaned_ring(ring);
  if (clean.size() >= 3 && std::abs(distance) <= 1e-3 * shortest_edge(clean)) return offset_edges(clean, distance);
  const BgPolygon poly = clean_polygon(ring);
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
  std::vector<Region> parts;
  parts.push_back(std::move(region));
  return make_search_area(std::move(parts), std::move(no_fly), margin_m);
}

SearchArea make_search_area(std::vector<Region> parts, std::vector<Ring> no_fly, double margin_m) {
  if (parts.empty()) throw std::invalid_argument("an area needs at least one part");
  SearchArea a;
  a.region = std::move(parts.front());
  a.more_parts.assign(std::make_move_iterator(parts.begin() + 1), std::make_move_iterator(parts.end()));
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
  for (std::size_t k = 0; k < a.part_count(); ++k) {
    const Region& given = a.part(k);
    if (a.no_fly.empty()) {
      a.searchable.push_back(given);
      a.piece_part.push_back(k);
      a.searchable_area_m2 += given.area();
      continue;
    }
    BgMulti left;
    bg::difference(to_bg(given.outer(), given.holes()), zones, left);
    for (const BgPolygon& piece : left) {
      std::vector<Ring> holes;
      for (const BgRing& h : piece.inners()) holes.push_back(from_bg(h));
      const Ring outer = from_bg(piece.outer());
      if (outer.size() < 3 || !(bg::area(piece) > 0.0)) continue;
      a.searchable.emplace_back(outer, holes);
      a.piece_part.push_back(k);
      a.searchable_area_m2 += a.searchable.back().area();
    }
  }
  if (a.more_parts.empty()) a.piece_part.clear();  // every piece in the region
  if (a.searchable.empty() || !(a.searchable_area_m2 > 0.0))
    throw std::invalid_argument("the no-fly zones leave nothing of the area to search");
  return a;
}

std::string parts_problem(const std::vector<Region>& parts) {
  std::vector<BgPolygon> polys;
  for (const Region& r : parts) polys.push_back(to_bg(r.outer(), r.holes()));
  for (std::size_t i = 1; i < polys.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      BgMulti common;
      bg::intersection(polys[i], polys[j], common);
      const double shared = bg::area(common);
      // Shared edges leave at most rounding slivers.
      if (shared > 1e-9 * std::min(parts[i].area(), parts[j].area())) {
        std::ostringstream s;
        s << "part " << i << " overlaps part " << j << " (by " << shared
          << " m^2): parts of a multi-part area must be disjoint (merge them into one polygon, or cut one)";
        return s.str();
      }
    }
  return "";
}

Box2 SearchArea::bounds() const {
  Box2 b = region.bounds();
  for (const Region& r : more_parts) {
    const Box2 o = r.bounds();
    b.min = {std::min(b.min.x, o.min.x), std::min(b.min.y, o.min.y)};
    b.max = {std::max(b.max.x, o.max.x), std::max(b.max.y, o.max.y)};
  }
  return b;
}

Vec2 SearchArea::centroid() const {
  if (more_parts.empty()) return region.centroid();
  Vec2 sum{0.0, 0.0};
  double total = 0.0;
  for (std::size_t k = 0; k < part_count(); ++k) {
    const double w = part(k).area();
    sum = sum + w * part(k).centroid();
    total += w;
  }
  return (1.0 / total) * sum;
}

bool SearchArea::contains(Vec2 p, double tol) const {
  for (std::size_t k = 0; k < part_count(); ++k)
    if (part(k).contains(p, tol)) return true;
  return false;
}

bool segment_enters(const Ring& zone, Vec2 a, Vec2 b) {
  bg::model::linestring<BgPoint> seg{{a.x, a.y}, {b.x, b.y}};
  BgPolygon poly;
  poly.outer() = to_bg_ring(zone);
  if (a == b) return bg::within(BgPoint(a.x, a.y), poly);
  return bg::relate(seg, poly, bg::de9im::mask("T********"));
}

namespace {

BgMulti to_multi(const std::vector<Region>& parts) {
  BgMulti m;
  for (const Region& r : parts) m.push_back(to_bg(r.outer(), r.holes()));
  return m;
}

std::vector<Region> from_multi(const BgMulti& m, double min_area) {
  std::vector<Region> out;
  for (const BgPolygon& p : m) {
    const Ring ring = from_bg(p.outer());
    if (ring.size() < 3 || !(bg::area(p) > min_area)) continue;
    std::vector<Ring> holes;
    for (const BgRing& h : p.inners())
      if (h.size() >= 4 && std::abs(bg::area(h)) > 1e-9) holes.push_back(from_bg(h));
    try {
      out.emplace_back(ring, holes);
    } catch (const std::invalid_argument&) {
      // A sliver with fewer than three distinct vertices: nothing there.
    }
  }
  return out;
}

}  // namespace

namespace {

// A counter-clockwise ring that turns left (or goes straight) at every vertex.
bool is_convex_ccw(const Ring& r) {
  if (r.size() < 3 || !(signed_area(r) > 0.0)) return false;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const Vec2 u = r[i] - r[(i + n - 1) % n], v = r[(i + 1) % n] - r[i];
    if (u.x * v.y - u.y * v.x < -1e-12 * norm(u) * norm(v)) return false;
  }
  return true;
}

// A convex ring's mitred inward offset: the intersection of its edges'
// inner half-planes, each moved inward by `distance`, clipping the ring by
// one after the other (empty once nothing is left).
Ring convex_inward(const Ring& r, double distance) {
  Ring poly = r, next;
  for (std::size_t i = 0, n = r.size(); i < n && poly.size() >= 3; ++i) {
    const Vec2 e = r[(i + 1) % n] - r[i];
    const Vec2 in{-e.y / norm(e), e.x / norm(e)};
    const double c = dot(in, r[i]) + distance;
    next.clear();
    for (std::size_t k = 0, m = poly.size(); k < m; ++k) {
      const Vec2 a = poly[k], b = poly[(k + 1) % m];
      const double fa = dot(in, a) - c, fb = dot(in, b) - c;
      if (fa >= 0.0) next.push_back(a);
      if ((fa >= 0.0) != (fb >= 0.0)) next.push_back(a + (fa / (fa - fb)) * (b - a));
    }
    poly.swap(next);
  }
  Ring out;
  for (const Vec2& p : poly)
    if (out.empty() || norm(p - out.back()) > 1e-9) out.push_back(p);
  while (out.size() > 1 && norm(out.front() - out.back()) <= 1e-9) out.pop_back();
  return out.size() >= 3 && signed_area(out) > 1e-9 ? out : Ring{};
}

// What lies within `distance` of a ring on the area's side, measured square
// to the edges: a quadrilateral on every edge, and where the ring turns away
// from the area (a reflex corner) the mitre between the two, so that the
// offset keeps that corner sharp. `area_left`: the area lies left of the
// ring's direction. Each quadrilateral reaches `slack` past the ring and
// past its edge's ends, so that no two edges of the union coincide with each
// other or with the ring (Boost 1.74's set operations on coinciding edges
// leave slivers, or now and then drop the whole result).
void add_bands(const Ring& r, bool area_left, double distance, double slack, BgMulti& out) {
  const std::size_t n = r.size();
  const double side = area_left ? 1.0 : -1.0;
  auto inward = [&](std::size_t i) {
    const Vec2 e = r[(i + 1) % n] - r[i];
    return (side / norm(e)) * Vec2{-e.y, e.x};
  };
  auto add = [&](std::initializer_list<Vec2> pts) {
    BgPolygon q;
    for (const Vec2& p : pts) q.outer().emplace_back(p.x, p.y);
    q.outer().push_back(q.outer().front());
    bg::correct(q);
    out.push_back(std::move(q));
  };
  // The signed turn at vertex i (> 0 towards the area), as tan(turn / 2).
  auto half_turn_tan = [&](std::size_t i) {
    const Vec2 u = r[i] - r[(i + n - 1) % n], v = r[(i + 1) % n] - r[i];
    return side * (u.x * v.y - u.y * v.x) / (norm(u) * norm(v) + dot(u, v));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = r[i], b = r[(i + 1) % n], nb = inward(i);
    const Vec2 along = (slack / norm(b - a)) * (b - a), out_by = slack * nb;
    // An edge between corners that turn towards the area shortens as it
    // moves in and is gone at depth |e| / (tan(turn_a / 2) + tan(turn_b / 2));
    // its band stops there (deeper, its neighbours' bands reach), or it would
    // cut a slot into the offset.
    const double shrink = half_turn_tan(i) + half_turn_tan((i + 1) % n);
    const double depth = shrink > 0.0 ? std::min(distance, norm(b - a) / shrink) : distance;
    add({a - along - out_by, b + along - out_by, b + along + depth * nb, a - along + depth * nb});
    const Vec2 c = r[(i + 2) % n], nc = inward((i + 1) % n);
    const Vec2 u = b - a, v = c - b;
    if (side * (u.x * v.y - u.y * v.x) >= 0.0) continue;  // turns towards the area: the bands overlap
    const double cos_between = dot(nb, nc);
    if (cos_between > -0.5) {
      add({b, b + distance * nb, b + (distance / (1.0 + cos_between)) * (nb + nc), b + distance * nc});
    } else {  // turning back by more than 120 degrees: the mitre cut square
      const Vec2 ahead = (1.0 / norm(u)) * u, back = (-1.0 / norm(v)) * v;
      add({b, b + distance * nb, b + distance * (nb + ahead), b + distance * (nc + back), b + distance * nc});
    }
  }
}

// The union of many small polygons, pairwise (cheaper than one by one).
BgMulti union_all(BgMulti pieces) {
  std::vector<BgMulti> level;
  for (BgPolygon& p : pieces) level.push_back(BgMulti{std::move(p)});
  while (level.size() > 1) {
    std::vector<BgMulti> up;
    for (std::size_t i = 0; i + 1 < level.size(); i += 2) {
      BgMulti u;
      bg::union_(level[i], level[i + 1], u);
      up.push_back(std::move(u));
    }
    if (level.size() % 2) up.push_back(std::move(level.back()));
    level = std::move(up);
  }
  return level.empty() ? BgMulti{} : std::move(level.front());
}

}  // namespace

std::vector<Region> offset_inward(const std::vector<Region>& parts, double distance) {
  // Boost.Geometry's negative buffer (Debian 12's 1.74) loses vertices and
  // returns wrong shapes once the distance is several times the edges (a
  // 256-gon of radius 1800 m shrunk by 1690 m came back 17 times too
  // large), so the offset is built from polygon differences instead: the
  // part minus what lies within `distance` of its rings. Mitred corners:
  // an inward offset keeps sharp corners sharp (the spiral flies into them).
  std::vector<Region> out;
  for (const Region& part : parts) {
    const Ring outer = cleaned_ring(part.outer());
    if (part.holes().empty() && is_convex_ccw(outer)) {
      if (Ring r = convex_inward(outer, distance); !r.empty()) out.emplace_back(std::move(r));
      continue;
    }
    const Box2 box = part.bounds();
    const double slack = 1e-6 * (box.width() + box.height());
    BgMulti bands;
    add_bands(outer, signed_area(outer) > 0.0, distance, slack, bands);
    for (const Ring& h : part.holes()) {
      const Ring hole = cleaned_ring(h);
      if (hole.size() >= 3) add_bands(hole, signed_area(hole) < 0.0, distance, slack, bands);
    }
    BgMulti rest;
    bg::difference(to_bg(part.outer(), part.holes()), union_all(std::move(bands)), rest);
    for (Region& r : from_multi(rest, 1e-9)) out.push_back(std::move(r));
  }
  return out;
}

namespace {

// The parts grown ring by ring (see offset_inward for why).
BgMulti grow(const std::vector<Region>& parts, double distance) {
  namespace sb = bg::strategy::buffer;
  BgMulti grown;
  for (const Region& part : parts) {
    BgMulti g;
    // Round joins (chords inside the arcs): nothing farther than `distance`.
    bg::buffer(clean_polygon(part.outer()), g, sb::distance_symmetric<double>(distance), sb::side_straight(),
               sb::join_round(32), sb::end_flat(), sb::point_square());
    for (const Ring& h : part.holes()) {
      BgMulti shrunk_hole, rest;
      bg::buffer(clean_polygon(h), shrunk_hole, sb::distance_symmetric<double>(-distance), sb::side_straight(),
                 sb::join_miter(1000.0), sb::end_flat(), sb::point_square());
      bg::difference(g, shrunk_hole, rest);
      g = std::move(rest);
    }
    BgMulti merged;
    bg::union_(grown, g, merged);
    grown = std::move(merged);
  }
  return grown;
}

}  // namespace

std::vector<Region> beyond_reach(const std::vector<Region>& parts, const std::vector<Region>& cores, double distance,
                                 double min_area, const std::vector<Ring>& also_seen) {
  BgMulti rest;
  if (cores.empty()) rest = to_multi(parts);
  else if (distance == 0.0) bg::difference(to_multi(parts), to_multi(cores), rest);
  else bg::difference(to_multi(parts), grow(cores, distance), rest);
  if (!also_seen.empty() && !rest.empty()) {
    BgMulti seen;
    for (const Ring& r : also_seen) {
      seen.emplace_back();
      seen.back().outer() = to_bg_ring(r);
    }
    BgMulti less;
    bg::difference(rest, union_all(std::move(seen)), less);
    rest = std::move(less);
  }
  return from_multi(rest, min_area);
}

std::vector<Region> grown_outside(const std::vector<Region>& parts, double distance, const std::vector<Ring>& keep_out) {
  BgMulti g = grow(parts, distance);
  for (const Ring& z : keep_out) {
    BgMulti rest;
    bg::difference(g, clean_polygon(z), rest);
    g = std::move(rest);
  }
  return from_multi(g, 1e-9);
}

Vec2 default_datum(const SearchArea& area) {
  const Vec2 c = area.centroid();
  bool ok = false;
  for (std::size_t k = 0; k < area.part_count(); ++k) ok = ok || ring_contains(area.part(k).outer(), c);
  for (const Ring& z : area.keep_out) ok = ok && !ring_contains(z, c);
  if (ok) return c;
  const Region* largest = &area.searchable.front();
  for (const Region& r : area.searchable)
    if (r.area() > largest->area()) largest = &r;
  const double y = largest->centroid().y;
  std::vector<double> xs;
  auto cuts = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
      if ((a.y <= y) != (b.y <= y)) xs.push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
  };
  cuts(largest->outer());
  for (const Ring& h : largest->holes()) cuts(h);
  std::sort(xs.begin(), xs.end());
  Vec2 best = largest->outer().front();
  double widest = -1.0;
  for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
    if (xs[i + 1] - xs[i] > widest) widest = xs[i + 1] - xs[i], best = {(xs[i] + xs[i + 1]) / 2.0, y};
  return best;
}

std::vector<Region> clip_parts(const std::vector<Region>& parts, const Ring& clip) {
  BgPolygon window;
  window.outer() = to_bg_ring(clip);
  BgMulti inside;
  bg::intersection(to_multi(parts), window, inside);
  return from_multi(inside, 1e-9);
}

bool parts_contain(const std::vector<Region>& parts, Vec2 p, double tol) {
  for (const Region& r : parts)
    if (r.contains(p, tol)) return true;
  return false;
}

}  // namespace sarbench
