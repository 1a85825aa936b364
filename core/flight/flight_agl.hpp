#pragma once
// A flight's height above the ground over an elevation model: along the
// outbound leg and the pattern (from the takeoff point at altitude), and
// along the return (the climb to the RTL altitude over the last waypoint,
// the cruise home at it); the takeoff and the landing descent aside.
#include "core/flight/flight.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/terrain/terrain_following.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

struct FlightAgl {
  AglRange mission;   // takeoff point at altitude -> last waypoint
  AglRange ret;       // last waypoint -> over the landing point at the RTL altitude
  double rtl_altitude_m = 0.0;  // above the takeoff point
  AglRange whole() const {
    AglRange w = mission;
    w.add(ret);
    return w;
  }
};

// The return as flown (time_mission): from the last waypoint the climb to
// the RTL altitude (if it is lower), then round the zones at it to over
// the landing point; the landing descent aside. Heights above the takeoff
// point; `rtl_altitude_m` receives the altitude flown.
std::vector<Vec3> return_path(const Flight& flight, const VehicleProfile& profile, double* rtl_altitude_m = nullptr);

// Heights relative to the takeoff point's ground, as the flight's are.
FlightAgl flight_agl(const Flight& flight, const VehicleProfile& profile, const TerrainGrid& grid);

}  // namespace sarbench
