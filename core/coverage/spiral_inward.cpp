// Inward rectangular spiral (Algorithm 4, Appendix B getLongEdgeSpiral /
// getShortEdgeSpiral). The spiral keeps four tracks, one per side of the
// still-uncovered rectangle; each leg flies along one side's track up to the
// next side's track, then that side's coverage moves inward by one sweep
// width. It ends when the uncovered rectangle is empty, which for the thesis
// region reproduces Appendix B exactly (20 / 21 waypoints, 2990 m).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/coverage/canonical_frame.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/route.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/coverage/swaths.hpp"
#include "core/path/transit.hpp"

namespace sarbench {

namespace {

enum Side { kBottom = 0, kRight = 1, kTop = 2, kLeft = 3 };

// `place` maps the rectangle's frame (corner A at the origin, length along
// x) to the area's: the identity for a Region::rectangle.
template <class Place>
Waypoints spiral_inward(const Rectangle& region, double sw, double altitude, bool long_edge_first, Place place) {
  const detail::CanonicalFrame frame(region);
  const double L = frame.long_side;   // canonical x extent
  const double S = frame.short_side;  // canonical y extent
  const double eps = 1e-9 * std::max(1.0, L);

  // Covered extents: [0, lo_x) and (hi_x, L] are covered, likewise in y.
  double lo_x = 0.0, hi_x = L, lo_y = 0.0, hi_y = S;
  // Track for the low / high edge of an uncovered band (lo, hi): half a sweep
  // inside the edge, or the band's centre once it is narrower than a sweep.
  auto next_low = [&](double lo, double hi) { return hi - lo >= sw ? lo + sw / 2.0 : (lo + hi) / 2.0; };
  auto next_high = [&](double lo, double hi) { return hi - lo >= sw ? hi - sw / 2.0 : (lo + hi) / 2.0; };
  std::array<double, 4> track{};
  track[kBottom] = next_low(lo_y, hi_y);
  track[kTop] = next_high(lo_y, hi_y);
  track[kLeft] = next_low(lo_x, hi_x);
  track[kRight] = next_high(lo_x, hi_x);

  // Long edge first runs east along the bottom first (counter-clockwise);
  // short edge first runs north along the left side first (clockwise).
  const std::array<Side, 4> ccw = {kBottom, kRight, kTop, kLeft};
  const std::array<Side, 4> cw = {kLeft, kTop, kRight, kBottom};
  const std::array<Side, 4>& order = long_edge_first ? ccw : cw;

  Waypoints out;
  const int max_legs = 4 * static_cast<int>(std::ceil(L / sw) + std::ceil(S / sw)) + 8;
  // About the legs flown (two per track across either side): usually one allocation.
  if (const double n = 2 * std::ceil(S / sw) + 2 * std::ceil(L / sw); n > 0.0 && n < 1e6)
    out.reserve(static_cast<std::size_t>(n) + 2);
  double x = track[kLeft], y = track[kBottom];
  append_waypoint(out, place(frame.to_region(x, y, altitude)));
  for (int leg = 0; leg < max_legs; ++leg) {
    if (hi_x - lo_x <= eps || hi_y - lo_y <= eps) break;  // nothing left to cover
    const Side side = order[leg % 4];
    const Side next = order[(leg + 1) % 4];
    if (side == kBottom || side == kTop) {
      x = track[next];
    } else {
      y = track[next];
    }
    append_waypoint(out, place(frame.to_region(x, y, altitude)));
    // This side's strip is now covered; move its track inward.
    switch (side) {
      case kBottom: lo_y = track[kBottom] + sw / 2.0; track[kBottom] = next_low(lo_y, hi_y); break;
      case kTop: hi_y = track[kTop] - sw / 2.0; track[kTop] = next_high(lo_y, hi_y); break;
      case kLeft: lo_x = track[kLeft] + sw / 2.0; track[kLeft] = next_low(lo_x, hi_x); break;
      case kRight: hi_x = track[kRight] - sw / 2.0; track[kRight] = next_high(lo_x, hi_x); break;
    }
  }
  return out;
}

// A searchable area that is one rectangle at any rotation and position (a
// polygon read from a file, a fleet part's strip): its corner A, the unit
// vectors along its length and breadth, and its sides. The outer ring is
// counter-clockwise, so breadth lies to the left of length as in
// Region::rectangle; corner A starts the edge pointing most nearly east, so
// an axis-aligned rectangle gets the frame of its Region::rectangle form.
struct FramedRectangle {
  Vec2 origin, along, across;
  Rectangle sides;
};

std::optional<FramedRectangle> as_framed_rectangle(const SearchArea& area) {
  if (area.searchable.size() != 1 || !area.searchable.front().holes().empty()) return std::nullopt;
  // Corners only: repeated vertices and vertices on a straight edge dropped.
  Ring r;
  const Ring& outer = area.searchable.front().outer();
  for (std::size_t i = 0, n = outer.size(); i < n; ++i) {
    const Vec2 a = outer[(i + n - 1) % n], b = outer[i], c = outer[(i + 1) % n];
    const Vec2 u = b - a, v = c - b;
    if (std::abs(u.x * v.y - u.y * v.x) > 1e-9 * norm(u) * norm(v)) r.push_back(b);
  }
  if (r.size() != 4 || !(signed_area(r) > 0.0)) return std::nullopt;
  std::array<Vec2, 4> e;
  for (std::size_t i = 0; i < 4; ++i) e[i] = r[(i + 1) % 4] - r[i];
  for (std::size_t i = 0; i < 4; ++i) {
    if (std::abs(dot(e[i], e[(i + 1) % 4])) > 1e-9 * norm(e[i]) * norm(e[(i + 1) % 4])) return std::nullopt;
    if (std::abs(norm(e[i]) - norm(e[(i + 2) % 4])) > 1e-9 * (norm(e[i]) + norm(e[(i + 1) % 4]))) return std::nullopt;
  }
  std::size_t a = 0;
  for (std::size_t i = 1; i < 4; ++i)
    if (e[i].x / norm(e[i]) > e[a].x / norm(e[a])) a = i;
  const double length = norm(e[a]), breadth = norm(e[(a + 1) % 4]);
  const Vec2 along = (1.0 / length) * e[a];
  return FramedRectangle{r[a], along, {-along.y, along.x}, {length, breadth}};
}

// Into a sharp corner: a ring's vertex where the region's interior angle is
// under 90 degrees lies further from the corner (or from the previous
// ring's vertex) than its legs' footprints reach. Flying out along the
// bisector until the footprint's front meets it and back covers that tip.
// Where the ring turns away from its inside by more than 90 degrees (a
// sharp reflex corner) the legs' footprints leave a wedge short of the next
// level, behind the corner: the same excursion, into it. `gap` is how far
// inside the boundary (or the previous ring) this ring runs; `keep_out`
// zones cut the excursion short of them.
void corner_excursions(const Ring& loop, bool is_hole, double gap, double sw, const std::vector<Region>& area,
                       const std::vector<Ring>& keep_out, std::vector<std::vector<Vec2>>& out_per_vertex) {
  const std::size_t n = loop.size();
  out_per_vertex.assign(n, {});
  // +1 when the searchable side is on the left of the ring's direction:
  // inside an outer ring, outside a hole.
  const double orient = (signed_area(loop) > 0.0) != is_hole ? 1.0 : -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 v = loop[i], prev = loop[(i + n - 1) % n], next = loop[(i + 1) % n];
    Vec2 a = v - prev, b = next - v;
    if (!(norm(a) > 0.0 && norm(b) > 0.0)) continue;
    a = (1.0 / norm(a)) * a, b = (1.0 / norm(b)) * b;
    const double turn = orient * (a.x * b.y - a.y * b.x);  // > 0: a convex corner of the ring
    const double cos_turn = dot(a, b);
    // Turning by 90 degrees or less (to rounding): the legs' square ends cover it.
    if (!(turn != 0.0) || !(cos_turn < -1e-6)) continue;
    // Interior angle alpha = pi - turning angle; sin(alpha / 2) = cos(turn / 2).
    const double half_alpha_sin = std::sqrt(std::max(0.0, (1.0 + cos_turn) / 2.0));
    if (!(half_alpha_sin > 1e-6)) continue;
    // A convex corner looks out to the area's corner `gap` away; a reflex
    // one into the deeper ground, where the next level's offset, half a
    // sweep beyond this ring's legs, has its corner.
    const double reach = (turn > 0.0 ? gap : sw / 2.0) / half_alpha_sin - sw / 2.0;
    if (!(reach > 1e-9)) continue;
    Vec2 w = a - b;
    w = (1.0 / norm(w)) * w;
    Vec2 tip = v + reach * w;
    // Where the offsets changed shape the vertex need not face a corner at
    // that distance: never beyond the area.
    const std::vector<Swath> inside = clip_segment(area, v, tip);
    if (inside.empty() || norm(inside.front().start - v) > 1e-9) continue;
    tip = inside.front().end;
    bool blocked = false;
    for (const Ring& z : keep_out)
      if (segment_enters(z, v, tip)) blocked = true;
    if (!blocked && norm(tip - v) > 1e-9) out_per_vertex[i] = {tip, v};
  }
}

// The ring without the vertices that lie within `tol` of the ring that is
// left: the offsets keep collinear vertices where an edge's band ends, and
// Boost's set operations snap vertices by ~1e-7 of the extent, so a turn
// measured across a tiny edge is noise. One pass: a vertex is dropped when
// it and every vertex dropped since the last one kept lie within `tol` of
// the chord from that vertex to the next, so no dropped vertex ends farther
// than `tol` from the ring flown (repeated passes would flatten a gentle
// curve by more). The rings' footprints overlap the boundary and the next
// level's ground by `overlap`, ten times `tol`, so moving one by `tol`
// leaves no seam.
Ring without_jitter(const Ring& r, double tol) {
  if (r.size() <= 3) return r;
  auto off_chord = [](Vec2 p, Vec2 a, Vec2 c) {
    const Vec2 ac = c - a;
    const double len2 = dot(ac, ac);
    const double t = len2 > 0.0 ? std::clamp(dot(p - a, ac) / len2, 0.0, 1.0) : 0.0;
    return norm(p - (a + t * ac));
  };
  Ring kept = {r.front()};
  std::vector<Vec2> dropped;
  for (std::size_t i = 1; i < r.size(); ++i) {
    const Vec2 b = r[i], c = r[(i + 1) % r.size()];
    bool drop = off_chord(b, kept.back(), c) <= tol;
    for (std::size_t j = 0; drop && j < dropped.size(); ++j) drop = off_chord(dropped[j], kept.back(), c) <= tol;
    if (drop) {
      dropped.push_back(b);
    } else {
      kept.push_back(b);
      dropped.clear();
    }
  }
  return kept.size() >= 3 ? kept : r;
}

// A ring that turns the same way (or goes straight) at every vertex.
bool is_convex(const Ring& r) {
  const double sense = signed_area(r) > 0.0 ? 1.0 : -1.0;
  for (std::size_t i = 0, n = r.size(); i < n; ++i) {
    const Vec2 u = r[i] - r[(i + n - 1) % n], v = r[(i + 1) % n] - r[i];
    if (sense * (u.x * v.y - u.y * v.x) < -1e-12 * norm(u) * norm(v)) return false;
  }
  return true;
}

// A missed piece that one pass covers: the centre line of its narrowest
// enclosing rectangle (across a convex hull edge), when that rectangle is
// no wider than a sweep, shortened by half a sweep at both ends (the
// footprint reaches that far past them) and clear of the zones. Flying
// round such a piece would see it twice.
std::optional<std::pair<Vec2, Vec2>> one_pass(const Ring& piece, double sw, const std::vector<Ring>& keep_out) {
  // Convex hull (monotone chain).
  std::vector<Vec2> pts = piece, hull;
  std::sort(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  auto cross = [](Vec2 o, Vec2 a, Vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = hull.size();
    for (const Vec2& p : pts) {
      while (hull.size() >= base + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0.0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  if (hull.size() < 2) return std::nullopt;
  double best = std::numeric_limits<double>::infinity();
  std::pair<Vec2, Vec2> line;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2 e = hull[(i + 1) % hull.size()] - hull[i];
    if (!(norm(e) > 0.0)) continue;
    const Vec2 u = (1.0 / norm(e)) * e, n{-u.y, u.x};
    double a0 = std::numeric_limits<double>::infinity(), a1 = -a0, b0 = a0, b1 = -a0;
    for (const Vec2& p : hull)
      a0 = std::min(a0, dot(p, u)), a1 = std::max(a1, dot(p, u)), b0 = std::min(b0, dot(p, n)), b1 = std::max(b1, dot(p, n));
    if (b1 - b0 >= best) continue;
    best = b1 - b0;
    const double mid = (b0 + b1) / 2.0, from = std::min(a0 + sw / 2.0, (a0 + a1) / 2.0),
                 to = std::max(a1 - sw / 2.0, (a0 + a1) / 2.0);
    line = {from * u + mid * n, to * u + mid * n};
  }
  if (!(best <= sw)) return std::nullopt;
  for (const Ring& z : keep_out)
    if (segment_enters(z, line.first, line.second)) return std::nullopt;
  return line;
}

// A last look for ground the polygon operations lost: points a quarter
// sweep apart over the area and along its boundary that no leg's
// footprint covers (Boost 1.74's set operations now and then drop a piece
// of what the legs missed). Each is visited from the nearest waypoint,
// out and back. At most about 2e5 points: a quarter sweep apart on small
// areas, coarser on very large ones.
void cover_leftovers(Waypoints& path, const SearchArea& area, double sw) {
  if (path.empty()) return;
  Box2 box = area.searchable.front().bounds();
  for (const Region& r : area.searchable) {
    const Box2 b = r.bounds();
    box.min.x = std::min(box.min.x, b.min.x), box.min.y = std::min(box.min.y, b.min.y);
    box.max.x = std::max(box.max.x, b.max.x), box.max.y = std::max(box.max.y, b.max.y);
  }
  const double step = std::max(sw / 4.0, std::sqrt(box.width() * box.height() / 2e5));
  // Footprints bucketed on a grid of one sweep.
  const double cell = sw;
  const long nx = static_cast<long>(box.width() / cell) + 3, ny = static_cast<long>(box.height() / cell) + 3;
  std::vector<std::vector<std::array<Vec2, 4>>> buckets(static_cast<std::size_t>(nx * ny));
  auto bucket = [&](Vec2 p) -> long {
    const long i = static_cast<long>(std::floor((p.x - box.min.x) / cell)) + 1;
    const long j = static_cast<long>(std::floor((p.y - box.min.y) / cell)) + 1;
    return i < 0 || j < 0 || i >= nx || j >= ny ? -1 : j * nx + i;
  };
  auto add = [&](Vec2 a, Vec2 b) {
    const auto q = leg_footprint(a, b, sw / 2.0);
    double x0 = q[0].x, x1 = x0, y0 = q[0].y, y1 = y0;
    for (const Vec2& c : q) x0 = std::min(x0, c.x), x1 = std::max(x1, c.x), y0 = std::min(y0, c.y), y1 = std::max(y1, c.y);
    for (double y = y0; y < y1 + cell; y += cell)
      for (double x = x0; x < x1 + cell; x += cell)
        if (const long k = bucket({std::min(x, x1), std::min(y, y1)}); k >= 0) {
          auto& list = buckets[static_cast<std::size_t>(k)];
          if (list.empty() || list.back() != q) list.push_back(q);
        }
  };
  auto seen = [&](Vec2 p) {
    const long k = bucket(p);
    if (k < 0) return false;
    for (const auto& q : buckets[static_cast<std::size_t>(k)]) {
      bool in = true;
      for (int e = 0; e < 4 && in; ++e) {
        const Vec2 a = q[static_cast<std::size_t>(e)], d = q[static_cast<std::size_t>((e + 1) % 4)] - a;
        const double len = norm(d);
        in = len == 0.0 || (d.x * (p.y - a.y) - d.y * (p.x - a.x)) / len >= -1e-9 * sw;
      }
      if (in) return true;
    }
    return false;
  };
  if (path.size() == 1) add(xy(path[0]), xy(path[0]));
  for (std::size_t k = 1; k < path.size(); ++k) add(xy(path[k - 1]), xy(path[k]));
  std::vector<Vec2> samples;
  for (double y = box.min.y + step / 2.0; y < box.max.y; y += step)
    for (double x = box.min.x + step / 2.0; x < box.max.x; x += step)
      if (parts_contain(area.searchable, {x, y}, 0.0)) samples.push_back({x, y});
  auto along = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Vec2 a = r[i], b = r[(i + 1) % r.size()];
      const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / step)));
      for (int k = 0; k < n; ++k) samples.push_back(a + (static_cast<double>(k) / n) * (b - a));
    }
  };
  for (const Region& r : area.searchable) {
    along(r.outer());
    for (const Ring& h : r.holes()) along(h);
  }
  for (const Vec2& p : samples) {
    if (seen(p)) continue;
    std::size_t j = 0;
    for (std::size_t k = 1; k < path.size(); ++k)
      if (norm(xy(path[k]) - p) < norm(xy(path[j]) - p)) j = k;
    const Vec3 v = path[j];
    path.insert(path.begin() + static_cast<std::ptrdiff_t>(j) + 1, {{p.x, p.y, v.z}, v});
    add(xy(v), p);
  }
}

// Any other area: successive mitred inward offsets of the searchable area,
// half a sweep width inside its boundary and then one sweep width apart,
// each ring flown once round in one sense and joined to the next by one
// leg, with an excursion into every corner sharper than a right angle;
// what the rings' footprints miss is flown in passes a sweep wide.
//
// The offsets form a tree: each connected piece of a level lies inside one
// piece of the level above (a part split by a no-fly corridor, or a neck
// closing, gives a piece several children). The tree is flown depth first,
// nearest child first, so that each part is searched to its centre before
// the next is begun instead of crossing between the parts at every level.
// The first ring starts at its longest (or shortest) edge; every later loop
// at its vertex nearest to where the last one ended.
struct Loop {
  Ring ring;
  bool is_hole = false;
  bool closed = true;  // false: a pass from one end to the other
  std::vector<std::vector<Vec2>> excursions;  // per vertex: out to the tip and back
};
struct OffsetPiece {
  std::vector<Loop> loops;  // outer ring, then holes
  Region region;
  std::vector<std::size_t> children;
};

Waypoints spiral_offsets(const CoverageRequest& request, bool long_edge_first) {
  const double sw = request.sweep_width;
  const double tol = 1e-4 * sw;
  // Rings `overlap` nearer the boundary than sw/2 + k sw, and each level's
  // ground starting `overlap` short of the footprints' reach, so that
  // rounding (Boost's set operations snap to ~1e-7 of the extent) never
  // leaves the boundary or a seam between rings unseen.
  const double overlap = 1e-3 * sw;
  // Rings at sw/2 + k sw. What a level misses where the offsets change
  // shape (a neck between a hole and the boundary closing, a part narrower
  // than a sweep, the last core) is the ground at least k sw deep that is
  // neither (k + 1) sw deep (the next level's) nor under a footprint of this
  // level's or the level above's legs and excursions.
  const double sliver = 2e-4 * sw * sw;  // smaller pieces are rounding, not area
  std::vector<OffsetPiece> pieces(1);      // pieces[0]: the root, flown through its children
  std::vector<std::size_t> level_above;   // the previous level's ring pieces
  // The piece of the level above that holds p (the root at the top level).
  auto parent_of = [&](Vec2 p) -> std::size_t {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t id : level_above) {
      if (pieces[id].region.contains(p)) return id;
      const double d = pieces[id].region.boundary_distance(p);
      if (d < best_d) best_d = d, best = id;
    }
    return best;
  };
  auto add_piece = [&](OffsetPiece piece) {
    const std::size_t parent = parent_of(piece.loops.front().ring.front());
    pieces[parent].children.push_back(pieces.size());
    pieces.push_back(std::move(piece));
    return pieces.size() - 1;
  };
  // Every loop is flown the same way round: counter-clockwise when the
  // first leg runs along the long edge, clockwise along the short one (as
  // the rectangle's spirals).
  auto oriented = [&](Ring r) {
    if ((signed_area(r) > 0.0) != long_edge_first) std::reverse(r.begin(), r.end());
    return r;
  };
  // Convex parts without holes: the footprints of each ring's legs reach
  // the ring above's (its mitred offset outward by half a sweep), so only
  // the last core can be missed and the polygon differences are skipped.
  const bool convex = std::all_of(request.area.searchable.begin(), request.area.searchable.end(),
                                  [](const Region& r) { return r.holes().empty() && is_convex(r.outer()); });
  std::vector<Region> inside = request.area.searchable;  // the points deeper than k sw
  std::vector<Ring> seen_above;
  for (int k = 0; k < 100000; ++k) {
    std::vector<Region> rings;
    for (Region& r : offset_inward(request.area.searchable, sw / 2.0 + k * sw - overlap))
      if (r.area() > sliver) rings.push_back(std::move(r));  // a sliver is missed and flown round
    // Offset rings are flown without their jitter, with their excursions;
    // what their legs and excursions see is not missed.
    const double gap = k == 0 ? sw / 2.0 : sw;
    // The level above's footprints reach a little into this level's ground.
    std::vector<Ring> seen = std::move(seen_above);
    const std::size_t seen_before = seen.size();
    // Footprints a hair wider, each by a different hair: Boost's set
    // operations (1.74) go wrong on the collinear, overlapping edges of
    // consecutive legs' footprints (a ring's hole came back filled).
    auto saw = [&](Vec2 a, Vec2 b) {
      const auto q = leg_footprint(a, b, sw / 2.0 + 1e-6 * sw * static_cast<double>(1 + seen.size() % 7));
      seen.emplace_back(q.begin(), q.end());
    };
    std::vector<std::size_t> level;
    for (const Region& r : rings) {
      OffsetPiece piece{{}, r, {}};
      piece.loops.push_back({oriented(without_jitter(r.outer(), tol)), false, true, {}});
      for (const Ring& h : r.holes()) piece.loops.push_back({oriented(without_jitter(h, tol)), true, true, {}});
      for (Loop& loop : piece.loops) {
        corner_excursions(loop.ring, loop.is_hole, gap, sw, request.area.searchable, request.area.keep_out,
                          loop.excursions);
        for (std::size_t i = 0; i < loop.ring.size(); ++i) {
          if (!convex) saw(loop.ring[i], loop.ring[(i + 1) % loop.ring.size()]);
          if (!loop.excursions[i].empty()) saw(loop.ring[i], loop.excursions[i].front());
        }
      }
      level.push_back(add_piece(std::move(piece)));
    }
    // Deeper ground is the next level's.
    std::vector<Region> deeper = offset_inward(request.area.searchable, (k + 1) * sw - 2.0 * overlap);
    std::vector<Region> missed;
    if (!convex) missed = beyond_reach(inside, deeper, 0.0, sliver, seen);
    else if (rings.empty())
      for (const Region& r : inside)
        if (r.area() > sliver) missed.push_back(r);
    seen_above.assign(seen.begin() + static_cast<std::ptrdiff_t>(seen_before), seen.end());
    for (const Region& m : missed) {
      OffsetPiece piece{{}, m, {}};
      if (const auto pass = one_pass(m.outer(), sw, request.area.keep_out)) {
        piece.loops.push_back({{pass->first, pass->second}, false, false, {{}, {}}});
        add_piece(std::move(piece));
        continue;
      }
      // Wider: cut into strips a sweep wide across its bounding box's short
      // side, each flown in one pass where it can be (round its boundary
      // would see a strip outside it half a sweep wide all the way).
      const Box2 b = m.bounds();
      const bool across_x = b.width() <= b.height();
      const double extent = across_x ? b.width() : b.height();
      const int strips = static_cast<int>(std::ceil(extent / sw - 1e-9));
      bool all_passes = strips >= 2;
      std::vector<std::pair<Vec2, Vec2>> passes;
      for (int t = 0; t < strips && all_passes; ++t) {
        const double lo = (across_x ? b.min.x : b.min.y) + t * extent / strips, hi = lo + extent / strips;
        const Ring slab = across_x ? Ring{{lo, b.min.y - 1}, {hi, b.min.y - 1}, {hi, b.max.y + 1}, {lo, b.max.y + 1}}
                                   : Ring{{b.min.x - 1, lo}, {b.max.x + 1, lo}, {b.max.x + 1, hi}, {b.min.x - 1, hi}};
        for (const Region& bit : clip_parts({m}, slab)) {
          const auto pass = one_pass(bit.outer(), sw, request.area.keep_out);
          if (!pass) all_passes = false;
          else passes.push_back(*pass);
        }
      }
      if (all_passes) {
        for (std::size_t i = 0; i < passes.size(); ++i) {
          OffsetPiece bit{{}, m, {}};
          bit.loops.push_back({{passes[i].first, passes[i].second}, false, false, {{}, {}}});
          add_piece(std::move(bit));
        }
        continue;
      }
      piece.loops.push_back({oriented(m.outer()), false, true, std::vector<std::vector<Vec2>>(m.outer().size())});
      for (const Ring& h : m.holes())
        piece.loops.push_back({oriented(h), true, true, std::vector<std::vector<Vec2>>(h.size())});
      add_piece(std::move(piece));
    }
    if (rings.empty()) break;
    level_above = std::move(level);
    inside = std::move(deeper);
  }

  Waypoints out;
  // Of n candidates (ring_of(i) each), the one with the vertex nearest to
  // where the flight is; the first before anything is flown.
  auto nearest = [&](std::size_t n, auto ring_of) {
    std::size_t pick = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n && !out.empty(); ++i)
      for (const Vec2& p : ring_of(i))
        if (const double d = norm(p - xy(out.back())); d < best) best = d, pick = i;
    return pick;
  };
  auto fly = [&](const Loop& loop) {
    const Ring& ring = loop.ring;
    if (!loop.closed) {  // from the nearer end
      const bool reversed = !out.empty() && norm(ring.back() - xy(out.back())) < norm(ring.front() - xy(out.back()));
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 p = ring[reversed ? ring.size() - 1 - i : i];
        append_waypoint(out, {p.x, p.y, request.altitude});
      }
      return;
    }
    std::size_t start = 0;
    if (out.empty()) {
      for (std::size_t i = 1; i < ring.size(); ++i) {
        const double li = norm(ring[(i + 1) % ring.size()] - ring[i]);
        const double ls = norm(ring[(start + 1) % ring.size()] - ring[start]);
        if (long_edge_first ? li > ls : li < ls) start = i;
      }
    } else {
      const Vec2 here = xy(out.back());
      for (std::size_t i = 1; i < ring.size(); ++i)
        if (norm(ring[i] - here) < norm(ring[start] - here)) start = i;
    }
    for (std::size_t i = 0; i <= ring.size(); ++i) {
      const std::size_t at = (start + i) % ring.size();
      append_waypoint(out, {ring[at].x, ring[at].y, request.altitude});
      if (i < ring.size())
        for (const Vec2& q : loop.excursions[at]) append_waypoint(out, {q.x, q.y, request.altitude});
    }
  };
  auto fly_piece = [&](const OffsetPiece& piece) {
    std::vector<const Loop*> left;
    for (const Loop& l : piece.loops) left.push_back(&l);
    while (!left.empty()) {
      const std::size_t pick = nearest(left.size(), [&](std::size_t i) -> const Ring& { return left[i]->ring; });
      fly(*left[pick]);
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(pick));
    }
  };
  // Depth first without recursion (a 10 km area has hundreds of levels).
  struct Visit {
    std::size_t piece;
    std::vector<std::size_t> left;  // children not yet flown
  };
  std::vector<Visit> stack{{0, pieces[0].children}};
  while (!stack.empty()) {
    if (stack.back().left.empty()) {
      stack.pop_back();
      continue;
    }
    std::vector<std::size_t>& left = stack.back().left;
    const std::size_t pick =
        nearest(left.size(), [&](std::size_t i) -> const Ring& { return pieces[left[i]].loops.front().ring; });
    const std::size_t id = left[pick];
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(pick));
    fly_piece(pieces[id]);
    stack.push_back({id, pieces[id].children});
  }
  if (out.empty()) {  // narrower than a sweep: one pass through the middle
    const Vec2 c = request.area.searchable.front().centroid();
    out.push_back({c.x, c.y, request.altitude});
  }
  if (!convex) cover_leftovers(out, request.area, sw);
  return route_around(out, request.area.keep_out);
}

class SpiralInward final : public CoveragePattern {
 public:
  explicit SpiralInward(bool long_edge_first) : long_edge_first_(long_edge_first) {}
  Waypoints plan(const CoverageRequest& request) const override {
    if (request.region().as_rectangle() && request.area.keep_out.empty())
      return spiral_inward(detail::rectangle_of(request, "an inward spiral"), request.sweep_width, request.altitude,
                           long_edge_first_, [](Vec3 p) { return p; });
    if (!(request.sweep_width > 0.0)) throw std::invalid_argument("sweep width must be positive");
    // The rectangle's own spiral wherever it fits; a part narrower than a
    // sweep (a fleet's strip) is flown by the offsets' fallback.
    if (const std::optional<FramedRectangle> f = as_framed_rectangle(request.area);
        f && request.sweep_width <= f->sides.short_side() * (1.0 + 1e-12))
      return spiral_inward(f->sides, request.sweep_width, request.altitude, long_edge_first_, [&](Vec3 p) {
        const Vec2 q = f->origin + p.x * f->along + p.y * f->across;
        return Vec3{q.x, q.y, p.z};
      });
    return spiral_offsets(request, long_edge_first_);
  }

 private:
  bool long_edge_first_;
};

}  // namespace

PatternEntry spiral_long_edge_first_entry() {
  return {"spiral_long_edge_first", "inward rectangular spiral whose first leg runs along the long side (Algorithm 4)",
          {}, true,
          [](const ParamValues&) -> std::unique_ptr<CoveragePattern> { return std::make_unique<SpiralInward>(true); }};
}

PatternEntry spiral_short_edge_first_entry() {
  return {"spiral_short_edge_first", "inward rectangular spiral whose first leg runs along the short side (Algorithm 4)",
          {}, true,
          [](const ParamValues&) -> std::unique_ptr<CoveragePattern> { return std::make_unique<SpiralInward>(false); }};
}

// Registered beside its code (core/coverage/pattern_registry.hpp).
static const BuiltInPattern kSpiralLongEdgeFirst{30, spiral_long_edge_first_entry};
static const BuiltInPattern kSpiralShortEdgeFirst{40, spiral_short_edge_first_entry};

}  // namespace sarbench
