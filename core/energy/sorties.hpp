#pragma once
// Battery sorties: a mission that would land with less than the reserve is
// split. The vehicle flies the pattern while it can still reach its nearest
// base with the reserve left, leaves it at the last such point, lands there,
// swaps the battery, flies back to where it stopped and continues. Transits
// fly round the no-fly zones (core/path/transit.hpp).
#include <limits>
#include <string>
#include <vector>

#include "core/energy/flight_energy.hpp"
#include "core/region/region.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

struct Sortie {
  Vec2 takeoff, landing;         // ground points: home or a base, then a base
  std::vector<Vec3> waypoints;   // its piece of the pattern, from the resume point to the stop point
  // Corners takeoff -> first waypoint (with their heights when the transit
  // follows the terrain), last waypoint -> landing; over an elevation
  // model the takeoff's and the landing's ground (ground_z, landing_z).
  // Heights are above the ground at the plan's home, as the pattern's.
  HomeLegs legs;
  double pattern_from_m = 0.0, pattern_to_m = 0.0;  // the piece, as distances along the pattern
  FlightFigures flight;          // its time and energy (fly_mission)
};

struct SortiePlan {
  // False when a sortie could not make progress (the battery cannot reach
  // the pattern's next point from the base and return with the reserve):
  // `sorties` then holds those flown before, `problem` says where.
  bool complete = true;
  std::string problem;
  // The whole mission as one flight (home to the nearest base), whatever the battery.
  double whole_energy_j = 0.0, whole_flight_time_s = 0.0;
  std::vector<Sortie> sorties;
  double total_time_s = 0.0;  // every flight plus a swap between consecutive ones
  double flight_time_s = 0.0; // the flights alone
  double transit_m = 0.0;     // the legs between ground points and the pattern
  double energy_j = 0.0;
  double energy_wh() const { return energy_j / 3600.0; }
  double mean_power_w() const { return flight_time_s > 0.0 ? energy_j / flight_time_s : 0.0; }
  // Appends a sortie and adds its figures.
  void add(Sortie s) {
    flight_time_s += s.flight.timing.flight_time_s;
    transit_m += s.flight.transit_m;
    energy_j += s.flight.energy_j();
    sorties.push_back(std::move(s));
  }
  // The flights plus a battery swap between consecutive ones.
  void close(double swap_time_s) {
    if (!sorties.empty()) total_time_s = flight_time_s + swap_time_s * static_cast<double>(sorties.size() - 1);
  }
};

// What to split: the pattern (`waypoints` at mission altitude, flown at
// `mission_speed`) from `home`, landing at the nearest of `bases` (by the
// route round the zones; empty: home only).
struct SortieRequest {
  Vec2 home;
  const std::vector<Vec3>* waypoints = nullptr;
  double mission_speed = 0.0;
  const VehicleProfile* profile = nullptr;
  std::vector<Vec2> bases;
  const std::vector<Ring>* keep_out = nullptr;  // none when null
  const HomeLegs* home_legs = nullptr;  // the whole flight's legs from and to home, when already found
  Vec2 wind{};                          // the air's velocity (calm: zero)
  // Over an elevation model (null or flat: flat ground): every base stands
  // on its own ground, heights stay above the ground at `home` (the
  // waypoints' frame), and with `follow_agl_m` (altitude_ref terrain) each
  // transit from a base to the pattern follows the ground at that height
  // within `follow_tolerance_m` (core/terrain/terrain_following.hpp); NaN:
  // the transit flies level at the pattern's altitude.
  const TerrainGrid* ground = nullptr;
  double follow_agl_m = std::numeric_limits<double>::quiet_NaN();
  double follow_tolerance_m = 5.0;
};

// The base nearest to `p` by the route round the zones, and that route's corners.
struct BaseRoute {
  Vec2 base;
  std::vector<Vec2> corners;
  double length_m = 0.0;
};
BaseRoute nearest_base(Vec2 p, const std::vector<Vec2>& bases, const std::vector<Ring>& keep_out);

// A terrain-following transit ends over its resume point at the trial's
// height above the ground and, when the pattern is further off it than
// this there, moves vertically onto the pattern.
inline constexpr double kResumeStep_m = 1e-6;

// The ground at `p` in the heights of a flight from `home` (0 without a
// model or on a flat one).
double ground_z_at(const TerrainGrid* ground, Vec2 home, Vec2 p);

// Splits the mission into sorties; one sortie (the whole mission, landing
// at the nearest base) when the battery suffices. `single`, when given, is
// that whole flight already flown (fly_mission from home to the nearest
// base): it is not flown again. A sortie that cannot make progress ends the
// plan incomplete (SortiePlan::complete).
SortiePlan plan_sorties(const SortieRequest& request, const FlightFigures* single = nullptr);

// Whether `flight` (one whole flight) lands with the reserve left: then it
// is the plan's one sortie, and a caller that has its figures need not
// build the plan.
inline bool fits_one_battery(const FlightFigures& flight, const VehicleProfile& profile) {
  return flight.energy_j() <= profile.battery_wh * 3600.0 * (1.0 - profile.reserve_pct / 100.0);
}

}  // namespace sarbench
