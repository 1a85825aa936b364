// Parallel line (Algorithm 1) and creeping line (Algorithm 2): back-and-forth
// legs along one axis, stepping one sweep width along the other. Parallel
// line flies its search legs along the long side, creeping line along the
// short side. Both start at (sw/2, sw/2) next to corner A, as Appendix B does.
#include <utility>

#include "core/coverage/canonical_frame.hpp"
#include "core/coverage/pattern.hpp"

namespace sarbench {

namespace {

// Legs along canonical u (extent `leg_extent`), tracks across v.
// `legs_along_long` picks which canonical axis the legs follow.
Waypoints lawnmower(const Rectangle& region, double sw, double altitude, bool legs_along_long) {
  const detail::CanonicalFrame frame(region);
  const double leg_extent = legs_along_long ? frame.long_side : frame.short_side;
  const double cross_extent = legs_along_long ? frame.short_side : frame.long_side;
  const std::vector<double> tracks = detail::track_positions(cross_extent, sw);
  const double leg_start = sw / 2.0;
  const double leg_end = leg_extent - sw / 2.0 > leg_start ? leg_extent - sw / 2.0 : leg_extent / 2.0;
  const double first = leg_end > leg_start ? leg_start : leg_end;

  Waypoints out;
  out.reserve(tracks.size() * 2);
  bool forward = true;
  for (double t : tracks) {
    const double a = forward ? first : leg_end;
    const double b = forward ? leg_end : first;
    for (double s : {a, b}) {
      // (leg coordinate, track coordinate) -> canonical (u along long, v along short)
      const double u = legs_along_long ? s : t;
      const double v = legs_along_long ? t : s;
      detail::append_waypoint(out, frame.to_region(u, v, altitude));
    }
    forward = !forward;
  }
  return out;
}

}  // namespace

Waypoints parallel_line(const Rectangle& region, double sweep_width, double altitude) {
  return lawnmower(region, sweep_width, altitude, /*legs_along_long=*/true);
}

Waypoints creeping_line(const Rectangle& region, double sweep_width, double altitude) {
  return lawnmower(region, sweep_width, altitude, /*legs_along_long=*/false);
}

}  // namespace sarbench
