#include "core/flight/flight_agl.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sarbench {

FlightAgl flight_agl(const Flight& f, const VehicleProfile& p, const TerrainGrid& grid, double ref) {
  FlightAgl out;
  if (f.empty()) return out;
  if (std::isnan(ref)) ref = grid.height(f.takeoff);
  out.mission = agl_along(f.outbound_and_pattern(), grid, ref);
  out.ret = agl_along(return_path(f, p, &out.rtl_altitude_m), grid, ref);
  return out;
}

Flight sortie_flight(const Sortie& s) {
  Flight f;
  f.takeoff = s.takeoff;
  f.landing = s.landing;
  f.waypoints = s.waypoints;
  f.legs = s.legs;
  f.timing = s.flight.timing;
  return f;
}

std::vector<Vec3> return_path(const Flight& f, const VehicleProfile& p, double* rtl_altitude_m) {
  if (f.empty()) return {};
  const Vec3 last = f.waypoints.back();
  // As time_mission flies the return: climb to the RTL altitude if lower,
  // then straight (or round the zones) at it.
  const double rtl = f.legs.return_altitude(p.rtl_altitude_m, last.z);
  if (rtl_altitude_m) *rtl_altitude_m = rtl;
  std::vector<Vec3> ret = {last, {last.x, last.y, rtl}};
  for (const Vec2& c : f.legs.inbound) ret.push_back({c.x, c.y, rtl});
  ret.push_back({f.landing.x, f.landing.y, rtl});
  return ret;
}

}  // namespace sarbench
