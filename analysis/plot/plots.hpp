#pragma once
// `sarbench plot`: SVG figures written by sarbench itself (no plotting
// library), deterministic byte for byte: fixed number formatting, no
// timestamps, elements in data order.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/results_set.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/mission/mission.hpp"
#include "core/region/region.hpp"
#include "core/region/search_area.hpp"
#include "core/search/probability_grid.hpp"
#include "core/terrain/terrain_grid.hpp"
#include "core/world/world.hpp"

namespace sarbench {

// What a trial plot draws besides the saved path: the trial's inputs,
// rebuilt by the caller from the manifest's scenario.
struct CoverageScene {
  Region region;
  std::vector<Region> more_parts;  // the other parts of a multi-part area
  std::vector<Ring> no_fly;  // as given (drawn hatched)
  std::vector<Ring> keep_out;  // inflated by the margin: the legs home fly round these
  std::string region_name;
  Vec2 home{};
  double sweep_width_m = 0.0;
  std::string algorithm;
  std::string origin;  // "47.39774 N, 8.54559 E" for geographic areas, else empty
  std::vector<Vec2> vehicle_bases;  // a fleet's: where each vehicle takes off (empty: home)
  std::shared_ptr<const ProbabilityGrid> prior;  // the target's grid, drawn under the path (none: no target)
  // Per vehicle, its battery sorties as flown (takeoff, waypoints, legs,
  // landing base); a vehicle with none flies once. Each is drawn in its
  // own shade, the base swaps between them marked.
  std::vector<std::vector<FlownPlan>> sorties;
  // The region's elevation model, drawn as a hillshade with contour lines
  // under the area (none: flat, or `--no-terrain`).
  std::shared_ptr<const TerrainGrid> terrain;
  // Per vehicle, whether its path's turns are flown arcs sampled in short
  // chords (a plane's or a VTOL's): drawn as arcs, not a mark per sample.
  std::vector<bool> flies_arcs;
};
// What `plot profile` draws of a coverage trial over an elevation model:
// each vehicle's flight in its parts, heights above its takeoff point's
// ground (as the flight's are), and the model.
struct ProfileFlight {
  enum class Part { takeoff, outbound, pattern, ret, landing };
  struct Piece {
    Part part;
    std::vector<Vec3> points;  // consecutive pieces share their end point
  };
  std::string label;           // "vehicle 2"; empty for one vehicle
  double ground_ref_m = 0.0;   // the takeoff point's ground (AMSL): z = 0
  double rtl_altitude_m = 0.0; // the return's, above the takeoff point
  std::vector<Piece> pieces;   // in flight order
};
struct ProfileScene {
  std::shared_ptr<const TerrainGrid> terrain;
  std::vector<ProfileFlight> flights;
  std::string algorithm, region_name;
  std::string altitude_text;   // "40 m above the terrain (tolerance 5 m)"
  double min_clearance_m = 0.0;
};
struct ReachScene {
  WorldSpec world;
  Vec3 start{}, goal{};
  double goal_tolerance_m = 0.0;
  std::string algorithm;
  std::string params;
  std::uint64_t seed_index = 0;
};

struct PlotSize {
  int width = 800;
  int height = 500;
  // Maps (plot coverage): the height follows the area's aspect ratio at
  // this width unless a height was asked for.
  bool height_given = false;
};

// A coverage trial's path over its region (needs DIR/paths/<trial>.csv).
// `footprint`: also the area the square footprint sweeps along the path
// (the coverage model of coverage_ratio), shaded.
std::string plot_coverage_svg(const ResultsSet& set, std::uint64_t trial, const CoverageScene& scene, PlotSize size,
                              bool footprint = false);
// Ground and flight height (AMSL) against the distance along the ground
// track, one panel per vehicle: the ground filled, the flight's parts in
// their colours, ground + min_clearance_m dashed, the lowest point above
// the ground (takeoff and landing aside) marked.
std::string plot_profile_svg(const ResultsSet& set, std::uint64_t trial, const ProfileScene& scene, PlotSize size);
// A reach trial: obstacles, tree (DIR/trees/<trial>.csv, optional) and path,
// top (x-y) and side (x-z) views.
std::string plot_reach_svg(const ResultsSet& set, std::uint64_t trial, const ReachScene& scene, PlotSize size);
// Box plots of a metric over the successful trials, one box per group.
std::string plot_box_svg(const std::vector<ResultsSet>& sets, const std::string& metric,
                         const std::optional<std::vector<std::string>>& by, PlotSize size);
// Cumulative success rate against a metric (iterations or plan_time_ms),
// one curve per group (planner); failed trials count in the denominator.
std::string plot_success_svg(const std::vector<ResultsSet>& sets, const std::string& x_metric, bool log_x,
                             PlotSize size);

}  // namespace sarbench

namespace sarbench {
// POS against time since takeoff, one curve per algorithm: the mean over
// its trials of each trial's POS curve (DIR/curves/<trial>.csv, from
// `run --save-curves`), on a common grid of the x axis. x: "time" (since takeoff, s) or "distance" (flown, m or km: SAREnv's
// budgets are distances).
// Groups: the report's (one per experiment, algorithm and varying
// parameter), or `by`.
std::string plot_pos_svg(const std::vector<ResultsSet>& sets, PlotSize size, const std::string& x = "time",
                         const std::optional<std::vector<std::string>>& by = std::nullopt);

// Optimising reach trials' progress (DIR/progress/<trial>.csv): the median
// best cost against planning time per group, its interquartile band, and
// below it the share of the group's trials holding a path. `cost`:
// "length", "flight_time", or "" (flight time when every trial minimised
// it, else length). Groups as plot_pos_svg's.
std::string plot_progress_svg(const std::vector<ResultsSet>& sets, PlotSize size, const std::string& cost = "",
                              const std::optional<std::vector<std::string>>& by = std::nullopt);

// A vehicle profile's energy per metre against speed (0 - max_speed) with
// its minimum and Di Franco & Buttazzo's measured Iris curve.
std::string plot_energy_curve_svg(const VehicleProfile& profile, double max_speed, PlotSize size);
}  // namespace sarbench
