// Coverage experiments (kind "coverage"): the kind only orchestrates. A
// trial's recipe (coverage_reader.cpp) is planned and flown by core/ (one
// vehicle's flight: core/fleet/vehicle_flight.hpp; a fleet's parts:
// core/fleet/area_partition.hpp), and its row written by coverage_row.cpp.
#include <bit>
#include <cmath>
#include <numbers>
#include <chrono>
#include <stdexcept>
#include <string>

#include "core/geometry/path_metrics.hpp"
#include "core/coverage/occluded_coverage.hpp"
#include "core/coverage/terrain_coverage.hpp"
#include "core/random/fnv1a.hpp"
#include "core/terrain/sensor_scale.hpp"
#include "experiments/kinds/coverage_spec.hpp"

namespace sarbench {

void CoverageSpec::decode(const std::vector<std::uint64_t>& digits, Trial& t) const {
  auto recipe = std::make_shared<CoverageRecipe>();
  apply_axes(axes_, digits, *recipe, t);
  recipe->altitude_ref = altitude_ref_;
  if (altitude_ref_ == AltitudeRef::terrain)
    recipe->follow = {recipe->region->terrain.get(), recipe->altitude_m, terrain_tolerance_m_};
  // The camera's height: above sea level less the home's ground for "amsl".
  recipe->above_home_m = altitude_ref_ == AltitudeRef::amsl && recipe->region->terrain
                             ? recipe->altitude_m - recipe->region->terrain->height(recipe->region->home)
                             : recipe->altitude_m;
  if (recipe->camera) recipe->sweep_width_m = camera_footprint(*recipe->camera, recipe->above_home_m).sweep_width_m;
  // Seed from identity: scenario seed, names and parameter values. Adding
  // a pattern or a sweep value elsewhere leaves this trial's seed unchanged.
  std::uint64_t h = hash_combine(scenario_seed_, fnv1a(experiment_));
  h = hash_combine(h, fnv1a(recipe->region->name));
  for (double v : {recipe->region->length_m, recipe->region->breadth_m, recipe->sweep_width_m, recipe->altitude_m,
                   recipe->speed_m_s})
    h = hash_combine(h, std::bit_cast<std::uint64_t>(v));
  h = hash_combine(h, fnv1a(t.params));
  h = hash_combine(h, fnv1a(t.algorithm));
  // A given sweep direction is part of the identity (none keeps the seeds
  // of scenarios written before directions existed).
  if (recipe->sweep_angle.best) h = hash_combine(h, fnv1a("sweep_angle_deg=best"));
  else if (recipe->sweep_angle.degrees) h = hash_combine(h, std::bit_cast<std::uint64_t>(*recipe->sweep_angle.degrees));
  // A plugin's pattern: its plugin's name and version too (built-ins add
  // nothing, so their seeds are unchanged).
  if (recipe->pattern && !recipe->pattern->plugin.empty())
    h = hash_combine(h, fnv1a("plugin:" + recipe->pattern->plugin));
  t.seed = hash_combine(h, t.seed_index);
  // The plan key leaves out the speed and vehicle digits unless the plan
  // reads them: a flight-time budget, "best" by an objective that reads the
  // flight, or a fleet balanced by its timed flights.
  // A fixed-wing's plan is its flown path, which its speed and turn radius
  // shape: an experiment with one plans per speed and vehicle.
  bool fixed_wing = false;
  for (const VehicleProfile& p : vehicle_.bases) fixed_wing = fixed_wing || cruises_as_plane(p);
  if (recipe->fleet_mix)
    for (const std::string& name : *recipe->fleet_mix)
      fixed_wing = fixed_wing || cruises_as_plane(*find_profile(name));
  // A prior-aware pattern in wind plans by its legs' ground time, which the
  // speed and vehicle set (not under a path-length budget).
  const bool wind_planned = recipe->wind_speed_m_s > 0.0 && recipe->pattern && recipe->pattern->needs_prior &&
                            !(recipe->budget && recipe->budget->path_length_m);
  const bool timed_plan = fixed_wing || wind_planned ||
                          (recipe->budget && recipe->budget->flight_time_s) ||
                          (recipe->sweep_angle.best && objective_->reads_flight() && recipe->pattern &&
                           recipe->pattern->directional && !recipe->pattern->needs_prior) ||
                          (recipe->vehicles > 1 && recipe->partition == PartitionMethod::balanced);
  std::uint64_t plan_key = 0, config_key = 0;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const std::uint64_t size = axes_[i].info.size;
    config_key = config_key * size + digits[i];
    const bool flight_only = i >= speed_axis_ && i < patterns_axis_;
    plan_key = plan_key * size + (flight_only && !timed_plan ? 0 : digits[i]);
  }
  recipe->plan_key = plan_key;
  recipe->config_key = config_key;
  t.recipe = std::move(recipe);
}

// Blowing from `wind_from_deg`, clockwise from north, the air moves toward
// wind_from_deg + 180.
Vec2 CoverageRecipe::wind() const {
  if (wind_speed_m_s == 0.0) return {};
  const double a = wind_from_deg * std::numbers::pi / 180.0;
  return {-wind_speed_m_s * std::sin(a), -wind_speed_m_s * std::cos(a)};
}

FlightConditions CoverageSpec::conditions(const VehicleProfile& profile, const CoverageRecipe& r) {
  FlightConditions c{r.speed_m_s, &profile, &r.region->area.keep_out};
  c.wind = r.wind();
  if (r.follow.grid) c.terrain = &r.follow;
  if (r.region->terrain && !r.region->terrain->flat()) c.ground = r.region->terrain.get();
  return c;
}

std::vector<VehicleProfile> vehicle_profiles(const VehicleProfile& trial_profile, const CoverageRecipe& r,
                                             const VehicleSpec& vehicle) {
  if (!r.fleet_mix) return std::vector<VehicleProfile>(std::max<std::size_t>(1, r.vehicles), trial_profile);
  std::vector<VehicleProfile> out;
  out.reserve(r.fleet_mix->size());
  for (const std::string& name : *r.fleet_mix) {
    VehicleProfile p = *find_profile(name);
    for (const ProfileOverride& o : vehicle.overrides) p.*(o.parameter->field) = trial_profile.*(o.parameter->field);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<VehicleProfile> CoverageSpec::vehicle_profiles(const Trial& t, const CoverageRecipe& r) const {
  return sarbench::vehicle_profiles(t.profile, r, vehicle_);
}

// The length a prior-aware pattern may plan: the path-length budget, or
// for a flight-time budget the distance the mission speed covers in it
// after the takeoff (an upper bound; the exact cut follows).
static double planning_budget_m(const Budget& b, const CoverageRecipe& r, const VehicleProfile& profile) {
  if (b.path_length_m) return *b.path_length_m;
  const double takeoff =
      profile.type == VehicleType::fixed_wing
          ? 0.0
          : vertical_move_time(r.altitude_m, profile.takeoff_speed_m_s, profile.accel_up_m_s2, profile.jerk_m_s3);
  return std::max(0.0, *b.flight_time_s - takeoff) * flown_speed(profile, r.speed_m_s);
}

// One vehicle flying the trial's pattern (or route) over `area` from `base`,
// with `budget_share` of the budget (a fleet budget's split). A
// prior-aware pattern plans from the prior restricted to `area` (the
// region, or the vehicle's part of it): the mass it may count.
VehicleFlight CoverageSpec::plan_flight(const CoverageRecipe& r, const SearchArea& area, Vec2 base,
                                        std::optional<Vec2> datum, const FlightConditions& conditions,
                                        double budget_share) const {
  const auto pattern = r.route ? nullptr : make_pattern(*r.pattern, r.pattern_params);
  // Above sea level: the flight's heights are above its takeoff point's ground.
  const double altitude = r.altitude_ref == AltitudeRef::amsl ? r.altitude_m - r.region->terrain->height(base) : r.altitude_m;
  CoverageRequest request{area, r.sweep_width_m, altitude, r.sweep_angle.degrees, datum};
  request.turnaround_m = turnaround_m_;
  if (&area != &r.region->area) request.whole_area = &r.region->area;
  std::optional<ProbabilityGrid> restricted;
  if (r.target && r.pattern && r.pattern->needs_prior) {
    restricted = restricted_to(*r.target->grid, area);
    request.prior = &*restricted;
  } else if (r.target) {
    request.prior = r.target->grid.get();
  }
  if (r.budget) request.budget_m = budget_share * planning_budget_m(*r.budget, r, *conditions.profile);
  // A route (an imported mission) is flown as given, in no direction; a
  // pattern that ignores the direction does not report one either; a
  // prior-aware pattern asked for "best" picks its own by the prior.
  if (r.route || !r.pattern->directional || (r.sweep_angle.best && r.pattern->needs_prior))
    request.direction_deg.reset();
  VehiclePlanRequest plan;
  plan.pattern = pattern.get();
  plan.route = r.route ? &r.route->waypoints : nullptr;
  if (r.route) plan.route_takeoff_z = r.route->takeoff_z;
  if (r.sweep_angle.best && r.pattern && r.pattern->directional && !r.pattern->needs_prior) plan.best = objective_;
  if (r.budget) {
    const auto share = [&](std::optional<double> v) { return v ? std::optional<double>(budget_share * *v) : v; };
    plan.budget = {share(r.budget->path_length_m), share(r.budget->flight_time_s)};
  }
  return plan_vehicle_flight(plan, request, base, conditions);
}

std::shared_ptr<const CoveragePlan> CoverageSpec::plan_trial(const Trial& t, const CoverageRecipe& r) const {
  auto out = std::make_shared<CoveragePlan>();
  out->config_key = r.config_key;
  const auto start = std::chrono::steady_clock::now();
  const SearchArea& area = r.region->area;
  // One vehicle takes off at home; a fleet's vehicles at the experiment's
  // bases, shared out across the parts (core/fleet: vehicle_bases).
  const Vec2 home = r.region->home;
  // The final flights are flown with their energy in the same pass; a
  // balanced partition's trial flights only timed.
  const std::vector<VehicleProfile> profiles = vehicle_profiles(t, r);
  std::vector<PowerModel> powers;
  std::vector<FlightConditions> with_energy;
  powers.reserve(profiles.size());
  for (const VehicleProfile& p : profiles) powers.emplace_back(p, r.wind());
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    with_energy.push_back(conditions(profiles[k], r));
    with_energy.back().power = &powers[k];
  }
  if (r.vehicles == 1 || r.route) {  // an imported mission is one vehicle's
    out->flights.push_back(plan_flight(r, area, home, datum_, with_energy.front()));
  } else {
    // The parts run along the sweep direction: the given one, else the
    // long side of the area (the parallel track's default).
    const double direction = r.sweep_angle.degrees ? *r.sweep_angle.degrees : default_partition_direction(area);
    auto datum_in = [&](const SearchArea& part) -> std::optional<Vec2> {
      if (datum_ && parts_contain(part.searchable, *datum_)) return datum_;
      return std::nullopt;  // the part's own default
    };
    const std::vector<Vec2> base =
        vehicle_bases(r.bases ? *r.bases : std::vector<Vec2>{}, r.vehicles, direction, home);
    // A fleet budget: each vehicle's share is its part's share of the
    // searchable area (docs/fleets.md).
    const auto share = [&](const SearchArea& part) {
      return r.budget && !r.budget->per_vehicle ? part.searchable_area_m2 / area.searchable_area_m2 : 1.0;
    };
    // A part the pattern cannot fly names its vehicle.
    auto for_vehicle = [&](std::size_t k, auto&& plan) {
      try {
        return plan();
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("vehicle " + std::to_string(k + 1) + " of " + std::to_string(r.vehicles) + ": " +
                                    e.what());
      }
    };
    const Partition split =
        r.partition == PartitionMethod::strips
            ? strips_partition(area, r.vehicles, direction)
            : balanced_partition(area, r.vehicles, direction, [&](std::size_t k, const SearchArea& part) {
                return for_vehicle(k, [&] {
                  return plan_flight(r, part, base[k], datum_in(part), with_energy[k].timing_only(), share(part))
                      .flight.timing.flight_time_s;
                });
              });
    for (std::size_t k = 0; k < split.parts.size(); ++k)
      out->flights.push_back(for_vehicle(
          k, [&] {
            return plan_flight(r, split.parts[k], base[k], datum_in(split.parts[k]), with_energy[k],
                               share(split.parts[k]));
          }));
  }
  out->plan_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::vector<Waypoints> paths;
  if (out->flights.size() > 1)
    for (const VehicleFlight& f : out->flights) paths.push_back(f.path());
  if (const TerrainGrid* grid = r.region->terrain.get(); grid && (occlusion_ || !grid->flat())) {
    // The footprint follows the true height above the ground; the nominal
    // is the height the sweep width was planned for.
    std::vector<const Waypoints*> each;
    std::vector<const SensorScale*> scales;
    for (const VehicleFlight& f : out->flights)
      out->scales.push_back(sensor_scale(f.path(), *grid, grid->height(f.flight.takeoff), r.above_home_m));
    for (std::size_t k = 0; k < out->flights.size(); ++k)
      each.push_back(&out->flights[k].path()), scales.push_back(&out->scales[k]);
    if (occlusion_) {
      std::vector<double> refs;
      for (const VehicleFlight& f : out->flights) refs.push_back(grid->height(f.flight.takeoff));
      out->cover = occluded_coverage_figures(area, each, scales, refs, r.sweep_width_m, *grid);
    } else {
      out->cover = scaled_coverage_figures(area, each, scales, r.sweep_width_m);
    }
  } else {
    out->cover = out->flights.size() == 1 ? coverage_figures(area, out->flights.front().path(), r.sweep_width_m)
                                           : coverage_figures(area, paths, r.sweep_width_m);
  }
  const std::vector<Vec2> bases = r.bases ? *r.bases : std::vector<Vec2>{};
  for (std::size_t k = 0; k < out->flights.size(); ++k) {
    const VehicleFlight& f = out->flights[k];
    out->lengths_m.push_back(path_length(f.path()));
    out->length_m += out->lengths_m.back();
    out->turns += f.turns >= 0 ? f.turns : count_turns(f.path());
    out->figures.push_back(vehicle_figures(f.flight, bases, with_energy[k]));
  }
  return out;
}

// The figures of a plan flown at another speed or by another vehicle than
// the one it was made for: made once per configuration and shared by its
// seeds (flown_, keyed by the configuration).
std::shared_ptr<const FleetFigures> CoverageSpec::figures_for(const Trial& t, const CoverageRecipe& r,
                                                              const CoveragePlan& plan) const {
  return flown_.get(r.config_key, [&] {
    auto out = std::make_shared<FleetFigures>();
    const std::vector<VehicleProfile> profiles = vehicle_profiles(t, r);
    const std::vector<Vec2> bases = r.bases ? *r.bases : std::vector<Vec2>{};
    for (std::size_t k = 0; k < plan.flights.size(); ++k) {
      const PowerModel power(profiles[k], r.wind());
      FlightConditions c = conditions(profiles[k], r);
      c.power = &power;
      out->push_back(vehicle_figures(refly(plan.flights[k].flight, c), bases, c));
    }
    return std::shared_ptr<const FleetFigures>(std::move(out));
  });
}

// Trials that differ only in their seed, speed or vehicle fly one plan
// (experiments/kinds/shared_plans.hpp); a sweep without repeats skips the
// cache.
std::shared_ptr<const CoveragePlan> CoverageSpec::planned(const Trial& t, const CoverageRecipe& r) const {
  if (!plans_repeat_ && (t.experiment == nullptr || t.experiment->seeds < 2)) return plan_trial(t, r);
  return plans_.get(r.plan_key, [&] { return plan_trial(t, r); });
}

void CoverageSpec::run(const Trial& t, const RunFlags& flags, ResultRow& row) const {
  const auto& r = static_cast<const CoverageRecipe&>(*t.recipe);
  const std::shared_ptr<const CoveragePlan> plan = planned(t, r);
  // A plan shared across speeds or profiles is flown at this trial's.
  std::shared_ptr<const FleetFigures> other;
  if (plan->config_key != r.config_key) other = figures_for(t, r, *plan);
  const FleetFigures& figures = other ? *other : plan->figures;
  fill_flight_columns(t, r, *plan, figures, row);
  if (r.target) fill_search_figures(t, r, plan->flights, figures, flags, row);
  if (flags.keep_path) {
    if (plan->flights.size() == 1) row.path = plan->flights.front().path();
    else
      for (const VehicleFlight& f : plan->flights) row.vehicle_paths.push_back(f.path());
  }
}

TrialIsolation CoverageSpec::isolation(const Trial& t) const {
  const auto& r = static_cast<const CoverageRecipe&>(*t.recipe);
  const bool unsafe = r.pattern && (r.pattern->process_isolation || !r.pattern->plugin.empty());
  return {unsafe || time_limit_s_ > 0.0 || memory_limit_mb_ > 0.0, time_limit_s_, memory_limit_mb_};
}

namespace {

class CoverageKind final : public ExperimentKind {
 public:
  std::string_view name() const override { return "coverage"; }
  std::vector<std::string> keys() const override {
    return {"regions",         "sweep_width_m", "camera", "sweep_angle_deg", "best_angle_objective",
            "no_fly_margin_m", "datum",         "altitude_m", "speed_m_s",   "patterns",
            "target",          "budget",        "fleet",  "bases",      "turnaround_m", "time_limit_s", "wind",
            "memory_limit_mb", "limits",        "altitude_ref",  "terrain_tolerance_m", "occlusion"};
  }
  std::shared_ptr<const KindSpec> parse(const JsonReader& e, const KindContext& context) const override {
    return std::make_shared<const CoverageSpec>(e, context);
  }
};

}  // namespace

std::shared_ptr<const KindSpec> parse_coverage_with_routes(const JsonReader& e, const KindContext& context,
                                                           const ExperimentKind& kind, const RoutesForRegion& routes) {
  return std::make_shared<const CoverageSpec>(e, context, kind, &routes);
}

const ExperimentKind& coverage_kind() {
  static const CoverageKind kind;
  return kind;
}

}  // namespace sarbench
