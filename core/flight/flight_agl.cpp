#include "core/flight/flight_agl.hpp"

#include <algorithm>
#include <vector>

namespace sarbench {

FlightAgl flight_agl(const Flight& f, const VehicleProfile& p, const TerrainGrid& grid) {
  FlightAgl out;
  if (f.empty()) return out;
  const double ref = grid.height(f.takeoff);
  out.mission = agl_along(f.outbound_and_pattern(), grid, ref);
  const Vec3 last = f.waypoints.back();
  // As time_mission flies the return: climb to the RTL altitude if lower,
  // then straight (or round the zones) at it.
  out.rtl_altitude_m = std::max(p.rtl_altitude_m, last.z);
  std::vector<Vec3> ret = {last, {last.x, last.y, out.rtl_altitude_m}};
  for (const Vec2& c : f.legs.inbound) ret.push_back({c.x, c.y, out.rtl_altitude_m});
  ret.push_back({f.landing.x, f.landing.y, out.rtl_altitude_m});
  out.ret = agl_along(ret, grid, ref);
  return out;
}

}  // namespace sarbench
