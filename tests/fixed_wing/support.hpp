#pragma once
// Shared by the fixed-wing tests: the plane profile, a pattern's tracked
// plan over a rectangle, and an independent curvature check.
#include <cmath>
#include <string>
#include <vector>

#include "core/coverage/pattern_registry.hpp"
#include "core/geometry/vec.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/region/search_area.hpp"

namespace sarbench::test {

inline VehicleProfile plane() { return *find_profile("px4_plane_sitl"); }

inline TrackedPlan tracked(const std::string& name, const SearchArea& area, double sweep, double altitude,
                           Vec2 home, const ParamValues& given = {}) {
  const PatternEntry* entry = find_pattern(name);
  const auto pattern = make_pattern(*entry, complete_params(entry->params, given, name));
  CoverageRequest request{area, sweep, altitude, std::nullopt, std::nullopt};
  request.home = home;
  return pattern->plan_tracks(request);
}

// Radius of the circle through a, b, c (infinite when collinear), from
// the side lengths and the area: abc / (4 K).
inline double circumradius(Vec2 a, Vec2 b, Vec2 c) {
  const double ab = norm(b - a), bc = norm(c - b), ca = norm(a - c);
  const double twice_area = std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  if (twice_area == 0.0) return INFINITY;
  return ab * bc * ca / (2.0 * twice_area);
}

// The smallest circumradius of consecutive point triples of a path.
inline double tightest_turn(const std::vector<Vec3>& path) {
  double least = INFINITY;
  for (std::size_t i = 2; i < path.size(); ++i)
    least = std::min(least, circumradius(xy(path[i - 2]), xy(path[i - 1]), xy(path[i])));
  return least;
}

}  // namespace sarbench::test
