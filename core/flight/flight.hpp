#pragma once
// One vehicle's flight, built once and read by everything that needs it:
// the takeoff to the pattern's altitude, the leg to the first waypoint
// round the no-fly zones, the pattern, the return round the zones at the
// RTL altitude, the descent and the landing, timed by the kinematic model.
// Its times, its energy, a budget's cut, the sortie split, the search
// timeline and the drawn paths all read this object, so a detour on a home
// leg counts in each of them alike. A new vehicle type or ground changes
// how a Flight is flown, not its readers.
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/energy/flight_energy.hpp"
#include "core/energy/power_model.hpp"
#include "core/flight/timed_path.hpp"
#include "core/geometry/vec.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/region/region.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

// What a flight is flown in: the pattern's speed, the vehicle, the zones
// its home legs keep out of (none when null), the wind (the air's
// velocity, m/s; zero: calm) and, when its energy is wanted, the
// vehicle's power model in that wind (the same pass then integrates it;
// its wind() is `wind`).
// Not stored in a Flight: a plan flown at other speeds or by another
// vehicle is the same Flight flown again (refly).
// Terrain following (altitude_ref "terrain"): the flight's outbound leg and
// pattern at `agl_m` above the model's ground, within `tolerance_m`
// (core/terrain/terrain_following.hpp); the return flies as PX4's does, at
// the RTL altitude above the takeoff point.
struct TerrainFollow {
  const TerrainGrid* grid = nullptr;
  double agl_m = 0.0;
  double tolerance_m = 5.0;
};

struct FlightConditions {
  double speed_m_s = 0.0;
  const VehicleProfile* profile = nullptr;
  const std::vector<Ring>* zones = nullptr;
  const PowerModel* power = nullptr;
  const TerrainFollow* terrain = nullptr;  // null: the waypoints' own heights
  Vec2 wind{};
  // The elevation model the ground points (home, bases) stand on: a
  // battery sortie takes off and lands on its base's own ground (null: flat).
  const TerrainGrid* ground = nullptr;
  FlightConditions timing_only() const { return {speed_m_s, profile, zones, nullptr, terrain, wind, ground}; }
};

struct Flight {
  Vec2 takeoff{}, landing{};     // ground points
  std::vector<Vec3> waypoints;   // the pattern, at mission altitude (their z)
  HomeLegs legs;                 // corners takeoff -> first waypoint, last waypoint -> landing
  MissionTiming timing;          // rtl_* and flight_time_s: the return to `landing`
  // Flown with a power model: its energy, from the pass that timed it
  // (energy->timing is `timing`).
  std::optional<FlightFigures> energy;
  // Terrain following adds vertices: for each segment of `waypoints`, the
  // segment of the planned pattern it lies on (empty: one to one).
  std::vector<std::uint32_t> pattern_leg;
  bool empty() const { return waypoints.empty(); }
  // What the mission time times: the takeoff point at altitude, the
  // outbound corners, the waypoints.
  std::vector<Vec3> outbound_and_pattern() const;
};

// Flies `waypoints` from `takeoff`, returning to `landing`; the home legs
// are found once, here, and with conditions.terrain the outbound leg and
// the pattern are lifted over the ground (the takeoff point's ground is
// z = 0). `takeoff_z`: the height the takeoff climbs to before the
// flight goes on to its first waypoint (NaN: that waypoint's; terrain
// following sets its own). Throws std::invalid_argument where the model
// has no data.
Flight fly(Vec2 takeoff, std::vector<Vec3> waypoints, Vec2 landing, const FlightConditions& conditions,
           double takeoff_z = std::numeric_limits<double>::quiet_NaN());

// The same path and legs flown at another speed or by another vehicle.
Flight refly(const Flight& flight, const FlightConditions& conditions);

// Its energy: the same pieces the timing flies, each integrated with the
// power model (timing equal to flight.timing to the last bit), in a pass
// of its own (a flight flown with conditions.power has it: Flight::energy).
FlightFigures flight_figures(const Flight& flight, const PowerModel& model, const FlightConditions& conditions);

// A budget's cut of the flight: it flies on until the flown path from the
// takeoff point at altitude (outbound detour included) is `max_length_m`
// long, or until its mission time (takeoff, outbound, pattern to a stop at
// the cut) is `max_time_s` (to 1 mm of path); the return then flies from
// the cut point. Unchanged when it fits. A time cut that does not leave
// even the takeoff is an empty flight.
Flight cut_to_length(const Flight& flight, double max_length_m, const FlightConditions& conditions);
Flight cut_to_mission_time(const Flight& flight, double max_time_s, const FlightConditions& conditions);

// The part of the flight that searches, on the mission clock: from the
// takeoff point at altitude along the outbound leg (round the zones) and
// the pattern; times count from the takeoff on the ground.
TimedPath search_path(const Flight& flight, const FlightConditions& conditions);

}  // namespace sarbench
