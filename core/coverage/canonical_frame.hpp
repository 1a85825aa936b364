#pragma once
// Patterns are written once for a region whose long side runs along x; a
// region with the long side along y is handled by swapping the axes, which
// maps corner A onto itself.
#include "core/coverage/pattern.hpp"

namespace sarbench::detail {

struct CanonicalFrame {
  bool swapped = false;
  double long_side = 0.0;
  double short_side = 0.0;

  explicit CanonicalFrame(const Rectangle& r)
      : swapped(r.breadth_m > r.length_m), long_side(r.long_side()), short_side(r.short_side()) {}

  Vec3 to_region(double u, double v, double altitude) const {
    return swapped ? Vec3{v, u, altitude} : Vec3{u, v, altitude};
  }
};

// Appends a waypoint unless it repeats the previous one: patterns never emit
// zero-length segments (degenerate cases such as sweep width == short side).
inline void append_waypoint(Waypoints& out, Vec3 p, double eps = 1e-9) {
  if (!out.empty() && distance(out.back(), p) <= eps) return;
  out.push_back(p);
}

// Positions of parallel tracks across a side of `extent` metres: the first
// half a sweep width inside the edge, then one sweep width apart, the last
// moved inward so it is half a sweep width from the far edge (the thesis's
// shortened final cross leg). Always at least one track.
std::vector<double> track_positions(double extent, double sweep_width);

}  // namespace sarbench::detail
