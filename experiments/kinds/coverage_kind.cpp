// Coverage experiments (kind "coverage").
#include "experiments/kinds/coverage_kind.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <chrono>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/coverage/swept_coverage.hpp"
#include "core/path/transit.hpp"
#include "core/coverage/swaths.hpp"
#include "core/energy/sorties.hpp"
#include "core/fleet/area_partition.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/random/fnv1a.hpp"
#include "core/random/rng.hpp"
#include "core/search/detection.hpp"
#include "core/search/sortie_timeline.hpp"
#include "core/search/timed_path.hpp"
#include "experiments/areas/area_reader.hpp"
#include "experiments/kinds/bases.hpp"
#include "experiments/kinds/shared_plans.hpp"
#include "experiments/kinds/sweep_axes.hpp"

namespace sarbench {

namespace {

AlgorithmSpec read_pattern(const JsonReader& r) {
  AlgorithmSpec p;
  if (r.value().is_string()) {
    p.name = read_known_name(r, pattern_names(), "pattern");
    return p;
  }
  r.allow_keys({"name", "params"});
  p.name = read_known_name(r.at("name"), pattern_names(), "pattern");
  if (auto params = r.find("params"))
    p.params = read_param_axes(*params, find_pattern(p.name)->params, "pattern " + p.name);
  return p;
}

CameraSpec read_camera(const JsonReader& c) {
  c.allow_keys({"sensor_width_mm", "sensor_height_mm", "focal_length_mm", "image_width_px", "side_overlap_pct",
                "front_overlap_pct"});
  CameraSpec cam;
  cam.sensor_width_mm = c.at("sensor_width_mm").as_number();
  cam.sensor_height_mm = c.at("sensor_height_mm").as_number();
  cam.focal_length_mm = c.at("focal_length_mm").as_number();
  cam.image_width_px = c.at("image_width_px").as_number();
  cam.side_overlap_pct = c.has("side_overlap_pct") ? c.at("side_overlap_pct").as_number() : 0.0;
  cam.front_overlap_pct = c.has("front_overlap_pct") ? c.at("front_overlap_pct").as_number() : 0.0;
  if (const std::string p = camera_problem(cam); !p.empty()) c.fail("impossible camera: " + p);
  return cam;
}

// Directions "best" tries: every edge direction of the area, its holes and
// keep-out zones (legs parallel to a boundary), then every whole degree;
// each in [0, 360), the first occurrence kept. Both senses of a direction
// are tried: they start the pattern at opposite sides, and which side is
// nearer home changes the flight time (a rotated area then gives the same
// answer as the axis-aligned one).
std::vector<double> candidate_angles(const SearchArea& area) {
  std::vector<double> out;
  auto add = [&](double deg) {
    deg = std::fmod(deg, 360.0);
    if (deg < 0.0) deg += 360.0;
    if (deg >= 360.0 - 1e-12) deg = 0.0;
    for (double d : out)
      if (std::abs(d - deg) < 1e-9) return;
    out.push_back(deg);
  };
  auto edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 d = ring[(i + 1) % ring.size()] - ring[i];
      if (norm(d) > 0.0) {
        const double deg = std::atan2(d.y, d.x) * 180.0 / std::numbers::pi;
        add(deg);
        add(deg + 180.0);
      }
    }
  };
  edges(area.region.outer());
  for (const Ring& h : area.region.holes()) edges(h);
  for (const Ring& z : area.keep_out) edges(z);
  for (int deg = 0; deg < 360; ++deg) add(deg);
  return out;
}

class CoverageSpec final : public KindSpec {
 public:
  // `routes`: the fixed routes (imported missions) each region flies too.
  CoverageSpec(const JsonReader& e, const KindContext& context, const ExperimentKind& kind = coverage_kind(),
               const RoutesForRegion* routes = nullptr);

  const ExperimentKind& kind() const override { return *kind_; }
  std::vector<SweepAxisInfo> axes() const override { return axis_infos(axes_); }

  void decode(const std::vector<std::uint64_t>& digits, Trial& t) const override {
    auto recipe = std::make_shared<CoverageRecipe>();
    apply_axes(axes_, digits, *recipe, t);
    if (recipe->camera) recipe->sweep_width_m = camera_footprint(*recipe->camera, recipe->altitude_m).sweep_width_m;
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
    // reads them: a flight-time budget, "best" by flight time, or a fleet
    // balanced by its timed flights.
    const bool timed_plan = (recipe->budget && recipe->budget->flight_time_s) ||
                            (recipe->sweep_angle.best && objective_ == Objective::flight_time &&
                             recipe->pattern && recipe->pattern->directional && !recipe->pattern->needs_prior) ||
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

  void fill_identity(const Trial& t, ResultRow& row) const override {
    const auto& r = static_cast<const CoverageRecipe&>(*t.recipe);
    if (r.camera) row.set_real(Column::gsd_cm_px, camera_footprint(*r.camera, r.altitude_m).gsd_m_px * 100.0);
    row.set_text(Column::region, r.region->name);
    row.set_text(Column::home, r.region->home_label);
    row.set_real(Column::length_m, r.region->length_m);
    row.set_real(Column::breadth_m, r.region->breadth_m);
    row.set_real(Column::sweep_width_m, r.sweep_width_m);
    row.set_real(Column::altitude_m, r.altitude_m);
    row.set_real(Column::speed_m_s, r.speed_m_s);
  }

  // A vehicle's figures for one speed and profile: the flight home (the
  // time columns), the whole flight in one go landing at the nearest base
  // (energy), and its battery sorties when one battery does not suffice.
  struct VehicleFigures {
    MissionTiming timing;
    FlightFigures single;
    bool fits = true;   // single lands with the reserve: one sortie
    SortiePlan split;   // the sorties when it does not (empty when it fits or nothing is flown)
    double energy_j() const { return fits ? single.energy_j() : split.energy_j; }
    double air_s() const { return fits ? single.timing.flight_time_s : split.flight_time_s; }
    double total_s() const { return fits ? single.timing.flight_time_s : split.total_time_s; }
    double transit_m() const { return fits ? single.transit_m : split.transit_m; }
    std::size_t sorties() const { return fits ? 1 : split.sorties.size(); }
  };
  using FleetFigures = std::vector<VehicleFigures>;

  // What a trial flies, before the search figures: a pure function of the
  // trial's parameters (not of its seed). One flight per fleet vehicle.
  struct Planned {
    std::vector<VehicleFlight> flights;
    std::uint64_t config_key = 0;
    double plan_ms = 0.0;
    CoverageFigures cover;  // of all the flights together
    std::vector<double> lengths_m;      // per vehicle
    double length_m = 0.0;              // the fleet's total
    std::int64_t turns = 0;             // the fleet's total
    FleetFigures figures;               // per vehicle, for config_key's speed and profile
  };

  // A vehicle's figures from its flight home (`home`: fly_mission, one pass
  // that times it and integrates its energy): with bases, the same flight
  // landing at the nearest one; the split when one battery does not suffice.
  VehicleFigures figures_of(const Trial& t, const CoverageRecipe& r, const VehicleFlight& f,
                            const FlightFigures& home) const {
    const std::vector<Ring>& zones = r.region->area.keep_out;
    VehicleFigures out;
    out.timing = home.timing;
    out.single = home;
    if (r.bases && !f.path.empty()) {
      const BaseRoute land = nearest_base(xy(f.path.back()), *r.bases, zones);
      out.single = land_elsewhere(PowerModel(t.profile), home, f.path.back(), land.corners, land.base, t.profile);
    }
    // No waypoints: no sortie (split stays the empty plan).
    out.fits = !f.path.empty() && fits_one_battery(out.single, t.profile);
    if (!out.fits && !f.path.empty()) {
      const std::vector<Vec2> bases = r.bases ? *r.bases : std::vector<Vec2>{};
      out.split = plan_sorties({f.base, &f.path, r.speed_m_s, &t.profile, bases, &zones}, &out.single);
    }
    return out;
  }
  // The same for a flight not yet flown at this trial's speed and profile.
  VehicleFigures figures_of(const Trial& t, const CoverageRecipe& r, const VehicleFlight& f) const {
    const HomeLegs legs = home_legs(f.base, f.path, r.region->area.keep_out);
    return figures_of(t, r, f, fly_mission(f.base, f.path, f.base, r.speed_m_s, t.profile, legs));
  }

  // One vehicle flying the trial's pattern (or route) over `area` from
  // `base`, timed. With `home`, the final path's flight home is flown with
  // its energy in the same pass (fly_mission: time_mission's timing).
  VehicleFlight fly(const Trial& t, const CoverageRecipe& r, const SearchArea& area, Vec2 base,
                    std::optional<Vec2> datum, FlightFigures* home = nullptr) const {
    VehicleFlight out;
    out.base = base;
    const auto pattern = r.route ? nullptr : r.pattern->make(r.pattern_params);
    CoverageRequest request{area, r.sweep_width_m, r.altitude_m, r.sweep_angle.degrees, datum};
    if (r.target) request.prior = r.target->grid.get();
    request.home = base;
    if (r.budget) request.budget_m = planning_budget_m(r, t.profile);
    MissionTiming timing;
    bool timed = false;  // `timing` is the final path's
    std::vector<Vec3> path;
    // A route (an imported mission) is flown as given, in no direction.
    if (r.route || !r.pattern->directional) request.direction_deg.reset();  // it would be ignored: not reported either
    // "best" picks a direction by time, turns or length; a prior-aware
    // pattern picks its own by the prior (it tries several directions).
    if (r.sweep_angle.best && r.pattern && r.pattern->needs_prior) request.direction_deg.reset();
    if (r.sweep_angle.best && r.pattern && r.pattern->directional && !r.pattern->needs_prior) {
      // Every candidate direction, the best by the objective (first on ties).
      double best = 0.0;
      bool found = false;
      std::string last_error;
      for (double angle : candidate_angles(area)) {
        request.direction_deg = angle;
        std::vector<Vec3> p;
        try {
          p = pattern->plan(request);
        } catch (const std::invalid_argument& e) {
          last_error = e.what();
          continue;
        }
        const MissionTiming m = time_mission(base, p, r.speed_m_s, t.profile, home_legs(base, p, area.keep_out));
        const double score = objective_ == Objective::turns         ? count_turns(p)
                             : objective_ == Objective::path_length ? path_length(p)
                                                                    : m.flight_time_s;
        if (!found || score < best) {
          found = true, best = score, path = std::move(p), timing = m, timed = true;
          out.angle_deg = angle;
        }
      }
      if (!found) throw std::invalid_argument(last_error);
    } else {
      path = r.route ? r.route->waypoints : pattern->plan(request);
      out.angle_deg = request.direction_deg;
    }
    // The budget: the search stops there (return and landing follow).
    if (r.budget && r.budget->path_length_m) {
      path = cut_to_length(base, path, *r.budget->path_length_m);
      timed = false;
    } else if (r.budget && r.budget->flight_time_s) {
      path = cut_to_mission_time(base, path, r.speed_m_s, t.profile, *r.budget->flight_time_s);
      if (path.empty()) throw std::invalid_argument("the flight_time_s budget does not even cover the takeoff");
      timed = false;
    }
    if (home) {
      *home = fly_mission(base, path, base, r.speed_m_s, t.profile, home_legs(base, path, area.keep_out));
      timing = home->timing;
    } else if (!timed) {
      timing = time_mission(base, path, r.speed_m_s, t.profile, home_legs(base, path, area.keep_out));
    }
    out.path = std::move(path);
    out.timing = timing;
    return out;
  }

  std::shared_ptr<const Planned> plan_trial(const Trial& t, const CoverageRecipe& r) const {
    auto out = std::make_shared<Planned>();
    out->config_key = r.config_key;
    const auto start = std::chrono::steady_clock::now();
    const SearchArea& area = r.region->area;
    // One vehicle takes off at home; a fleet's vehicles at the experiment's
    // bases, shared out across the parts (core/fleet: vehicle_bases).
    const Vec2 home = r.region->home;
    std::vector<FlightFigures> homes(1);
    if (r.vehicles == 1 || r.route) {  // an imported mission is one vehicle's
      out->flights.push_back(fly(t, r, area, home, datum_, &homes[0]));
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
      const Partition split =
          r.partition == PartitionMethod::strips
              ? strips_partition(area, r.vehicles, direction)
              : balanced_partition(area, r.vehicles, direction, [&](std::size_t k, const SearchArea& part) {
                  return fly(t, r, part, base[k], datum_in(part)).timing.flight_time_s;
                });
      homes.resize(split.parts.size());
      for (std::size_t k = 0; k < split.parts.size(); ++k)
        out->flights.push_back(fly(t, r, split.parts[k], base[k], datum_in(split.parts[k]), &homes[k]));
    }
    out->plan_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::vector<Waypoints> paths;
    if (out->flights.size() > 1)
      for (const VehicleFlight& f : out->flights) paths.push_back(f.path);
    out->cover = out->flights.size() == 1 ? coverage_figures(area, out->flights.front().path, r.sweep_width_m)
                                           : coverage_figures(area, paths, r.sweep_width_m);
    for (std::size_t k = 0; k < out->flights.size(); ++k) {
      const VehicleFlight& f = out->flights[k];
      out->lengths_m.push_back(path_length(f.path));
      out->length_m += out->lengths_m.back();
      out->turns += count_turns(f.path);
      out->figures.push_back(figures_of(t, r, f, homes[k]));
    }
    return out;
  }

  // The figures of a plan flown at another speed or by another vehicle than
  // the one it was made for: made once per configuration and shared by its
  // seeds (flown_, keyed by the configuration).
  std::shared_ptr<const FleetFigures> figures_for(const Trial& t, const CoverageRecipe& r, const Planned& plan) const {
    return flown_.get(r.config_key, [&] {
      auto out = std::make_shared<FleetFigures>();
      for (const VehicleFlight& f : plan.flights) out->push_back(figures_of(t, r, f));
      return std::shared_ptr<const FleetFigures>(std::move(out));
    });
  }

  // Trials that differ only in their seed, speed or vehicle fly one plan
  // (experiments/kinds/shared_plans.hpp); a sweep without repeats skips the
  // cache.
  std::shared_ptr<const Planned> planned(const Trial& t, const CoverageRecipe& r) const {
    if (!plans_repeat_ && (t.experiment == nullptr || t.experiment->seeds < 2)) return plan_trial(t, r);
    return plans_.get(r.plan_key, [&] { return plan_trial(t, r); });
  }

  void run(const Trial& t, const RunFlags& flags, ResultRow& row) const override {
    const auto& r = static_cast<const CoverageRecipe&>(*t.recipe);
    const std::shared_ptr<const Planned> plan = planned(t, r);
    const std::vector<VehicleFlight>& flights = plan->flights;
    // A plan shared across speeds or profiles is flown at this trial's.
    std::shared_ptr<const FleetFigures> other;
    if (plan->config_key != r.config_key) other = figures_for(t, r, *plan);
    const FleetFigures& figures = other ? *other : plan->figures;
    std::vector<MissionTiming> timings;
    timings.reserve(flights.size());
    for (const VehicleFigures& v : figures) timings.push_back(v.timing);
    const FleetTimes fleet = fleet_times(timings);
    // A fleet's counts and lengths are totals; its times are those of the
    // vehicle that lands last (one vehicle: its own).
    const MissionTiming& timing = timings[fleet.last];
    if (flights.front().angle_deg) row.set_real(Column::sweep_angle_deg, *flights.front().angle_deg);
    row.set_real(Column::plan_time_ms, plan->plan_ms);
    row.set_text(Column::status, "ok");
    std::size_t waypoints = 0;
    std::int64_t photos = 0;
    std::optional<CameraFootprint> foot;
    if (r.camera) foot = camera_footprint(*r.camera, r.altitude_m);
    for (std::size_t k = 0; k < flights.size(); ++k) {
      waypoints += flights[k].path.size();
      if (foot) photos += static_cast<std::int64_t>(std::floor(plan->lengths_m[k] / foot->trigger_distance_m)) + 1;
    }
    row.set_integer(Column::waypoints, static_cast<std::int64_t>(waypoints));
    row.set_real(Column::path_length_m, plan->length_m);
    row.set_integer(Column::turns, plan->turns);
    row.set_real(Column::mission_time_s, timing.mission_time_s);
    row.set_real(Column::rtl_time_s, timing.rtl_time_s);
    row.set_real(Column::flight_time_s, timing.flight_time_s);
    // Set with a fleet only: a parameter column groups rows, and rows of
    // experiments without one group as they did before fleets.
    if (fleet_) row.set_integer(Column::vehicles, static_cast<std::int64_t>(flights.size()));
    row.set_real(Column::makespan_s, fleet.makespan_s);
    row.set_real(Column::sum_flight_time_s, fleet.sum_flight_time_s);
    // Sorties: counts, energy and transits of the fleet added up; its total
    // time that of the vehicle that is done last. A vehicle whose battery
    // cannot split its flight (a pattern point beyond a round trip from
    // every base) fails the trial with the split's problem.
    double energy_j = 0.0, air_s = 0.0, total_s = 0.0, transit_m = 0.0;
    std::int64_t sortie_count = 0;
    const SortiePlan one;  // a vehicle that needs one battery: its single flight
    std::vector<const SortiePlan*> sorties;  // the search's timeline
    for (std::size_t k = 0; k < flights.size(); ++k) {
      const VehicleFigures& v = figures[k];
      if (!v.fits && !v.split.complete)
        throw std::invalid_argument(flights.size() == 1 ? v.split.problem
                                                        : "vehicle " + std::to_string(k + 1) + " of " +
                                                              std::to_string(flights.size()) + ": " + v.split.problem);
      sorties.push_back(v.fits ? &one : &v.split);
      energy_j += v.energy_j();
      air_s += v.air_s();
      transit_m += v.transit_m();
      total_s = std::max(total_s, v.total_s());
      sortie_count += static_cast<std::int64_t>(v.sorties());
    }
    row.set_real(Column::energy_wh, energy_j / 3600.0);
    row.set_real(Column::mean_power_w, air_s > 0.0 ? energy_j / air_s : 0.0);
    row.set_integer(Column::sorties, sortie_count);
    row.set_real(Column::total_time_s, total_s);
    row.set_real(Column::transit_m, transit_m);
    const CoverageFigures& cover = plan->cover;
    row.set_real(Column::coverage_ratio, cover.coverage_ratio);
    row.set_real(Column::area_m2, cover.area_m2);
    row.set_real(Column::covered_area_m2, cover.covered_area_m2);
    row.set_real(Column::overlap_ratio, cover.overlap_ratio);
    if (foot) {
      row.set_real(Column::gsd_cm_px, foot->gsd_m_px * 100.0);
      row.set_integer(Column::photos, photos);
    }
    if (r.target) fill_search_figures(t, r, flights, sorties, flags, row);
    if (flags.keep_path) {
      if (flights.size() == 1) row.path = flights.front().path;
      else
        for (const VehicleFlight& f : flights) row.vehicle_paths.push_back(f.path);
    }
  }

  // The length a prior-aware pattern may plan: the path-length budget, or
  // for a flight-time budget the distance the mission speed covers in it
  // after the takeoff (an upper bound; the exact cut follows).
  static double planning_budget_m(const CoverageRecipe& r, const VehicleProfile& profile) {
    if (r.budget->path_length_m) return *r.budget->path_length_m;
    const double takeoff = vertical_move_time(r.altitude_m, profile.takeoff_speed_m_s, profile.accel_up_m_s2,
                                              profile.jerk_m_s3);
    return std::max(0.0, *r.budget->flight_time_s - takeoff) * std::min(r.speed_m_s, profile.max_speed_xy_m_s);
  }

  // POS, its times and the detections on the mission clock: a vehicle
  // searches what its single flight searches (the leg from its base and the
  // pattern), each piece timed as the sortie that flies it, the returns,
  // swaps and transits back between them (core/search/sortie_timeline.hpp).
  // One sortie: the single flight as timed. A fleet merges every vehicle's.
  static void fill_search_figures(const Trial& t, const CoverageRecipe& r, const std::vector<VehicleFlight>& flights,
                                  const std::vector<const SortiePlan*>& sorties, const RunFlags& flags,
                                  ResultRow& row) {
    const RegionTarget& target = *r.target;
    std::vector<TimedPath> timed;
    for (std::size_t k = 0; k < flights.size(); ++k) {
      const VehicleFlight& f = flights[k];
      timed.push_back(k < sorties.size() ? time_sortie_search(f.base, f.path, *sorties[k], r.speed_m_s, t.profile)
                                         : time_search_path(f.base, f.path, r.speed_m_s, t.profile));
    }
    std::vector<const TimedPath*> paths;
    for (const TimedPath& p : timed) paths.push_back(&p);
    const DetectionModel model = target.spec->detection.model(r.sweep_width_m, r.altitude_m);
    const SearchFigures f = evaluate_search(*target.grid, paths, model, target.poa, flags.keep_curve ? 500 : 0);
    row.set_real(Column::poa, target.poa);
    row.set_real(Column::pos, f.pos);
    if (f.t_pos50_s) row.set_real(Column::t_pos50_s, *f.t_pos50_s);
    if (f.t_pos90_s) row.set_real(Column::t_pos90_s, *f.t_pos90_s);
    if (f.etd_s) row.set_real(Column::etd_s, *f.etd_s);
    if (const std::size_t n = target.spec->targets_per_trial; n > 0) {
      Rng rng(t.seed);
      const std::vector<Vec2> targets = sample_targets(target.spec->prior, r.region->area, *target.grid, n, rng);
      const TargetFigures found = find_targets(targets, paths, model, rng);
      row.set_real(Column::found_pct, 100.0 * static_cast<double>(found.found) / static_cast<double>(n));
      if (found.found > 0) {
        double sum = 0.0;
        for (double v : found.times_s) sum += v;
        row.set_real(Column::mean_time_to_find_s, sum / static_cast<double>(found.found));
        const std::size_t k = found.found;
        row.set_real(Column::median_time_to_find_s,
                     k % 2 == 1 ? found.times_s[k / 2] : 0.5 * (found.times_s[k / 2 - 1] + found.times_s[k / 2]));
      }
    }
    if (flags.keep_curve) {
      row.curve.reserve(f.curve.size());
      for (const CurvePoint& c : f.curve) row.curve.push_back({c.time_s, c.distance_m, c.pos});
    }
  }

  std::vector<Column> metric_columns() const override {
    std::vector<Column> c = {Column::waypoints,      Column::path_length_m, Column::turns,
                             Column::mission_time_s, Column::rtl_time_s,    Column::flight_time_s,
                             Column::coverage_ratio, Column::area_m2,       Column::covered_area_m2,
                             Column::overlap_ratio,  Column::sweep_angle_deg, Column::vehicles,
                             Column::makespan_s,     Column::sum_flight_time_s, Column::energy_wh,
                             Column::mean_power_w,   Column::sorties,           Column::total_time_s,
                             Column::transit_m};
    if (target_) {
      c.insert(c.end(), {Column::poa, Column::pos, Column::t_pos50_s, Column::t_pos90_s, Column::etd_s});
      if (target_->targets_per_trial > 0)
        c.insert(c.end(), {Column::found_pct, Column::mean_time_to_find_s, Column::median_time_to_find_s});
    }
    return c;
  }

  SummaryStyle summary() const override {
    SummaryStyle s{{Column::experiment, Column::algorithm, Column::region},
                   {{Column::waypoints, 1},
                    {Column::turns, 1},
                    {Column::path_length_m, 1},
                    {Column::mission_time_s, 1},
                    {Column::rtl_time_s, 1},
                    {Column::flight_time_s, 1},
                    {Column::coverage_ratio, 4}},
                   SummaryStyle::Aggregate::mean};
    if (fleet_) {
      // Grouped by the trial's params ("vehicles=N;partition=..."): the
      // summary groups by text cells.
      s.group_by.push_back(Column::params);
      s.metrics.push_back({Column::makespan_s, 1});
    }
    if (target_) {
      s.metrics.push_back({Column::pos, 4});
      s.metrics.push_back({Column::t_pos50_s, 1});
      if (target_->targets_per_trial > 0) s.metrics.push_back({Column::found_pct, 1});
    }
    return s;
  }

 private:
  void read_fleet(const JsonReader& f);
  const ExperimentKind* kind_;
  std::uint64_t scenario_seed_;
  std::string experiment_;
  VehicleSpec vehicle_;
  std::vector<std::shared_ptr<const CoverageRegion>> regions_;
  std::vector<double> sweep_width_m_, altitude_m_, speed_m_s_;
  std::optional<CameraSpec> camera_;  // instead of sweep_width_m
  std::vector<SweepAngle> sweep_angles_;
  enum class Objective { flight_time, turns, path_length } objective_ = Objective::flight_time;
  std::optional<Vec2> datum_;
  std::vector<AlgorithmSpec> patterns_;
  // Per region: its fixed routes, and the region as each route sees it
  // (the route's home; the area, origin and target are the region's).
  std::vector<std::vector<std::shared_ptr<const FixedRoute>>> routes_;
  std::vector<std::vector<std::shared_ptr<const CoverageRegion>>> route_regions_;
  std::vector<Axis<CoverageRecipe>> axes_;
  std::optional<TargetSpec> target_;
  std::vector<std::shared_ptr<const RegionTarget>> region_targets_;  // per region, with a target
  std::optional<Budget> budget_;
  bool fleet_ = false;  // a "fleet" key: its axes are swept (none: one vehicle, seeds as before)
  std::vector<std::int64_t> fleet_vehicles_ = {1};
  std::vector<PartitionMethod> fleet_partitions_ = {PartitionMethod::strips};
  std::size_t speed_axis_ = 0, patterns_axis_ = 0;  // [speed, patterns): axes the waypoints do not read
  bool plans_repeat_ = false;                        // those axes hold more than one trial
  SharedPlans<Planned> plans_;
  SharedPlans<FleetFigures> flown_;  // a shared plan's figures at other speeds and profiles
  std::vector<std::vector<Vec2>> bases_;  // per region; empty: home
};

// "fleet": {"vehicles": N or [N, ...], "partition": "strips" | "balanced"
// or a list of them}; both may be sweep axes.
void CoverageSpec::read_fleet(const JsonReader& f) {
  f.expect_object();
  f.allow_keys({"vehicles", "partition"});
  fleet_ = true;
  const JsonReader v = f.at("vehicles");
  const std::size_t nv = v.value().is_array() ? v.array_size() : 1;
  if (nv == 0) v.fail("expected a positive integer or a non-empty list of them");
  fleet_vehicles_.clear();
  for (std::size_t i = 0; i < nv; ++i) {
    const JsonReader item = v.value().is_array() ? v.at(i) : v;
    if (!item.value().is_number()) item.fail("expected a positive integer, got " + item.type_name());
    const std::int64_t n = item.as_integer();
    if (n < 1) item.fail("a fleet needs at least 1 vehicle, got " + std::to_string(n));
    if (n > 64) item.fail("at most 64 vehicles, got " + std::to_string(n));
    fleet_vehicles_.push_back(n);
  }
  if (auto p = f.find("partition")) {
    fleet_partitions_.clear();
    const std::size_t np = p->value().is_array() ? p->array_size() : 1;
    if (np == 0) p->fail("expected \"strips\", \"balanced\" or a non-empty list of them");
    for (std::size_t i = 0; i < np; ++i) {
      const JsonReader item = p->value().is_array() ? p->at(i) : *p;
      const std::string m = read_known_name(item, {"strips", "balanced"}, "partition method");
      fleet_partitions_.push_back(m == "strips" ? PartitionMethod::strips : PartitionMethod::balanced);
    }
  }
}

CoverageSpec::CoverageSpec(const JsonReader& e, const KindContext& context, const ExperimentKind& kind,
                           const RoutesForRegion* routes)
    : kind_(&kind), scenario_seed_(context.scenario_seed), experiment_(context.experiment), vehicle_(*context.vehicle) {
  double margin = 0.0;
  if (auto m = e.find("no_fly_margin_m")) {
    margin = m->as_number();
    if (margin < 0.0) m->fail("must be at least 0");
  }
  const JsonReader regions = e.at("regions");
  const std::size_t n = regions.array_size();
  if (n == 0) regions.fail("expected at least one region");
  std::set<std::string> names;
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader r = regions.at(i);
    for (auto& region : read_region(r, i, margin, *context.geo)) {
      if (region == nullptr) continue;
      regions_.push_back(std::move(region));
    }
    if (!names.insert(regions_.back()->name).second) r.at("name").fail("duplicate region name \"" + regions_.back()->name + "\"");
  }
  if (routes) {
    for (const auto& region : regions_) {
      routes_.push_back((*routes)(*region));
      route_regions_.emplace_back();
      for (const auto& route : routes_.back()) {
        auto seen = std::make_shared<CoverageRegion>(*region);
        // Labelled apart only when it takes off elsewhere (a report then
        // groups by home); the same home keeps missions beside the patterns.
        if (std::hypot(route->home.x - region->home.x, route->home.y - region->home.y) > 0.5) seen->home_label = "mission";
        seen->home = route->home;
        route_regions_.back().push_back(std::move(seen));
      }
    }
  }
  double min_short_side = 1e300;
  for (const auto& r : regions_) min_short_side = std::min({min_short_side, r->length_m, r->breadth_m});
  if (e.has("sweep_width_m") == e.has("camera"))
    e.fail(e.has("camera") ? "give sweep_width_m or camera, not both" : "missing required key \"sweep_width_m\" (or a \"camera\")");
  if (auto c = e.find("camera")) {
    camera_ = read_camera(*c);
  } else {
    const JsonReader sw = e.at("sweep_width_m");
    sweep_width_m_ = sw.as_positive_list();
    for (std::size_t i = 0; i < sweep_width_m_.size(); ++i) {
      if (sweep_width_m_[i] > min_short_side * (1.0 + 1e-12)) {
        std::ostringstream s;
        s << "sweep width " << sweep_width_m_[i] << " m is larger than the short side of a region (" << min_short_side
          << " m)";
        (sw.value().is_array() ? sw.at(i) : sw).fail(s.str());
      }
    }
  }
  sweep_angles_ = {SweepAngle{}};
  if (auto a = e.find("sweep_angle_deg")) {
    sweep_angles_.clear();
    const std::size_t k = a->value().is_array() ? a->array_size() : 1;
    if (k == 0) a->fail("expected a number, \"best\" or a non-empty list of them");
    for (std::size_t i = 0; i < k; ++i) {
      const JsonReader item = a->value().is_array() ? a->at(i) : *a;
      if (item.value().is_string()) {
        if (item.as_string() != "best") item.fail("expected a number of degrees or \"best\"");
        sweep_angles_.push_back({std::nullopt, true});
      } else {
        sweep_angles_.push_back({item.as_number(), false});
      }
    }
  }
  if (auto o = e.find("best_angle_objective")) {
    const std::string v = read_known_name(*o, {"flight_time", "turns", "path_length"}, "objective");
    objective_ = v == "turns" ? Objective::turns : v == "path_length" ? Objective::path_length : Objective::flight_time;
  }
  if (auto d = e.find("datum")) {
    if (d->array_size() != 2) d->fail("expected [x, y], an array of 2 numbers");
    datum_ = Vec2{d->at(std::size_t{0}).as_number(), d->at(std::size_t{1}).as_number()};
    for (const auto& r : regions_)
      if (!r->shape().contains(*datum_)) d->fail("the datum lies outside region \"" + r->name + "\"");
  }
  if (auto b = e.find("budget")) budget_ = read_budget(*b);
  if (auto f = e.find("fleet")) read_fleet(*f);
  if (auto tg = e.find("target")) {
    target_ = read_target(*tg, *context.geo);
    const JsonReader prior = tg->at("prior");
    for (const auto& region : regions_) {
      auto rt = std::make_shared<RegionTarget>();
      rt->spec = &*target_;
      TargetPrior p = target_->prior;
      if (p.grid_m <= 0.0) {
        // The default grid for continuous priors: 1 m, or 1/500 of the
        // region's longer side when that is coarser.
        const Box2 b = region->shape().bounds();
        p.grid_m = std::max(1.0, std::max(b.width(), b.height()) / 500.0);
      }
      try {
        rt->grid = p.grid_for(region->area);
      } catch (const std::invalid_argument& ex) {
        prior.fail(std::string(ex.what()) + " (region \"" + region->name + "\")");
      }
      rt->poa = probability_of_area(*rt->grid, region->area);
      if (!(rt->poa > 0.0))
        prior.fail("the prior puts no mass in the searchable area of region \"" + region->name +
                   "\" (poa = 0): it lies entirely outside");
      region_targets_.push_back(std::move(rt));
    }
  }
  // With routes, patterns are optional; their altitude and speed come with
  // them, one value each (a route flies its own, so a list would repeat it).
  const bool with_patterns = !routes || e.has("patterns");
  if (routes) {
    for (const char* key : {"altitude_m", "speed_m_s", "sweep_angle_deg"})
      if (auto v = e.find(key); v && v->value().is_array() && v->array_size() != 1)
        v->fail("a mission experiment takes one value (its missions fly their own)");
    if (with_patterns)
      for (const char* key : {"altitude_m", "speed_m_s"})
        if (!e.has(key)) e.fail(std::string("missing required key \"") + key + "\" (the patterns need it)");
  }
  altitude_m_ = e.has("altitude_m") || with_patterns ? e.at("altitude_m").as_positive_list() : std::vector<double>{0.0};
  speed_m_s_ = e.has("speed_m_s") || with_patterns ? e.at("speed_m_s").as_positive_list() : std::vector<double>{0.0};
  if (auto b = e.find("bases")) bases_ = read_bases(*b, regions_, *context.geo);
  // The patterns' reach at their altitudes and speeds (a mission's own is
  // checked when it is flown). A battery that reaches the region but not
  // every point of its pattern fails the trial when it is flown (run()).
  if (with_patterns)
    check_battery_reach(e.has("bases") ? e.at("bases") : e.at("regions"), vehicle_, regions_,
                        bases_.empty() ? std::vector<std::vector<Vec2>>(regions_.size()) : bases_, altitude_m_,
                        speed_m_s_);
  const JsonReader pats = with_patterns ? e.at("patterns") : e;
  if (with_patterns && !pats.value().is_string() && !pats.value().is_array()) pats.fail("expected an array of pattern names, got " + pats.type_name());
  const std::size_t np = !with_patterns ? 0 : pats.value().is_array() ? pats.array_size() : 1;
  if (with_patterns && np == 0) pats.fail("expected at least one pattern");
  for (std::size_t i = 0; i < np; ++i) {
    const JsonReader item = pats.value().is_array() ? pats.at(i) : pats;
    patterns_.push_back(read_pattern(item));
    if (find_pattern(patterns_.back().name)->needs_prior && !e.has("target"))
      (item.value().is_string() ? item : item.at("name"))
          .fail("pattern \"" + patterns_.back().name + "\" plans from the target prior: the experiment needs a \"target\"");
    for (std::size_t j = 0; j < i; ++j)
      if (pats.value().is_array() && pats.at(j).value() == item.value())
        item.fail("pattern \"" + patterns_.back().name + "\" is listed twice");
  }

  // Axes, outermost first: region (x length x breadth), sweep width,
  // altitude, speed, vehicle, pattern configuration.
  axes_.push_back({{"region x length x breadth", regions_.size(), true},
                   [this](std::uint64_t i, CoverageRecipe& r, Trial&) {
                     r.region = regions_[i];
                     if (!region_targets_.empty()) r.target = region_targets_[i];
                     if (budget_) r.budget = &*budget_;
                     if (!bases_.empty()) r.bases = &bases_[i];
                   }});
  if (camera_)
    axes_.push_back({{"camera", 1, true}, [this](std::uint64_t, CoverageRecipe& r, Trial&) { r.camera = camera_; }});
  else
    axes_.push_back(number_axis("sweep_width_m", sweep_width_m_, &CoverageRecipe::sweep_width_m));
  axes_.push_back({{"sweep_angle_deg", sweep_angles_.size(), true},
                   [this](std::uint64_t i, CoverageRecipe& r, Trial&) { r.sweep_angle = sweep_angles_[i]; }});
  axes_.push_back(number_axis("altitude_m", altitude_m_, &CoverageRecipe::altitude_m));
  speed_axis_ = axes_.size();
  axes_.push_back(number_axis("speed_m_s", speed_m_s_, &CoverageRecipe::speed_m_s));
  add_vehicle_axes(axes_, vehicle_);
  patterns_axis_ = axes_.size();
  std::uint64_t flight_trials = 1;
  for (std::size_t i = speed_axis_; i < patterns_axis_; ++i) flight_trials *= axes_[i].info.size;
  plans_repeat_ = flight_trials > 1;
  const std::uint64_t n_patterns = patterns_.empty() ? 0 : configurations(patterns_);
  const std::uint64_t n_routes = routes_.empty() ? 0 : routes_.front().size();
  // Between two trials of one plan lie the other pattern configurations
  // (and the seeds): room for a few rounds of them.
  plans_.set_capacity(std::clamp<std::size_t>(4 * (n_patterns + n_routes), 16, 1024));
  flown_.set_capacity(std::clamp<std::size_t>(4 * (n_patterns + n_routes), 16, 1024));
  // The fleet's axes change the waypoints: outside [speed, patterns_axis_).
  if (fleet_) {
    axes_.push_back({{"fleet.vehicles", fleet_vehicles_.size(), true},
                     [this](std::uint64_t i, CoverageRecipe& r, Trial& t) {
                       r.vehicles = static_cast<std::size_t>(fleet_vehicles_[i]);
                       t.add_label("vehicles=" + std::to_string(fleet_vehicles_[i]));
                     }});
    axes_.push_back({{"fleet.partition", fleet_partitions_.size(), true},
                     [this](std::uint64_t i, CoverageRecipe& r, Trial& t) {
                       r.partition = fleet_partitions_[i];
                       t.add_label(std::string("partition=") +
                                   (r.partition == PartitionMethod::strips ? "strips" : "balanced"));
                     }});
  }
  plans_.set_capacity(std::clamp<std::size_t>(4 * (n_patterns + n_routes), 16, 1024));
  axes_.push_back({{routes ? "patterns + missions" : "patterns", n_patterns + n_routes, true},
                   [this, n_patterns](std::uint64_t i, CoverageRecipe& r, Trial& t) {
                     if (i >= n_patterns) {
                       // A route of the region the region axis chose: flown at its own height and speed.
                       std::size_t k = 0;
                       while (regions_[k] != r.region) ++k;
                       r.route = routes_[k][i - n_patterns];
                       r.region = route_regions_[k][i - n_patterns];
                       r.altitude_m = r.route->waypoints.front().z;
                       r.speed_m_s = r.route->speed_m_s;
                       t.algorithm = r.route->name;
                       return;
                     }
                     const AlgorithmConfig c = configuration(patterns_, i);
                     r.pattern = find_pattern(c.algorithm->name);
                     r.pattern_params = with_defaults(r.pattern->params, c.params);
                     t.algorithm = c.algorithm->name;
                     t.add_label(c.label);
                   }});
}

}  // namespace

std::shared_ptr<const KindSpec> parse_coverage_with_routes(const JsonReader& e, const KindContext& context,
                                                           const ExperimentKind& kind, const RoutesForRegion& routes) {
  return std::make_shared<const CoverageSpec>(e, context, kind, &routes);
}

namespace {

class CoverageKind final : public ExperimentKind {
 public:
  std::string_view name() const override { return "coverage"; }
  std::vector<std::string> keys() const override {
    return {"regions",         "sweep_width_m", "camera", "sweep_angle_deg", "best_angle_objective",
            "no_fly_margin_m", "datum",         "altitude_m", "speed_m_s",   "patterns",
            "target",          "budget",        "fleet",  "bases"};
  }
  std::shared_ptr<const KindSpec> parse(const JsonReader& e, const KindContext& context) const override {
    return std::make_shared<const CoverageSpec>(e, context);
  }
};

}  // namespace

const ExperimentKind& coverage_kind() {
  static const CoverageKind kind;
  return kind;
}

}  // namespace sarbench
