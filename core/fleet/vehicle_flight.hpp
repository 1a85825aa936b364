#pragma once
// One fleet vehicle's flight, timed with the kinematic model: where it
// takes off and lands, what it flies, and the timing. A fleet is a list of
// them on a common clock (all take off at time 0). Battery sorties can
// later replace `timing` by the split flight of the same path.
#include <cstddef>
#include <optional>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/kinematics/mission_timing.hpp"

namespace sarbench {

struct VehicleFlight {
  Vec2 base;                         // takeoff and landing point
  std::vector<Vec3> path;            // waypoints at mission altitude
  MissionTiming timing;
  std::optional<double> angle_deg;   // the direction its pattern flew (directional patterns)
};

struct FleetTimes {
  double makespan_s = 0.0;           // until the last vehicle has landed
  double sum_flight_time_s = 0.0;    // every vehicle's flight time added
  std::size_t last = 0;              // the vehicle that lands last (first on ties)
};

// Over each vehicle's timing, in vehicle order.
inline FleetTimes fleet_times(const std::vector<MissionTiming>& timings) {
  FleetTimes f;
  for (std::size_t k = 0; k < timings.size(); ++k) {
    const double t = timings[k].flight_time_s;
    f.sum_flight_time_s += t;
    if (k == 0 || t > f.makespan_s) f.makespan_s = t, f.last = k;
  }
  return f;
}

inline FleetTimes fleet_times(const std::vector<VehicleFlight>& flights) {
  std::vector<MissionTiming> timings;
  for (const VehicleFlight& v : flights) timings.push_back(v.timing);
  return fleet_times(timings);
}

}  // namespace sarbench
