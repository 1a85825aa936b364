// Inward rectangular spiral (Algorithm 4, Appendix B getLongEdgeSpiral /
// getShortEdgeSpiral). The spiral keeps four tracks, one per side of the
// still-uncovered rectangle; each leg flies along one side's track up to the
// next side's track, then that side's coverage moves inward by one sweep
// width. It ends when the uncovered rectangle is empty, which for the thesis
// region reproduces Appendix B exactly (20 / 21 waypoints, 2990 m).
#include <algorithm>
#include <array>
#include <cmath>

#include "core/coverage/canonical_frame.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/route.hpp"
#include "core/coverage/transit.hpp"

namespace sarbench {

namespace {

enum Side { kBottom = 0, kRight = 1, kTop = 2, kLeft = 3 };

Waypoints spiral_inward(const Rectangle& region, double sw, double altitude, bool long_edge_first) {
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
  double x = track[kLeft], y = track[kBottom];
  append_waypoint(out, frame.to_region(x, y, altitude));
  const int max_legs = 4 * static_cast<int>(std::ceil(L / sw) + std::ceil(S / sw)) + 8;
  for (int leg = 0; leg < max_legs; ++leg) {
    if (hi_x - lo_x <= eps || hi_y - lo_y <= eps) break;  // nothing left to cover
    const Side side = order[leg % 4];
    const Side next = order[(leg + 1) % 4];
    if (side == kBottom || side == kTop) {
      x = track[next];
    } else {
      y = track[next];
    }
    append_waypoint(out, frame.to_region(x, y, altitude));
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

// Any other area: successive inward offsets of the searchable area, half a
// sweep width inside its boundary and then one sweep width apart, each ring
// flown once round. The first ring starts at its longest (or shortest)
// edge; every later ring at its vertex nearest to where the last one ended.
Waypoints spiral_offsets(const CoverageRequest& request, bool long_edge_first) {
  const double sw = request.sweep_width;
  Waypoints out;
  bool first = true;
  for (int k = 0;; ++k) {
    const std::vector<Region> rings = offset_inward(request.area.searchable, sw / 2.0 + k * sw);
    if (rings.empty()) break;
    std::vector<Ring> loops;
    for (const Region& r : rings) {
      loops.push_back(r.outer());
      for (const Ring& h : r.holes()) loops.push_back(h);
    }
    for (const Ring& loop : loops) {
      std::size_t start = 0;
      if (first) {
        for (std::size_t i = 1; i < loop.size(); ++i) {
          const double li = norm(loop[(i + 1) % loop.size()] - loop[i]);
          const double ls = norm(loop[(start + 1) % loop.size()] - loop[start]);
          if (long_edge_first ? li > ls : li < ls) start = i;
        }
        first = false;
      } else {
        const Vec2 here = xy(out.back());
        for (std::size_t i = 1; i < loop.size(); ++i)
          if (norm(loop[i] - here) < norm(loop[start] - here)) start = i;
      }
      for (std::size_t i = 0; i <= loop.size(); ++i) {
        const Vec2 p = loop[(start + i) % loop.size()];
        append_waypoint(out, {p.x, p.y, request.altitude});
      }
    }
    if (k > 100000) break;  // a guard; offsets shrink to nothing long before
  }
  if (out.empty()) {  // narrower than a sweep: one pass through the middle
    const Vec2 c = request.area.searchable.front().centroid();
    out.push_back({c.x, c.y, request.altitude});
  }
  return route_around(out, request.area.keep_out);
}

class SpiralInward final : public CoveragePattern {
 public:
  explicit SpiralInward(bool long_edge_first) : long_edge_first_(long_edge_first) {}
  Waypoints plan(const CoverageRequest& request) const override {
    if (request.region().as_rectangle() && request.area.keep_out.empty())
      return spiral_inward(detail::rectangle_of(request, "an inward spiral"), request.sweep_width, request.altitude,
                           long_edge_first_);
    detail::check_sweep_width(request);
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

}  // namespace sarbench
