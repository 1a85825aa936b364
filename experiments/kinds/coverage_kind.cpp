// Coverage experiments (kind "coverage").
#include "experiments/kinds/coverage_kind.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <chrono>
#include <nlohmann/json.hpp>
#include <deque>
#include <future>
#include <mutex>
#include <set>
#include <sstream>

#include "core/coverage/swept_coverage.hpp"
#include "core/coverage/transit.hpp"
#include "core/coverage/swaths.hpp"
#include "core/energy/sorties.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/path/path_metrics.hpp"
#include "core/random/fnv1a.hpp"
#include "core/random/rng.hpp"
#include "core/search/detection.hpp"
#include "core/search/timed_path.hpp"
#include "experiments/areas/area_reader.hpp"
#include "experiments/kinds/bases.hpp"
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
  CoverageSpec(const JsonReader& e, const KindContext& context);

  const ExperimentKind& kind() const override { return coverage_kind(); }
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
    if (!recipe->pattern->plugin.empty()) h = hash_combine(h, fnv1a("plugin:" + recipe->pattern->plugin));
    t.seed = hash_combine(h, t.seed_index);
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

  // What a trial flies, before the search figures: a pure function of the
  // trial's parameters (not of its seed).
  struct Planned {
    std::vector<Vec3> path;
    MissionTiming timing;
    std::optional<double> angle;
    double plan_ms = 0.0;
    CoverageFigures cover;
    SortiePlan sorties;  // the battery sorties, with the energy
  };

  std::shared_ptr<const Planned> plan_trial(const Trial& t, const CoverageRecipe& r) const {
    auto out = std::make_shared<Planned>();
    const auto start = std::chrono::steady_clock::now();
    const auto pattern = r.pattern->make(r.pattern_params);
    CoverageRequest request{r.region->area, r.sweep_width_m, r.altitude_m, r.sweep_angle.degrees, datum_};
    if (r.target) request.prior = r.target->grid.get();
    request.home = r.region->home;
    if (r.budget) request.budget_m = planning_budget_m(r, t.profile);
    MissionTiming timing;
    std::vector<Vec3> path;
    if (!r.pattern->directional) request.direction_deg.reset();  // it would be ignored: not reported either
    // "best" picks a direction by time, turns or length; a prior-aware
    // pattern picks its own by the prior (it tries several directions).
    if (r.sweep_angle.best && r.pattern->needs_prior) request.direction_deg.reset();
    if (r.sweep_angle.best && r.pattern->directional && !r.pattern->needs_prior) {
      // Every candidate direction, the best by the objective (first on ties).
      double best = 0.0;
      bool found = false;
      std::string last_error;
      for (double angle : candidate_angles(r.region->area)) {
        request.direction_deg = angle;
        std::vector<Vec3> p;
        try {
          p = pattern->plan(request);
        } catch (const std::invalid_argument& e) {
          last_error = e.what();
          continue;
        }
        const MissionTiming m =
            time_mission(r.region->home, p, r.speed_m_s, t.profile, home_legs(r.region->home, p, r.region->area.keep_out));
        const double score = objective_ == Objective::turns         ? count_turns(p)
                             : objective_ == Objective::path_length ? path_length(p)
                                                                    : m.flight_time_s;
        if (!found || score < best) {
          found = true, best = score, path = std::move(p), timing = m;
          out->angle = angle;
        }
      }
      if (!found) throw std::invalid_argument(last_error);
    } else {
      path = pattern->plan(request);
      out->angle = request.direction_deg;
    }
    // The budget: the search stops there (return and landing follow).
    if (r.budget && r.budget->path_length_m) {
      path = cut_to_length(r.region->home, path, *r.budget->path_length_m);
    } else if (r.budget && r.budget->flight_time_s) {
      path = cut_to_mission_time(r.region->home, path, r.speed_m_s, t.profile, *r.budget->flight_time_s);
      if (path.empty()) throw std::invalid_argument("the flight_time_s budget does not even cover the takeoff");
    }
    // One pass times the final path and integrates its energy (the same
    // times as time_mission); the sorties reuse it when one battery suffices.
    const std::vector<Ring>& zones = r.region->area.keep_out;
    const HomeLegs legs = home_legs(r.region->home, path, zones);
    const std::vector<Vec2> bases = r.bases ? *r.bases : std::vector<Vec2>{};
    FlightFigures single;
    if (bases.empty()) {
      single = fly_mission(r.region->home, path, r.region->home, r.speed_m_s, t.profile, legs);
      timing = single.timing;
    } else {
      // flight_time_s keeps its meaning (back home); the sorties land at the nearest base.
      timing = time_mission(r.region->home, path, r.speed_m_s, t.profile, legs);
      if (!path.empty()) {
        const BaseRoute land = nearest_base(xy(path.back()), bases, zones);
        single = fly_mission(r.region->home, path, land.base, r.speed_m_s, t.profile, {legs.outbound, land.corners});
      }
    }
    out->sorties = plan_sorties({r.region->home, &path, r.speed_m_s, &t.profile, bases, &zones}, &single);
    out->plan_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    out->cover = coverage_figures(r.region->area, path, r.sweep_width_m);
    out->path = std::move(path);
    out->timing = timing;
    return out;
  }

  // Trials that differ only in their seed fly the same plan: with several
  // seeds (sampled targets) it is made once and shared (the last few kept);
  // a thread that needs a plan another is still making makes its own.
  std::shared_ptr<const Planned> planned(const Trial& t, const CoverageRecipe& r) const {
    if (t.experiment == nullptr || t.experiment->seeds < 2) return plan_trial(t, r);
    const std::uint64_t group = t.index - t.seed_index;  // the seeds axis is the innermost
    const std::string id = t.algorithm + "|" + t.params;
    std::promise<std::shared_ptr<const Planned>> promise;
    {
      std::unique_lock<std::mutex> lock(cache_mu_);
      for (const CacheEntry& e : cache_)
        if (e.group == group && e.id == id) {
          const auto future = e.plan;
          lock.unlock();
          // Made already: shared. Still being made by another thread: made
          // here too rather than waited for (the plan is a function of the
          // recipe alone, so both are the same; waiting would serialise the
          // workers on every group's first plan).
          if (future.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
            return future.get();  // rethrows the planning error, as for the first seed
          return plan_trial(t, r);
        }
      cache_.push_back({group, id, promise.get_future().share()});
      if (cache_.size() > 16) cache_.pop_front();
    }
    try {
      auto plan = plan_trial(t, r);
      promise.set_value(plan);
      return plan;
    } catch (...) {
      promise.set_exception(std::current_exception());
      throw;
    }
  }

  void run(const Trial& t, const RunFlags& flags, ResultRow& row) const override {
    const auto& r = static_cast<const CoverageRecipe&>(*t.recipe);
    const std::shared_ptr<const Planned> plan = planned(t, r);
    const std::vector<Vec3>& path = plan->path;
    const MissionTiming& timing = plan->timing;
    if (plan->angle) row.set_real(Column::sweep_angle_deg, *plan->angle);
    row.set_real(Column::plan_time_ms, plan->plan_ms);
    row.set_text(Column::status, "ok");
    row.set_integer(Column::waypoints, static_cast<std::int64_t>(path.size()));
    const double length = path_length(path);
    row.set_real(Column::path_length_m, length);
    row.set_integer(Column::turns, count_turns(path));
    row.set_real(Column::mission_time_s, timing.mission_time_s);
    row.set_real(Column::rtl_time_s, timing.rtl_time_s);
    row.set_real(Column::flight_time_s, timing.flight_time_s);
    const CoverageFigures& cover = plan->cover;
    row.set_real(Column::coverage_ratio, cover.coverage_ratio);
    row.set_real(Column::area_m2, cover.area_m2);
    row.set_real(Column::covered_area_m2, cover.covered_area_m2);
    row.set_real(Column::overlap_ratio, cover.overlap_ratio);
    const SortiePlan& sorties = plan->sorties;
    row.set_real(Column::energy_wh, sorties.energy_wh());
    row.set_real(Column::mean_power_w, sorties.mean_power_w());
    row.set_integer(Column::sorties, static_cast<std::int64_t>(sorties.sorties.size()));
    row.set_real(Column::total_time_s, sorties.total_time_s);
    row.set_real(Column::transit_m, sorties.transit_m);
    if (r.camera) {
      const CameraFootprint f = camera_footprint(*r.camera, r.altitude_m);
      row.set_real(Column::gsd_cm_px, f.gsd_m_px * 100.0);
      row.set_integer(Column::photos, static_cast<std::int64_t>(std::floor(length / f.trigger_distance_m)) + 1);
    }
    if (r.target) fill_search_figures(t, r, path, flags, row);
    if (flags.keep_path) row.path = path;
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

  static void fill_search_figures(const Trial& t, const CoverageRecipe& r, const std::vector<Vec3>& path,
                                  const RunFlags& flags, ResultRow& row) {
    const RegionTarget& target = *r.target;
    const TimedPath flown = time_search_path(r.region->home, path, r.speed_m_s, t.profile);
    const DetectionModel model = target.spec->detection.model(r.sweep_width_m, r.altitude_m);
    const SearchFigures f = evaluate_search(*target.grid, flown, model, target.poa, flags.keep_curve ? 500 : 0);
    row.set_real(Column::poa, target.poa);
    row.set_real(Column::pos, f.pos);
    if (f.t_pos50_s) row.set_real(Column::t_pos50_s, *f.t_pos50_s);
    if (f.t_pos90_s) row.set_real(Column::t_pos90_s, *f.t_pos90_s);
    if (f.etd_s) row.set_real(Column::etd_s, *f.etd_s);
    if (const std::size_t n = target.spec->targets_per_trial; n > 0) {
      Rng rng(t.seed);
      const std::vector<Vec2> targets = sample_targets(target.spec->prior, r.region->area, *target.grid, n, rng);
      const TargetFigures found = find_targets(targets, flown, model, rng);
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
                             Column::overlap_ratio,  Column::sweep_angle_deg, Column::energy_wh,
                             Column::mean_power_w,   Column::sorties,       Column::total_time_s,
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
    if (target_) {
      s.metrics.push_back({Column::pos, 4});
      s.metrics.push_back({Column::t_pos50_s, 1});
      if (target_->targets_per_trial > 0) s.metrics.push_back({Column::found_pct, 1});
    }
    return s;
  }

 private:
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
  std::vector<Axis<CoverageRecipe>> axes_;
  std::optional<TargetSpec> target_;
  std::vector<std::shared_ptr<const RegionTarget>> region_targets_;  // per region, with a target
  std::optional<Budget> budget_;
  std::vector<std::vector<Vec2>> bases_;  // per region; empty: home
  mutable std::mutex cache_mu_;
  struct CacheEntry {
    std::uint64_t group;
    std::string id;
    std::shared_future<std::shared_ptr<const Planned>> plan;
  };
  mutable std::deque<CacheEntry> cache_;
};

CoverageSpec::CoverageSpec(const JsonReader& e, const KindContext& context)
    : scenario_seed_(context.scenario_seed), experiment_(context.experiment), vehicle_(*context.vehicle) {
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
  altitude_m_ = e.at("altitude_m").as_positive_list();
  speed_m_s_ = e.at("speed_m_s").as_positive_list();
  if (auto b = e.find("bases")) bases_ = read_bases(*b, regions_, *context.geo);
  check_battery_reach(e.has("bases") ? e.at("bases") : e.at("regions"), vehicle_, regions_,
                      bases_.empty() ? std::vector<std::vector<Vec2>>(regions_.size()) : bases_, altitude_m_,
                      speed_m_s_);
  const JsonReader pats = e.at("patterns");
  if (!pats.value().is_string() && !pats.value().is_array()) pats.fail("expected an array of pattern names, got " + pats.type_name());
  const std::size_t np = pats.value().is_array() ? pats.array_size() : 1;
  if (np == 0) pats.fail("expected at least one pattern");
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
  axes_.push_back(number_axis("speed_m_s", speed_m_s_, &CoverageRecipe::speed_m_s));
  add_vehicle_axes(axes_, vehicle_);
  axes_.push_back({{"patterns", configurations(patterns_), true}, [this](std::uint64_t i, CoverageRecipe& r, Trial& t) {
                     const AlgorithmConfig c = configuration(patterns_, i);
                     r.pattern = find_pattern(c.algorithm->name);
                     r.pattern_params = with_defaults(r.pattern->params, c.params);
                     t.algorithm = c.algorithm->name;
                     t.add_label(c.label);
                   }});
}

class CoverageKind final : public ExperimentKind {
 public:
  std::string_view name() const override { return "coverage"; }
  std::vector<std::string> keys() const override {
    return {"regions",         "sweep_width_m", "camera", "sweep_angle_deg", "best_angle_objective",
            "no_fly_margin_m", "datum",         "altitude_m", "speed_m_s",   "patterns",
            "target",          "budget",        "bases"};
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
