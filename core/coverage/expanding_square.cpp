// Expanding square (Algorithm 3, Appendix B getSquareSearch; IAMSAR legs
// S, S, 2S, 2S, ...). In a non-square region the squares become concentric
// rectangles: the innermost one is the central segment of length
// long - short, and every leg along the long axis is that much longer.
// Deviation from the thesis, documented in README: the thesis code starts a
// square search at the centre and stops when it leaves the region, which
// leaves the ends of a long region unsearched; here the legs are clipped to
// the region (half a sweep inside its edges) and the pattern ends once the
// outermost ring is complete. In a non-square region the vehicle first
// flies from the centre to the west end of the central segment.
#include <algorithm>
#include <cmath>

#include "core/coverage/canonical_frame.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/route.hpp"
#include "core/coverage/swaths.hpp"
#include "core/path/transit.hpp"
#include "core/coverage/zone_contours.hpp"

#include <stdexcept>

namespace sarbench {

namespace {

Waypoints expanding_square(const Rectangle& region, double sw, double altitude) {
  const detail::CanonicalFrame frame(region);
  const double L = frame.long_side;
  const double S = frame.short_side;
  const double cx = L / 2.0, cy = S / 2.0;
  const double extra = L - S;  // length of the innermost "rectangle"

  auto clamp_x = [&](double v) { return std::clamp(v, std::min(sw / 2.0, cx), std::max(L - sw / 2.0, cx)); };
  auto clamp_y = [&](double v) { return std::clamp(v, std::min(sw / 2.0, cy), std::max(S - sw / 2.0, cy)); };
  // Spiral lattice coordinates -> canonical metres.
  auto X = [&](long i) { return clamp_x(i >= 1 ? cx + extra / 2.0 + static_cast<double>(i - 1) * sw : cx - extra / 2.0 + static_cast<double>(i) * sw); };
  auto Y = [&](long j) { return clamp_y(cy + static_cast<double>(j) * sw); };

  // Rings needed beyond the centre line so the outer tracks reach the edges.
  const long rings = std::max(0L, static_cast<long>(std::ceil((S - sw) / (2.0 * sw) - 1e-9)));

  Waypoints out;
  out.reserve(static_cast<std::size_t>(4 * rings + 4));
  append_waypoint(out, frame.to_region(cx, cy, altitude));
  long i = 0, j = 0;
  append_waypoint(out, frame.to_region(X(i), Y(j), altitude));
  // Legs east, north, west, south, each reaching one lattice step further;
  // the last one needed is the north leg of cycle `rings`.
  for (long k = 0; k <= rings; ++k) {
    i = k + 1;
    append_waypoint(out, frame.to_region(X(i), Y(j), altitude));
    j = k + 1;
    append_waypoint(out, frame.to_region(X(i), Y(j), altitude));
    if (k == rings) break;
    i = -(k + 1);
    append_waypoint(out, frame.to_region(X(i), Y(j), altitude));
    j = -(k + 1);
    append_waypoint(out, frame.to_region(X(i), Y(j), altitude));
  }
  return out;
}

// Any other area (or a datum off the centre): the IAMSAR square spiral
// around the datum, legs S, S, 2S, 2S, ..., until it encloses the area,
// each leg clipped to the searchable area; the pieces are flown in spiral
// order, joined by transits around the no-fly zones.
Waypoints square_spiral(const CoverageRequest& request) {
  const double sw = request.sweep_width;
  const Vec2 datum = request.datum ? *request.datum : default_datum(request.area);
  if (!ring_contains(request.region().outer(), datum))
    throw std::invalid_argument("the expanding square datum lies outside the region");
  for (const Ring& z : request.area.keep_out)
    if (ring_contains(z, datum))
      throw std::invalid_argument("the expanding square datum lies in a no-fly zone");
  // Legs are kept where the footprint still sees the area: within half a
  // sweep of it (so the edges' strips are searched), never in a no-fly zone.
  // The zones are cut out of each leg exactly (outside_zones) rather than out
  // of the polygon: an end Boost's difference put on a zone's edge can lie a
  // little inside it, and no transit leaves a zone.
  const std::vector<Region> seen = grown_outside(request.area.searchable, sw / 2.0, {});
  const Box2 b = request.region().bounds();
  const double reach = std::max({datum.x - b.min.x, b.max.x - datum.x, datum.y - b.min.y, b.max.y - datum.y});
  // Every two legs the square grows by half a sweep width on each side.
  const long legs = 4 * static_cast<long>(std::ceil(reach / sw)) + 4;
  Waypoints out;
  Vec2 p = datum;
  const Vec2 dirs[4] = {{0.0, 1.0}, {1.0, 0.0}, {0.0, -1.0}, {-1.0, 0.0}};  // north, east, south, west
  for (long k = 0; k < legs; ++k) {
    const Vec2 q = p + (static_cast<double>(k / 2 + 1) * sw) * dirs[k % 4];
    for (const Swath& piece : clip_segment(seen, p, q))
      for (const auto& [a, b] : outside_zones(request.area.keep_out, piece.start, piece.end)) {
        append_waypoint(out, {a.x, a.y, request.altitude});
        append_waypoint(out, {b.x, b.y, request.altitude});
      }
    p = q;
  }
  if (out.empty()) throw std::invalid_argument("the expanding square does not reach the searchable area");
  append_zone_contours(out, request.area, sw, request.altitude);
  return route_around(out, request.area.keep_out);
}

class ExpandingSquare final : public CoveragePattern {
 public:
  Waypoints plan(const CoverageRequest& request) const override {
    if (request.region().as_rectangle() && request.area.keep_out.empty() && !request.datum)
      return expanding_square(detail::rectangle_of(request, "the expanding square"), request.sweep_width,
                              request.altitude);
    detail::check_sweep_width(request);
    return square_spiral(request);
  }
};

}  // namespace

PatternEntry expanding_square_entry() {
  return {"expanding_square",
          "IAMSAR expanding square (Algorithm 3): from the centre outward, legs growing by one sweep width every two legs",
          {}, true,
          [](const ParamValues&) -> std::unique_ptr<CoveragePattern> { return std::make_unique<ExpandingSquare>(); }};
}

// Registered beside its code (core/coverage/pattern_registry.hpp).
static const BuiltInPattern kExpandingSquare{50, expanding_square_entry};

}  // namespace sarbench
