#pragma once
// A flight's height above the ground over an elevation model: along the
// outbound leg and the pattern (from the takeoff point at altitude), and
// along the return (the climb to the RTL altitude over the last waypoint,
// the cruise home at it); the takeoff and the landing descent aside.
#include <limits>

#include "core/energy/sorties.hpp"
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

// `ref`: the ground the flight's heights are measured from (NaN: its
// takeoff point's, as a single flight's are; a later battery sortie's are
// the first takeoff point's).
FlightAgl flight_agl(const Flight& flight, const VehicleProfile& profile, const TerrainGrid& grid,
                     double ref = std::numeric_limits<double>::quiet_NaN());

// A battery sortie as a flight (its transit from its base, its piece, its
// return to its landing base), heights above the ground at the plan's home.
Flight sortie_flight(const Sortie& sortie);
// Its height above the ground, transits included; `ref` the ground at the
// plan's home.
inline FlightAgl sortie_agl(const Sortie& sortie, const VehicleProfile& profile, const TerrainGrid& grid, double ref) {
  return flight_agl(sortie_flight(sortie), profile, grid, ref);
}

}  // namespace sarbench
