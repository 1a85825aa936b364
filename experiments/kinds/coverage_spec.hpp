#pragma once
// The coverage kind's spec, split by job: reading the experiment into typed
// recipes (coverage_reader.cpp), planning and flying a trial through core/
// (coverage_kind.cpp: it only orchestrates), and writing its row
// (coverage_row.cpp).
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/coverage/direction_objective.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/terrain/sensor_scale.hpp"
#include "experiments/kinds/coverage_kind.hpp"
#include "experiments/kinds/shared_plans.hpp"
#include "experiments/kinds/sweep_axes.hpp"

namespace sarbench {

// What a trial flies, before the search figures: a pure function of the
// trial's parameters (not of its seed). One flight per fleet vehicle.
struct CoveragePlan {
  std::vector<VehicleFlight> flights;
  std::uint64_t config_key = 0;
  double plan_ms = 0.0;
  CoverageFigures cover;               // of all the flights together
  // Over a terrain model that is not flat: per vehicle, how its sensor's
  // size follows the height above the ground along path() (empty: the
  // nominal size everywhere, the flat world's figures).
  std::vector<SensorScale> scales;
  std::vector<double> lengths_m;       // per vehicle
  double length_m = 0.0;               // the fleet's total
  std::int64_t turns = 0;              // the fleet's total
  std::vector<VehicleFigures> figures;  // per vehicle, for config_key's speed and profile
};

using FleetFigures = std::vector<VehicleFigures>;

class CoverageSpec final : public KindSpec {
 public:
  // `routes`: the fixed routes (imported missions) each region flies too.
  CoverageSpec(const JsonReader& e, const KindContext& context, const ExperimentKind& kind = coverage_kind(),
               const RoutesForRegion* routes = nullptr);

  const ExperimentKind& kind() const override { return *kind_; }
  std::vector<SweepAxisInfo> axes() const override { return axis_infos(axes_); }
  void decode(const std::vector<std::uint64_t>& digits, Trial& t) const override;
  void fill_identity(const Trial& t, ResultRow& row) const override;
  void run(const Trial& t, const RunFlags& flags, ResultRow& row) const override;
  std::vector<Column> metric_columns() const override;
  SummaryStyle summary() const override;
  // A worker process for trials of a plugin's pattern (not known to be
  // safe) and for experiments with a time or memory limit (only a process
  // can be stopped); the built-ins run on the runner's threads.
  TrialIsolation isolation(const Trial& t) const override;

 private:
  // coverage_reader.cpp
  void read_fleet(const JsonReader& f);
  VehicleSpec presets_spec() const;
  void build_axes(bool with_routes);
  void warn_small_parts(const std::string& file, std::vector<std::string>& warnings) const;
  // coverage_kind.cpp
  static FlightConditions conditions(const VehicleProfile& profile, const CoverageRecipe& r);
  // Each vehicle's profile: the trial's, or a mixed fleet's presets with the
  // experiment's overridden parameters at this trial's values.
  std::vector<VehicleProfile> vehicle_profiles(const Trial& t, const CoverageRecipe& r) const;
  VehicleFlight plan_flight(const CoverageRecipe& r, const SearchArea& area, Vec2 base,
                            std::optional<Vec2> datum, const FlightConditions& conditions,
                            double budget_share = 1.0) const;
  void check_fleet_budget(const JsonReader& at) const;
  void check_fixed_wing_patterns(const JsonReader& patterns) const;
  std::shared_ptr<const CoveragePlan> plan_trial(const Trial& t, const CoverageRecipe& r) const;
  std::shared_ptr<const CoveragePlan> planned(const Trial& t, const CoverageRecipe& r) const;
  std::shared_ptr<const FleetFigures> figures_for(const Trial& t, const CoverageRecipe& r,
                                                  const CoveragePlan& plan) const;
  // coverage_row.cpp
  void fill_flight_columns(const Trial& t, const CoverageRecipe& r, const CoveragePlan& plan,
                           const FleetFigures& figures, ResultRow& row) const;
  void fill_terrain_columns(const Trial& t, const CoverageRecipe& r, const std::vector<VehicleFlight>& flights,
                            const FleetFigures& figures,
                            ResultRow& row) const;
  void fill_search_figures(const Trial& t, const CoverageRecipe& r, const std::vector<VehicleFlight>& flights,
                           const FleetFigures& figures, const RunFlags& flags, ResultRow& row) const;

  const ExperimentKind* kind_;
  std::uint64_t scenario_seed_;
  std::string experiment_;
  VehicleSpec vehicle_;
  std::vector<VehicleProfile> presets_;  // every preset a trial flies: vehicle_.bases, then a mixed fleet's
  std::vector<std::shared_ptr<const CoverageRegion>> regions_;
  std::vector<double> sweep_width_m_, altitude_m_, speed_m_s_;
  std::optional<CameraSpec> camera_;  // instead of sweep_width_m
  std::vector<SweepAngle> sweep_angles_;
  const DirectionObjective* objective_ = nullptr;  // "best"'s (flight_time unless given)
  std::optional<Vec2> datum_;
  void read_wind(const JsonReader& w);
  void check_headway(const JsonReader& wind_speed) const;
  double turnaround_m_ = 0.0;  // flown past each track end (lawnmowers)
  std::vector<double> wind_speed_m_s_{0.0}, wind_from_deg_{0.0};  // sweep axes
  std::vector<AlgorithmSpec> patterns_;
  // Per region: its fixed routes, and the region as each route sees it
  // (the route's home; the area, origin and target are the region's).
  std::vector<std::vector<std::shared_ptr<const FixedRoute>>> routes_;
  std::vector<std::vector<std::shared_ptr<const CoverageRegion>>> route_regions_;
  std::vector<Axis<CoverageRecipe>> axes_;
  std::optional<TargetSpec> target_;
  std::vector<std::shared_ptr<const RegionTarget>> region_targets_;  // per region, with a target
  std::optional<Budget> budget_;
  double time_limit_s_ = 0.0, memory_limit_mb_ = 0.0;  // 0: none
  bool fleet_ = false;  // a "fleet" key: its axes are swept (none: one vehicle, seeds as before)
  std::vector<std::int64_t> fleet_vehicles_ = {1};
  // Per fleet.vehicles value: a mixed fleet's presets, or null (N of the trial's vehicle).
  std::vector<std::shared_ptr<const std::vector<std::string>>> fleet_mixes_ = {nullptr};
  std::vector<PartitionMethod> fleet_partitions_ = {PartitionMethod::strips};
  std::size_t speed_axis_ = 0, patterns_axis_ = 0;  // [speed, patterns): axes the waypoints do not read
  bool plans_repeat_ = false;                        // those axes hold more than one trial
  SharedPlans<CoveragePlan> plans_;
  SharedPlans<FleetFigures> flown_;  // a shared plan's figures at other speeds and profiles
  std::vector<std::vector<Vec2>> bases_;  // per region; empty: home
  AltitudeRef altitude_ref_ = AltitudeRef::home;
  double terrain_tolerance_m_ = 5.0;
  bool occlusion_ = false;  // "occlusion": true (core/coverage/occluded_coverage.hpp)
  void read_altitude_ref(const JsonReader& e);
};

}  // namespace sarbench
