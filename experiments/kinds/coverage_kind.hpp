#pragma once
// Coverage experiments: regions x sweep widths x altitudes x speeds x
// vehicle x pattern configurations x seeds. A trial generates its pattern,
// times it with the kinematic model and measures the swept coverage.
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include <optional>

#include "core/coverage/camera.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/fleet/area_partition.hpp"
#include "core/flight/flight.hpp"
#include "core/region/search_area.hpp"
#include "core/terrain/terrain_grid.hpp"
#include "experiments/kinds/experiment_kind.hpp"
#include "experiments/kinds/target_spec.hpp"

namespace sarbench {

// One region of the sweep (one length x breadth of a `regions` entry, or
// one polygon, circle or file area with its no-fly zones).
struct CoverageRegion {
  std::string name;
  SearchArea area;
  Vec2 home;
  std::string home_label;  // "A".."D", "centre" or "(x,y)"
  double length_m = 0.0, breadth_m = 0.0;  // the rectangle, or the area's bounding box
  // The geodetic origin of the local frame the area is in (geographic
  // areas: the scenario's origin, or the area's own centroid).
  std::optional<GeoPoint> origin;
  std::string pointer;  // its `regions` entry in the scenario (JSON pointer), for warnings
  // Its elevation model (the region's "terrain", else the scenario's); null: flat.
  std::shared_ptr<const TerrainGrid> terrain;
};

// How a trial chooses the direction of its search legs.
struct SweepAngle {
  std::optional<double> degrees;  // unset: the pattern's own (long side), or "best"
  bool best = false;
};

// A route flown as given in place of a planned pattern: an imported
// mission (experiments/kinds/mission_kind.cpp) in one region's local frame.
struct FixedRoute {
  std::string name;             // the trial's algorithm: the mission's file name
  Vec2 home;                    // where it takes off and returns to (the mission's home)
  std::vector<Vec3> waypoints;  // navigation points, z above home
  double speed_m_s = 0.0;       // the speed it flies at
  double takeoff_z = std::numeric_limits<double>::quiet_NaN();  // its takeoff's height (NaN: the first point's)
};

// What altitude_m is measured from: the home's ground (today's frame), the
// ground under the vehicle (terrain following), or mean sea level.
enum class AltitudeRef { home, terrain, amsl };

struct CoverageRecipe final : TrialRecipe {
  std::shared_ptr<const CoverageRegion> region;
  SweepAngle sweep_angle;
  std::optional<CameraSpec> camera;  // when set, sweep_width_m follows from it and the altitude
  double sweep_width_m = 0.0;
  double altitude_m = 0.0;
  double speed_m_s = 0.0;
  // A steady wind: its speed and the direction it blows from, degrees
  // clockwise from north (0: calm).
  double wind_speed_m_s = 0.0;
  double wind_from_deg = 0.0;
  Vec2 wind() const;  // the air's velocity over the ground (east, north)
  const PatternEntry* pattern = nullptr;  // null when `route` is flown
  ParamValues pattern_params;  // complete, validated when the scenario was read
  std::shared_ptr<const FixedRoute> route;  // an imported mission (its region's home is the mission's)
  std::shared_ptr<const RegionTarget> target;  // the experiment's target on this region, or none
  const Budget* budget = nullptr;              // the experiment's budget, or none
  std::size_t vehicles = 1;                    // the fleet's size (1: no partition)
  // A mixed fleet: each vehicle's preset (fleet.vehicles as profile names);
  // null: every vehicle is the trial's.
  std::shared_ptr<const std::vector<std::string>> fleet_mix;
  PartitionMethod partition = PartitionMethod::strips;
  // Which trials fly the same plan: equal plan keys share the waypoints and
  // coverage figures; equal config keys (all but the seed) the timing too.
  std::uint64_t plan_key = 0;
  std::uint64_t config_key = 0;
  const std::vector<Vec2>* bases = nullptr;    // the experiment's bases on this region; none: home
  AltitudeRef altitude_ref = AltitudeRef::home;
  double above_home_m = 0.0;  // the mission height above the home's ground (altitude_m but for "amsl")
  TerrainFollow follow;  // altitude_ref terrain: the region's model, altitude_m, the tolerance
};

// Each vehicle's profile in a coverage trial: the trial's own
// (`trial_profile`), or a mixed fleet's presets with the experiment's
// overridden parameters (`vehicle.overrides`) at the trial's values.
std::vector<VehicleProfile> vehicle_profiles(const VehicleProfile& trial_profile, const CoverageRecipe& r,
                                             const VehicleSpec& vehicle);

// The routes an experiment flies in a region beside its patterns (the
// mission kind's imported missions in that region's local frame); fails
// through the reader.
using RoutesForRegion = std::function<std::vector<std::shared_ptr<const FixedRoute>>(const CoverageRegion&)>;

// A coverage experiment whose trials also fly fixed routes: `patterns`,
// `altitude_m` and `speed_m_s` become optional (required together), one
// value each, and every route of a region is one more value of the
// patterns axis. The spec reports `kind` as its kind.
std::shared_ptr<const KindSpec> parse_coverage_with_routes(const JsonReader& e, const KindContext& context,
                                                           const ExperimentKind& kind, const RoutesForRegion& routes);

}  // namespace sarbench
