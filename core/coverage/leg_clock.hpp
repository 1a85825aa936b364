#pragma once
// The clock a prior-aware pattern plans by in wind: a straight leg costs its
// ground time in the steady wind, counted in the metres the vehicle covers
// in that time in still air (its calm ground speed x the time). The budget
// (the distance the mission speed covers in a flight-time budget) and the
// mass-per-metre rates keep their units, and a leg into the wind costs
// more than its length, one with it less.
#include <optional>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/path/waypoints.hpp"

namespace sarbench {

struct CoverageRequest;

class LegClock {
 public:
  // `speed`: the ground speed in still air (flown_speed). A plane holds it
  // as its airspeed and crabs (the wind triangle); a multirotor holds it
  // over the ground unless the airspeed that needs would pass
  // `max_airspeed` (core/kinematics/speed_profile.hpp: wind_speed_cap).
  LegClock(Vec2 wind, double speed, bool plane, double max_airspeed);
  // The cost of a metre flown along the unit direction `dir`: speed over
  // the ground speed there (infinite where it makes no headway).
  double per_metre(Vec2 dir) const;
  // The cost of the straight leg a -> b (0 when a == b).
  double cost(Vec2 a, Vec2 b) const;
  // Of a polyline from `start` through `points`.
  double cost(Vec2 start, const Waypoints& points) const;

 private:
  Vec2 wind_;
  double speed_, max_airspeed_;
  bool plane_;
};

// The clock a request is planned by: its flight's wind when that is not
// calm and the budget is not a path length (request.flight set, budget_s
// or no budget); none otherwise, and the patterns plan by length as in
// still air.
std::optional<LegClock> planning_clock(const CoverageRequest& request);

// `points` up to where the polyline from `start` has cost `budget` on the
// clock, the cut point last (a leg's cost grows linearly along it).
Waypoints cut_to_cost(Vec2 start, const Waypoints& points, double budget, const LegClock& clock);

}  // namespace sarbench
