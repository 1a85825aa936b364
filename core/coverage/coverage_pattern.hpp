#pragma once
// The interface every area-coverage pattern implements (thesis chapter 4.1,
// Appendix B; IAMSAR patterns). A pattern is a pure function of the request
// and its declared parameters, returning waypoints in the region's local
// frame. Coverage model: the sensor footprint is a square of side
// `sweep_width` centred under the vehicle and aligned with its heading.
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/path/waypoints.hpp"
#include "core/region/search_area.hpp"

namespace sarbench {

struct ProbabilityGrid;
struct FlightConditions;

struct CoverageRequest {
  const SearchArea& area;
  double sweep_width = 0.0;
  double altitude = 0.0;
  // Direction of the search legs, degrees counter-clockwise from east;
  // unset: the pattern's own choice (the long side for a parallel track).
  std::optional<double> direction_deg;
  // Centre of a datum search (sector, expanding square); unset: the
  // pattern's default (default_datum).
  std::optional<Vec2> datum;
  // Experiments with a target: the prior (core/search/probability_grid.hpp;
  // patterns that need it say so in their entry) and the search budget, as
  // the length of the flown path from home (0: none). Patterns that ignore
  // them are cut to the budget after planning.
  const ProbabilityGrid* prior = nullptr;
  double budget_m = 0.0;
  // Where the flight starts (at mission altitude after the takeoff); unset:
  // the area's centroid.
  std::optional<Vec2> home = std::nullopt;
  // How far past each end of a search track to fly before turning, so
  // that the vehicle enters the next track at speed (QGroundControl's
  // Survey "turnaround distance"); 0: turn at the track's end. Patterns
  // that fly tracks say in their entry whether they honour it.
  double turnaround_m = 0.0;
  // The whole area when `area` is a fleet vehicle's part of it: where the
  // vehicle may fly between the pieces of its part (null: `area` itself).
  const SearchArea* whole_area = nullptr;
  // The flight the plan is for (core/flight/flight.hpp: speed, vehicle,
  // wind; set by the vehicle's flight planner, null elsewhere) and a
  // flight-time budget (the mission time from takeoff, s; 0: none), of
  // which budget_m is the distance the mission speed covers. In wind the
  // prior-aware patterns plan by the legs' ground time unless the budget
  // is a path length (core/coverage/leg_clock.hpp), and fit the flight
  // time (core/coverage/prior_planning.hpp).
  const FlightConditions* flight = nullptr;
  double budget_s = 0.0;
  // The area's one region. Full-coverage patterns plan a multi-part area
  // one part at a time (part_by_part, through make_pattern) and never see
  // more; reaching one here is a wiring error, not a silent first part.
  const Region& region() const {
    if (!area.more_parts.empty())
      throw std::invalid_argument("a multi-part area reached a one-part pattern (make it with make_pattern)");
    return area.region;
  }
};

// A plan with its search tracks marked: search[k] tells whether the
// segment from waypoints[k] to waypoints[k + 1] is part of a search track
// (where a camera triggers), not a turn, a turnaround or a transit
// between tracks. Empty: the pattern does not tell them apart.
struct TrackedPlan {
  Waypoints waypoints;
  std::vector<bool> search;
};

class CoveragePattern {
 public:
  virtual ~CoveragePattern() = default;
  // Throws std::invalid_argument when the pattern cannot be flown over the
  // request (a sweep width wider than the region, a region shape the
  // pattern does not handle).
  virtual Waypoints plan(const CoverageRequest& request) const = 0;
  // The same plan with its search tracks marked. A pattern that does not
  // override it does not tell its tracks apart (search empty).
  virtual TrackedPlan plan_tracks(const CoverageRequest& request) const { return {plan(request), {}}; }
};

}  // namespace sarbench
