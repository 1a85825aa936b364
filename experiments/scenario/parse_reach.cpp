// Reach experiments: a 3D world (preset, explicit obstacles, seeded
// generators), start, goal, tolerances and the planners to compare.
#include "experiments/scenario/parse_reach.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/planners/planner_registry.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"
#include "core/world/thesis_world.hpp"
#include "core/world/world_generators.hpp"

namespace sarbench {

std::uint64_t PlannerSpec::configurations() const {
  std::uint64_t n = max_iterations.size() * time_limit_s.size();
  for (const NamedAxis& a : params) n *= a.values.size();
  return n;
}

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

struct GeneratorParam {
  const char* name;
  double default_value;
  double min;
  bool integer;
};
const std::vector<GeneratorParam> kForestParams = {
    {"count", 100, 1, true},          {"radius_min_m", 1, 0, false},   {"radius_max_m", 3, 0, false},
    {"height_min_m", 10, 0, false},   {"height_max_m", 30, 0, false},  {"clearance_m", 3, 0, false},
    {"allow_overlap", 1, 0, true},     {"min_gap_m", 0, 0, false}};
const std::vector<GeneratorParam> kUrbanParams = {
    {"rows", 5, 1, true},          {"cols", 5, 1, true},          {"footprint_x_m", 12, 0, false},
    {"footprint_y_m", 12, 0, false}, {"street_width_m", 6, 0, false}, {"height_min_m", 10, 0, false},
    {"height_max_m", 40, 0, false},  {"yaw_max_deg", 0, 0, false},  {"clearance_m", 2, 0, false}};

const std::vector<GeneratorParam>& generator_params(const std::string& kind) {
  return kind == "forest" ? kForestParams : kUrbanParams;
}

double value_of(const std::vector<double>& values, const std::string& kind, const char* name) {
  const auto& params = generator_params(kind);
  for (std::size_t i = 0; i < params.size(); ++i)
    if (std::string(params[i].name) == name) return values[i];
  throw std::logic_error("no generator parameter " + std::string(name));
}

WorldSpec generate(const GeneratorSpec& g, const std::vector<double>& v, const WorldSpec& base, Vec3 start, Vec3 goal,
                   double uav_radius, std::uint64_t seed) {
  if (g.kind == "forest") {
    ForestParams p;
    p.bounds_min = base.bounds_min;
    p.bounds_max = base.bounds_max;
    p.count = static_cast<int>(value_of(v, g.kind, "count"));
    p.radius_min = value_of(v, g.kind, "radius_min_m");
    p.radius_max = value_of(v, g.kind, "radius_max_m");
    p.height_min = value_of(v, g.kind, "height_min_m");
    p.height_max = value_of(v, g.kind, "height_max_m");
    p.start = start;
    p.goal = goal;
    p.clearance_margin = value_of(v, g.kind, "clearance_m") + uav_radius;
    p.allow_overlap = value_of(v, g.kind, "allow_overlap") != 0.0;
    p.min_gap = value_of(v, g.kind, "min_gap_m");
    return make_forest(p, seed);
  }
  UrbanParams p;
  p.bounds_min = base.bounds_min;
  p.bounds_max = base.bounds_max;
  p.rows = static_cast<int>(value_of(v, g.kind, "rows"));
  p.cols = static_cast<int>(value_of(v, g.kind, "cols"));
  p.footprint_x = value_of(v, g.kind, "footprint_x_m");
  p.footprint_y = value_of(v, g.kind, "footprint_y_m");
  p.street_width = value_of(v, g.kind, "street_width_m");
  p.height_min = value_of(v, g.kind, "height_min_m");
  p.height_max = value_of(v, g.kind, "height_max_m");
  p.yaw_max_deg = value_of(v, g.kind, "yaw_max_deg");
  p.start = start;
  p.goal = goal;
  p.clearance_margin = value_of(v, g.kind, "clearance_m") + uav_radius;
  return make_urban(p, seed);
}

GeneratorSpec read_generator(const JsonReader& r) {
  r.expect_object();
  const JsonReader kind = r.at("kind");
  GeneratorSpec g;
  g.kind = kind.as_string();
  if (g.kind != "forest" && g.kind != "urban")
    kind.fail("unknown generator \"" + g.kind + "\"; known generators: forest, urban");
  std::vector<std::string> keys = {"kind"};
  for (const GeneratorParam& p : generator_params(g.kind)) keys.emplace_back(p.name);
  r.allow_keys(keys);
  for (const GeneratorParam& p : generator_params(g.kind)) {
    NamedAxis axis{p.name, {p.default_value}};
    if (auto item = r.find(p.name)) {
      axis.values = item->as_number_list();
      for (std::size_t i = 0; i < axis.values.size(); ++i) {
        const JsonReader at = item->value().is_array() ? item->at(i) : *item;
        const double x = axis.values[i];
        if (p.integer && std::floor(x) != x) at.fail("expected a whole number");
        if (x < p.min) {
          std::ostringstream s;
          s << "must be at least " << p.min << ", got " << x;
          at.fail(s.str());
        }
      }
    }
    g.params.push_back(std::move(axis));
  }
  return g;
}

PlannerSpec read_planner(const JsonReader& r) {
  if (r.value().is_string()) {
    PlannerSpec p;
    p.name = r.as_string();
    const auto names = planner_names();
    if (std::find(names.begin(), names.end(), p.name) == names.end()) {
      const std::string hint = closest_match(p.name, names);
      r.fail("unknown planner \"" + p.name + "\"" + (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") +
             "; known planners: " + join(names));
    }
    p.max_iterations = {10000};
    p.time_limit_s = {10};
    return p;
  }
  r.allow_keys({"name", "params", "max_iterations", "time_limit_s"});
  PlannerSpec p = read_planner(r.at("name"));
  const std::vector<ParamInfo> known = planner_params(p.name);
  if (auto params = r.find("params")) {
    params->expect_object();
    std::vector<std::string> names;
    for (const ParamInfo& i : known) names.push_back(i.name);
    for (auto it = params->value().begin(); it != params->value().end(); ++it) {
      const JsonReader item = params->at(it.key());
      const auto info = std::find_if(known.begin(), known.end(), [&](const ParamInfo& i) { return i.name == it.key(); });
      if (info == known.end()) {
        const std::string hint = closest_match(it.key(), names);
        item.fail("unknown parameter \"" + it.key() + "\" for planner " + p.name +
                  (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") + "; known parameters: " +
                  (names.empty() ? std::string("none") : join(names)));
      }
      NamedAxis axis{it.key(), item.as_number_list()};
      for (std::size_t i = 0; i < axis.values.size(); ++i) {
        const double x = axis.values[i];
        const JsonReader at = item.value().is_array() ? item.at(i) : item;
        if (x < info->min || x > info->max || (info->integer && std::floor(x) != x)) {
          std::ostringstream s;
          s << "must be " << (info->integer ? "a whole number " : "") << "in [" << info->min << ", " << info->max
            << "], got " << x;
          at.fail(s.str());
        }
      }
      p.params.push_back(std::move(axis));
    }
  }
  if (auto it = r.find("max_iterations")) {
    p.max_iterations = it->as_positive_list();
    for (std::size_t i = 0; i < p.max_iterations.size(); ++i)
      if (std::floor(p.max_iterations[i]) != p.max_iterations[i] || p.max_iterations[i] > 1e12)
        (it->value().is_array() ? it->at(i) : *it).fail("expected a whole number of iterations");
  }
  if (auto t = r.find("time_limit_s")) p.time_limit_s = t->as_positive_list();
  return p;
}

}  // namespace

WorldSpec build_world(const ReachSpec& reach, const std::vector<std::vector<double>>& generator_values, double uav_radius,
                      std::uint64_t world_seed) {
  WorldSpec world = reach.world;
  for (std::size_t g = 0; g < reach.generators.size(); ++g) {
    const WorldSpec part = generate(reach.generators[g], generator_values[g], reach.world, reach.start, reach.goal,
                                    uav_radius, hash_combine(world_seed, g));
    world.obstacles.insert(world.obstacles.end(), part.obstacles.begin(), part.obstacles.end());
  }
  return world;
}

ReachSpec read_reach(const JsonReader& e, std::uint64_t scenario_seed) {
  ReachSpec r;
  const JsonReader w = e.at("world");
  w.allow_keys({"preset", "bounds", "obstacles", "generators"});
  if (auto preset = w.find("preset")) {
    if (preset->as_string() != "thesis") preset->fail("unknown world preset \"" + preset->as_string() + "\"; known presets: thesis");
    r.world = thesis_world();
  } else {
    if (!w.has("bounds")) w.fail("missing required key \"bounds\" (or a \"preset\")");
  }
  if (auto b = w.find("bounds")) {
    b->allow_keys({"min", "max"});
    r.world.bounds_min = read_vec3(b->at("min"));
    r.world.bounds_max = read_vec3(b->at("max"));
    const Vec3 lo = r.world.bounds_min, hi = r.world.bounds_max;
    if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) b->at("max").fail("bounds max must exceed min on every axis");
  }
  if (auto obs = w.find("obstacles")) {
    const std::size_t n = obs->array_size();
    for (std::size_t i = 0; i < n; ++i) r.world.obstacles.push_back(read_obstacle(obs->at(i)));
  }
  std::optional<JsonReader> gens = w.find("generators");
  if (gens) {
    const std::size_t n = gens->array_size();
    for (std::size_t i = 0; i < n; ++i) r.generators.push_back(read_generator(gens->at(i)));
  }
  const JsonReader start = e.at("start"), goal = e.at("goal");
  r.start = read_vec3(start);
  r.goal = read_vec3(goal);
  r.goal_tolerance_m = e.at("goal_tolerance_m").as_positive_list();
  r.uav_radius_m = e.has("uav_radius_m") ? e.at("uav_radius_m").as_positive_list() : std::vector<double>{1.0};
  r.speed_m_s = e.has("speed_m_s") ? e.at("speed_m_s").as_positive_list() : std::vector<double>{5.0};

  // Start and goal must be free for every UAV radius in the sweep.
  for (double radius : r.uav_radius_m) {
    CollisionChecker checker(r.world, radius);
    for (auto [p, at, what] : {std::tuple{r.start, &start, "start"}, std::tuple{r.goal, &goal, "goal"}}) {
      if (!checker.inside_bounds(p)) at->fail(std::string(what) + " lies outside the world bounds");
      if (!checker.point_valid(p)) {
        std::ostringstream s;
        s << what << " is in collision with an obstacle (UAV radius " << radius << " m)";
        at->fail(s.str());
      }
    }
  }
  // Every generator setting must be placeable (tried with a fixed seed).
  for (std::size_t g = 0; g < r.generators.size(); ++g) {
    const GeneratorSpec& gen = r.generators[g];
    std::vector<std::size_t> idx(gen.params.size(), 0);
    std::size_t tried = 0;
    for (bool more = true; more && tried < 256; ++tried) {
      std::vector<double> v;
      for (std::size_t k = 0; k < idx.size(); ++k) v.push_back(gen.params[k].values[idx[k]]);
      try {
        generate(gen, v, r.world, r.start, r.goal, r.uav_radius_m.front(), hash_combine(scenario_seed, g));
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
  for (std::size_t i = 0; i < n; ++i) r.planners.push_back(read_planner(planners.at(i)));
  return r;
}

}  // namespace sarbench
