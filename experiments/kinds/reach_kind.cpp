// Reach experiments (kind "reach").
#include "experiments/kinds/reach_kind.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "core/kinematics/mission_timing.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/planners/plan_progress.hpp"
#include "core/random/fnv1a.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"
#include "core/world/generator_registry.hpp"
#include "core/world/thesis_world.hpp"
#include "experiments/areas/building_file.hpp"
#include "experiments/areas/terrain_world.hpp"
#include "experiments/kinds/sweep_axes.hpp"

namespace sarbench {

namespace {

Vec3 read_vec3(const JsonReader& r) {
  if (r.array_size() != 3) r.fail("expected [x, y, z], an array of 3 numbers");
  return {r.at(std::size_t{0}).as_number(), r.at(std::size_t{1}).as_number(), r.at(std::size_t{2}).as_number()};
}

Obstacle read_obstacle(const JsonReader& r) {
  r.expect_object();
  const JsonReader kind = r.at("kind");
  const std::string k = kind.as_string();
  if (k == "cylinder" || k == "cone") {
    r.allow_keys({"kind", "base", "radius", "height"});
    const Vec3 base = read_vec3(r.at("base"));
    const double rad = r.at("radius").as_positive(), h = r.at("height").as_positive();
    return k == "cylinder" ? make_cylinder(base, rad, h) : make_cone(base, rad, h);
  }
  if (k == "sphere") {
    r.allow_keys({"kind", "centre", "radius"});
    return make_sphere(read_vec3(r.at("centre")), r.at("radius").as_positive());
  }
  if (k == "box") {
    r.allow_keys({"kind", "centre", "size", "yaw_deg"});
    const JsonReader size = r.at("size");
    const Vec3 s = read_vec3(size);
    if (!(s.x > 0 && s.y > 0 && s.z > 0)) size.fail("box sizes must all be greater than 0");
    return make_box(read_vec3(r.at("centre")), s, r.has("yaw_deg") ? r.at("yaw_deg").as_number() : 0.0);
  }
  kind.fail("unknown obstacle kind \"" + k + "\"; known kinds: cylinder, cone, sphere, box");
}

// A generator with one sweep axis per declared parameter (defaults filled).
struct GeneratorSpec {
  const GeneratorEntry* entry = nullptr;
  std::vector<NamedAxis> params;  // in declared order
};

GeneratorSpec read_generator(const JsonReader& r) {
  r.expect_object();
  GeneratorSpec g;
  g.entry = find_generator(read_known_name(r.at("kind"), generator_names(), "generator"));
  std::vector<std::string> keys = {"kind"};
  for (const ParamInfo& p : g.entry->params) keys.push_back(p.name);
  r.allow_keys(keys);
  const std::vector<NamedAxis> given = read_param_axes(r, g.entry->params, "generator " + g.entry->name, {"kind"});
  for (const ParamInfo& p : g.entry->params) {
    NamedAxis axis{p.name, {p.default_value}};
    for (const NamedAxis& a : given)
      if (a.name == p.name) axis.values = a.values;
    g.params.push_back(std::move(axis));
  }
  return g;
}

// Limits, in AlgorithmSpec::limits order (labelled only when swept).
enum ReachLimit : std::size_t { kMaxIterations, kTimeLimit, kMemoryLimit, kProgressInterval, kProgressEvery };

// A planner entry: its name, parameters, limits and objective.
struct ReachPlanner {
  AlgorithmSpec spec;
  PlanObjective objective = PlanObjective::first_solution;
};

std::vector<std::string> objective_names() {
  return {to_string(PlanObjective::first_solution), to_string(PlanObjective::path_length),
          to_string(PlanObjective::flight_time)};
}

std::vector<double> read_whole_positive(const JsonReader& it, const char* what) {
  std::vector<double> values = it.as_positive_list();
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (std::floor(v) != v || v > 1e12) (it.value().is_array() ? it.at(i) : it).fail(std::string("expected a whole number of ") + what);
  }
  return values;
}

ReachPlanner read_planner(const JsonReader& r) {
  ReachPlanner p;
  if (r.value().is_string()) {
    p.spec.name = read_known_name(r, planner_names(), "planner");
    p.spec.limits = {{"max_iterations", {10000}},
                     {"time_limit_s", {10}},
                     {"memory_limit_mb", {4096}},
                     {"progress_interval_s", {0.01}},
                     {"progress_every_iterations", {0}}};
    return p;
  }
  r.allow_keys({"name", "params", "max_iterations", "time_limit_s", "memory_limit_mb", "objective",
                "progress_interval_s", "progress_every_iterations"});
  p = read_planner(r.at("name"));
  const PlannerEntry* entry = find_planner(p.spec.name);
  if (auto params = r.find("params")) p.spec.params = read_param_axes(*params, entry->params, "planner " + p.spec.name);
  if (auto o = r.find("objective")) {
    parse_objective(read_known_name(*o, objective_names(), "objective"), p.objective);
    if (p.objective != PlanObjective::first_solution && !planner_optimises(*entry)) {
      std::string optimising;
      for (const PlannerEntry& e : planner_entries())
        if (planner_optimises(e)) optimising += (optimising.empty() ? "" : ", ") + e.name;
      o->fail("planner " + p.spec.name + " stops at its first solution and optimises no objective; " +
              "the planners that do: " + optimising);
    }
  }
  const bool optimising = p.objective != PlanObjective::first_solution;
  if (auto it = r.find("max_iterations")) p.spec.limits[kMaxIterations].values = read_whole_positive(*it, "iterations");
  if (auto t = r.find("time_limit_s")) {
    if (optimising)
      for (std::size_t i = 0; i < (t->value().is_array() ? t->array_size() : 1); ++i) {
        const JsonReader v = t->value().is_array() ? t->at(i) : *t;
        if (v.value().is_number() && !(v.as_number() > 0.0))
          v.fail("must be greater than 0 with objective " + std::string(to_string(p.objective)) +
                 ": the planner refines its path until this many seconds (or max_iterations); did you mean to "
                 "leave it out (default 10 s)?");
      }
    p.spec.limits[kTimeLimit].values = t->as_positive_list();
  }
  if (auto m = r.find("memory_limit_mb")) p.spec.limits[kMemoryLimit].values = m->as_positive_list();
  if (auto pi = r.find("progress_interval_s")) {
    for (std::size_t i = 0; i < (pi->value().is_array() ? pi->array_size() : 1); ++i) {
      const JsonReader v = pi->value().is_array() ? pi->at(i) : *pi;
      if (v.value().is_number() && !(v.as_number() > 0.0))
        v.fail("must be greater than 0: seconds of planning time between two progress samples (default 0.01); "
               "for a sample every N iterations, use progress_every_iterations");
    }
    p.spec.limits[kProgressInterval].values = pi->as_positive_list();
  }
  if (auto pe = r.find("progress_every_iterations"))
    p.spec.limits[kProgressEvery].values = read_whole_positive(*pe, "iterations between progress samples");
  return p;
}

class ReachSpec final : public KindSpec {
  // Fails at `at` when p is below the terrain or within the UAV radius
  // plus the clearance of it; returns when the terrain is not the problem.
  void terrain_problem(const JsonReader& at, const char* what, Vec3 p, double radius) const;

 public:
  ReachSpec(const JsonReader& e, const KindContext& context);

  const ExperimentKind& kind() const override { return reach_kind(); }
  std::vector<SweepAxisInfo> axes() const override { return axis_infos(axes_); }

  void decode(const std::vector<std::uint64_t>& digits, Trial& t) const override {
    auto r = std::make_shared<ReachRecipe>();
    r->world = world_;
    r->start = start_;
    r->goal = goal_;
    r->generator_values.resize(generators_.size());
    apply_axes(axes_, digits, *r, t);
    // World identity: generator values and seed index; the planner
    // configuration is not part of it, so all planners of a seed index fly
    // the same generated world.
    std::uint64_t h = hash_combine(scenario_seed_, fnv1a(experiment_));
    for (std::size_t g = 0; g < generators_.size(); ++g) {
      for (const ParamInfo& p : generators_[g].entry->params)
        h = hash_combine(h, std::bit_cast<std::uint64_t>(r->generator_values[g].at(p.name)));
      // A plugin's generator: its plugin's name and version too (built-ins
      // add nothing, so their seeds are unchanged).
      if (!generators_[g].entry->plugin.empty()) h = hash_combine(h, fnv1a("plugin:" + generators_[g].entry->plugin));
    }
    r->world_seed = hash_combine(h, t.seed_index);
    std::uint64_t s = hash_combine(r->world_seed, fnv1a(r->world_params));
    for (double v : {r->goal_tolerance_m, r->uav_radius_m, r->speed_m_s}) s = hash_combine(s, std::bit_cast<std::uint64_t>(v));
    s = hash_combine(s, fnv1a(t.algorithm));
    s = hash_combine(s, fnv1a(t.params));
    if (!r->planner->plugin.empty()) s = hash_combine(s, fnv1a("plugin:" + r->planner->plugin));
    t.seed = hash_combine(s, static_cast<std::uint64_t>(r->max_iterations));
    const GeneratorContext ctx{world_.bounds_min, world_.bounds_max, start_, goal_, r->uav_radius_m};
    for (std::size_t g = 0; g < generators_.size(); ++g) {
      const WorldSpec part = generators_[g].entry->generate(r->generator_values[g], ctx, hash_combine(r->world_seed, g));
      r->world.obstacles.insert(r->world.obstacles.end(), part.obstacles.begin(), part.obstacles.end());
    }
    t.recipe = std::move(r);
  }

  void fill_identity(const Trial& t, ResultRow& row) const override {
    row.set_text(Column::region, "world");
    row.set_real(Column::speed_m_s, static_cast<const ReachRecipe&>(*t.recipe).speed_m_s);
  }

  void run(const Trial& t, const RunFlags& flags, ResultRow& row) const override {
    const auto& r = static_cast<const ReachRecipe&>(*t.recipe);
    CollisionChecker checker(r.world, r.uav_radius_m);
    const std::unique_ptr<Planner> planner = r.planner->make(r.planner_params);
    PlanRequest req;
    req.start = r.start;
    req.goal = r.goal;
    req.goal_tolerance = r.goal_tolerance_m;
    req.seed = t.seed;
    req.max_iterations = r.max_iterations;
    req.time_limit_s = r.time_limit_s;
    req.record_tree = flags.keep_tree;
    req.objective = r.objective;
    req.flight_limits = path_limits(t.profile, r.speed_m_s);
    const bool optimising = r.objective != PlanObjective::first_solution;
    if (optimising) {
      req.progress_interval_s = r.progress_interval_s;
      req.progress_every_iterations = r.progress_every_iterations;
    }
    PlanResult res = planner->plan(req, checker);
    row.set_text(Column::status, to_string(res.status));
    row.set_integer(Column::iterations, res.iterations);
    row.set_integer(Column::tree_nodes, res.tree_nodes);
    row.set_integer(Column::collision_checks, res.collision_checks);
    row.set_real(Column::plan_time_ms, res.plan_time_ms);
    if (std::isfinite(res.walk_length_m)) row.set_real(Column::walk_length_m, res.walk_length_m);
    if (res.status == PlanStatus::ok) {
      row.set_integer(Column::waypoints, static_cast<std::int64_t>(res.path.size()));
      row.set_real(Column::path_length_m, path_length(res.path));
      row.set_integer(Column::turns, count_turns(res.path));
      row.set_real(Column::min_clearance_m, checker.path_clearance(res.path));
      // Start and goal are airborne: fly the path from hover to hover.
      const double flight = traverse_time(res.path, path_limits(t.profile, r.speed_m_s));
      row.set_real(Column::mission_time_s, flight);
      row.set_real(Column::flight_time_s, flight);
    }
    if (optimising) {
      row.set_text(Column::objective, to_string(r.objective));
      row.set_real(Column::time_limit_s, r.time_limit_s);
      // Figures a planner does not let us read stay empty.
      auto set_known = [&row](Column c, double v) {
        if (std::isfinite(v)) row.set_real(c, v);
      };
      if (res.first_iterations >= 0) {
        set_known(Column::first_path_length_m, res.first_length_m);
        set_known(Column::first_flight_time_s, res.first_flight_time_s);
        row.set_integer(Column::first_solution_iterations, res.first_iterations);
      }
      if (!res.progress.empty()) {
        set_known(Column::best_path_length_m, res.progress.back().best_length_m);
        set_known(Column::best_flight_time_s, res.progress.back().best_flight_time_s);
      }
      const bool by_time = r.objective == PlanObjective::flight_time;
      for (auto [share, column] : {std::pair{0.1, Column::cost_at10}, std::pair{0.5, Column::cost_at50},
                                   std::pair{1.0, Column::cost_at100}}) {
        const ProgressSample* at = progress_at(res.progress, share * r.time_limit_s);
        const double cost = at ? (by_time ? at->best_flight_time_s : at->best_length_m) : NAN;
        if (std::isfinite(cost)) row.set_real(column, cost);
      }
      row.progress = std::move(res.progress);
    }
    if (flags.keep_path) row.path = std::move(res.path);
    if (flags.keep_tree) row.tree_edges = std::move(res.tree_edges);
  }

  std::vector<Column> metric_columns() const override {
    return {Column::iterations,    Column::waypoints,     Column::path_length_m,    Column::turns,
            Column::mission_time_s, Column::flight_time_s, Column::tree_nodes,       Column::collision_checks,
            Column::walk_length_m, Column::min_clearance_m, Column::first_path_length_m,
            Column::first_flight_time_s, Column::first_solution_iterations, Column::best_path_length_m,
            Column::best_flight_time_s, Column::cost_at10, Column::cost_at50, Column::cost_at100};
  }

  TrialIsolation isolation(const Trial& t) const override {
    const auto& r = static_cast<const ReachRecipe&>(*t.recipe);
    return {r.planner->process_isolation, r.time_limit_s, r.memory_limit_mb};
  }

  SummaryStyle summary() const override {
    return {{Column::experiment, Column::algorithm, Column::params},
            {{Column::iterations, 0}, {Column::path_length_m, 1}, {Column::turns, 0}, {Column::flight_time_s, 1}},
            SummaryStyle::Aggregate::median_iqr};
  }

 private:
  std::uint64_t scenario_seed_;
  std::string experiment_;
  VehicleSpec vehicle_;
  WorldSpec world_;  // bounds and explicit obstacles
  std::vector<GeneratorSpec> generators_;
  Vec3 start_{}, goal_{};
  std::vector<double> goal_tolerance_m_, uav_radius_m_, speed_m_s_;
  std::vector<AlgorithmSpec> planners_;
  std::vector<PlanObjective> objectives_;  // one per planner entry
  std::vector<Axis<ReachRecipe>> axes_;
};

ReachSpec::ReachSpec(const JsonReader& e, const KindContext& context)
    : scenario_seed_(context.scenario_seed), experiment_(context.experiment), vehicle_(*context.vehicle) {
  const JsonReader w = e.at("world");
  w.allow_keys({"preset", "bounds", "obstacles", "generators", "buildings", "terrain"});
  if (auto preset = w.find("preset")) {
    if (preset->as_string() != "thesis") preset->fail("unknown world preset \"" + preset->as_string() + "\"; known presets: thesis");
    if (w.has("buildings")) w.at("buildings").fail("a world is a \"preset\" or has \"buildings\", not both");
    if (w.has("terrain")) w.at("terrain").fail("a world is a \"preset\" or has a \"terrain\", not both");
    world_ = thesis_world();
  } else if (!w.has("bounds") && !w.has("buildings") && !w.has("terrain")) {
    w.fail("missing required key \"bounds\" (or a \"preset\", \"buildings\" or a \"terrain\")");
  }
  // The ground from an elevation model: its window bounds the world unless
  // "bounds" are given. Buildings and generators stand on flat ground (z =
  // 0, the bounds' floor), which a terrain world does not have.
  std::optional<TerrainWorld> terrain;
  if (auto t = w.find("terrain")) {
    if (w.has("buildings"))
      w.at("buildings").fail("buildings stand on flat ground at z = 0, which a world with a \"terrain\" does not "
                             "have; give one or the other");
    if (w.has("generators"))
      w.at("generators").fail("world generators place their solids on flat ground (the bounds' floor), which a "
                              "world with a \"terrain\" does not have; give obstacles[] (z in metres above sea "
                              "level) instead");
    const std::vector<double> radii =
        e.has("uav_radius_m") ? e.at("uav_radius_m").as_positive_list() : std::vector<double>{1.0};
    terrain = read_terrain_world(*t, *context.geo, *std::max_element(radii.begin(), radii.end()));
    world_.bounds_min = terrain->bounds_min;
    world_.bounds_max = terrain->bounds_max;
    world_.terrain = terrain->mesh;
    world_.terrain_clearance_m = terrain->clearance_m;
  }
  // Buildings from a GIS file: their footprints and heights bound the
  // world unless "bounds" are given.
  if (auto b = w.find("buildings")) {
    BuildingWorld buildings = read_building_world(*b, *context.geo);
    world_.bounds_min = buildings.bounds_min;
    world_.bounds_max = buildings.bounds_max;
    world_.obstacles = std::move(buildings.buildings);
    if (!buildings.skipped.empty() && context.warnings)
      context.warnings->push_back(b->at("file").file() + ": " + b->at("file").pointer() + ": " + b->at("file").as_string() +
                                  ": skipped the features that are not polygons (" + buildings.skipped + ")");
  }
  if (auto b = w.find("bounds")) {
    b->allow_keys({"min", "max"});
    world_.bounds_min = read_vec3(b->at("min"));
    world_.bounds_max = read_vec3(b->at("max"));
    const Vec3 lo = world_.bounds_min, hi = world_.bounds_max;
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) b->at("max").fail("bounds max must exceed min on every axis");
    if (terrain) require_inside_terrain(*b, *terrain, lo, hi);
  }
  if (auto obs = w.find("obstacles")) {
    const std::size_t n = obs->array_size();
    for (std::size_t i = 0; i < n; ++i) world_.obstacles.push_back(read_obstacle(obs->at(i)));
  }
  const std::optional<JsonReader> gens = w.find("generators");
  if (gens) {
    const std::size_t n = gens->array_size();
    for (std::size_t i = 0; i < n; ++i) generators_.push_back(read_generator(gens->at(i)));
  }
  const JsonReader start = e.at("start"), goal = e.at("goal");
  start_ = read_vec3(start);
  goal_ = read_vec3(goal);
  goal_tolerance_m_ = e.at("goal_tolerance_m").as_positive_list();
  uav_radius_m_ = e.has("uav_radius_m") ? e.at("uav_radius_m").as_positive_list() : std::vector<double>{1.0};
  speed_m_s_ = e.has("speed_m_s") ? e.at("speed_m_s").as_positive_list() : std::vector<double>{5.0};

  // Start and goal must be free for every UAV radius in the sweep.
  for (double radius : uav_radius_m_) {
    CollisionChecker checker(world_, radius);
    for (auto [p, at, what] : {std::tuple{start_, &start, "start"}, std::tuple{goal_, &goal, "goal"}}) {
      // Under the ground first: the bounds' floor is the lowest ground.
      if (world_.terrain && !checker.above_ground(p) && std::isfinite(world_.terrain->height({p.x, p.y})))
        terrain_problem(*at, what, p, radius);
      if (!checker.inside_bounds(p)) at->fail(std::string(what) + " lies outside the world bounds");
      if (world_.terrain && !checker.point_valid(p)) terrain_problem(*at, what, p, radius);
      if (!checker.point_valid(p)) {
        std::ostringstream s;
        s << what << " is in collision with an obstacle (UAV radius " << radius << " m)";
        at->fail(s.str());
      }
    }
  }
  // Every generator setting must be placeable (tried with a fixed seed).
  const GeneratorContext ctx{world_.bounds_min, world_.bounds_max, start_, goal_, uav_radius_m_.front()};
  for (std::size_t g = 0; g < generators_.size(); ++g) {
    const GeneratorSpec& gen = generators_[g];
    std::vector<std::size_t> idx(gen.params.size(), 0);
    std::size_t tried = 0;
    for (bool more = true; more && tried < 256; ++tried) {
      ParamValues v;
      for (std::size_t k = 0; k < idx.size(); ++k) v[gen.params[k].name] = gen.params[k].values[idx[k]];
      try {
        gen.entry->generate(v, ctx, hash_combine(scenario_seed_, g));
      } catch (const std::invalid_argument& ex) {
        gens->at(g).fail(ex.what());
      }
      more = false;
      for (std::size_t k = idx.size(); k-- > 0;) {
        if (++idx[k] < gen.params[k].values.size()) {
          more = true;
          break;
        }
        idx[k] = 0;
      }
    }
  }
  const JsonReader planners = e.at("planners");
  const std::size_t n = planners.array_size();
  if (n == 0) planners.fail("expected at least one planner; known planners: " + join(planner_names()));
  for (std::size_t i = 0; i < n; ++i) {
    ReachPlanner p = read_planner(planners.at(i));
    planners_.push_back(std::move(p.spec));
    objectives_.push_back(p.objective);
  }

  // Axes, outermost first: every generator parameter, goal tolerance, UAV
  // radius, speed, vehicle, planner configuration.
  for (std::size_t g = 0; g < generators_.size(); ++g)
    for (const NamedAxis& a : generators_[g].params) {
      Axis<ReachRecipe> axis;
      axis.info = {"world." + generators_[g].entry->name + "." + a.name, a.values.size(), true};
      axis.apply = [this, g, &a](std::uint64_t i, ReachRecipe& r, Trial& t) {
        r.generator_values[g][a.name] = a.values[i];
        if (a.values.size() > 1) t.add_param(generators_[g].entry->name + "." + a.name, a.values[i]);
      };
      axes_.push_back(std::move(axis));
    }
  axes_.push_back(number_axis("goal_tolerance_m", goal_tolerance_m_, &ReachRecipe::goal_tolerance_m));
  axes_.push_back(number_axis("uav_radius_m", uav_radius_m_, &ReachRecipe::uav_radius_m));
  axes_.push_back(number_axis("speed_m_s", speed_m_s_, &ReachRecipe::speed_m_s));
  add_vehicle_axes(axes_, vehicle_);
  axes_.push_back({{"planner configurations", configurations(planners_), true},
                   [this](std::uint64_t i, ReachRecipe& r, Trial& t) {
                     const AlgorithmConfig c = configuration(planners_, i);
                     r.planner = find_planner(c.algorithm->name);
                     r.planner_params = with_defaults(r.planner->params, c.params);
                     r.max_iterations = static_cast<std::int64_t>(c.limits[kMaxIterations]);
                     r.time_limit_s = c.limits[kTimeLimit];
                     r.memory_limit_mb = c.limits[kMemoryLimit];
                     r.objective = objectives_[static_cast<std::size_t>(c.algorithm - planners_.data())];
                     r.progress_interval_s = c.limits[kProgressInterval];
                     r.progress_every_iterations = static_cast<std::int64_t>(c.limits[kProgressEvery]);
                     r.world_params = t.params;
                     t.algorithm = c.algorithm->name;
                     t.add_label(c.label);
                   }});
}

void ReachSpec::terrain_problem(const JsonReader& at, const char* what, Vec3 p, double radius) const {
  const double ground = world_.terrain->height({p.x, p.y});
  std::ostringstream s;
  s << what << " (" << p.x << ", " << p.y << ", " << p.z << ")";
  if (!(p.z > ground)) {
    s << " is " << ground - p.z << " m below the ground (the terrain is " << ground << " m high there; a terrain "
      << "world's z is metres above sea level)";
    at.fail(s.str());
  }
  WorldSpec ground_only{world_.bounds_min, world_.bounds_max, {}, world_.terrain, world_.terrain_clearance_m};
  CollisionChecker terrain(ground_only, radius);
  if (terrain.point_valid(p)) return;
  s << " is " << terrain.clearance(p) << " m from the terrain, within uav_radius_m " << radius << " + clearance_m "
    << world_.terrain_clearance_m << " of it: raise it (the ground is " << ground << " m high there)";
  at.fail(s.str());
}

class ReachKind final : public ExperimentKind {
 public:
  std::string_view name() const override { return "reach"; }
  std::vector<std::string> keys() const override {
    return {"world", "start", "goal", "goal_tolerance_m", "uav_radius_m", "speed_m_s", "planners"};
  }
  std::shared_ptr<const KindSpec> parse(const JsonReader& e, const KindContext& context) const override {
    return std::make_shared<const ReachSpec>(e, context);
  }
};

}  // namespace

const ExperimentKind& reach_kind() {
  static const ReachKind kind;
  return kind;
}

}  // namespace sarbench
