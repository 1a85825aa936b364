#include "experiments/sweep/trial_space.hpp"

#include <bit>
#include <charconv>
#include <limits>
#include <stdexcept>

#include "core/random/rng.hpp"

namespace sarbench {

namespace {

// Radix layout of a coverage experiment, outermost first: (region, length,
// breadth) flattened into one digit (each region has its own lists), sweep
// width, altitude, speed, each profile override, pattern, seed.
std::uint64_t region_combos(const CoverageSpec& c) {
  std::uint64_t n = 0;
  for (const RegionSpec& r : c.regions) n += r.length_m.size() * r.breadth_m.size();
  return n;
}

std::uint64_t checked_mul(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
    throw std::overflow_error("trial count overflows 64 bits");
  return a * b;
}

std::string format_number(double v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace

TrialSpace::TrialSpace(const Scenario& scenario) : scenario_(&scenario) {
  for (const ExperimentSpec& e : scenario.experiments) {
    Block b{&e, total_, 1, {}};
    if (e.kind == "reach") {
      // Generator parameters, tolerance, radius, speed, profile overrides,
      // planner configuration (flattened over planners), seed.
      const ReachSpec& r = e.reach;
      for (const GeneratorSpec& g : r.generators)
        for (const NamedAxis& a : g.params) b.radix.push_back(a.values.size());
      b.radix.push_back(r.goal_tolerance_m.size());
      b.radix.push_back(r.uav_radius_m.size());
      b.radix.push_back(r.speed_m_s.size());
      b.radix.push_back(e.vehicle.bases.size());
      for (const ProfileOverride& o : e.vehicle.overrides) b.radix.push_back(o.values.size());
      std::uint64_t configs = 0;
      for (const PlannerSpec& p : r.planners) configs += p.configurations();
      b.radix.push_back(configs);
    } else {
      const CoverageSpec& c = e.coverage;
      b.radix.push_back(region_combos(c));
      b.radix.push_back(c.sweep_width_m.size());
      b.radix.push_back(c.altitude_m.size());
      b.radix.push_back(c.speed_m_s.size());
      b.radix.push_back(e.vehicle.bases.size());
      for (const ProfileOverride& o : e.vehicle.overrides) b.radix.push_back(o.values.size());
      b.radix.push_back(c.patterns.size());
    }
    b.radix.push_back(e.seeds);
    for (std::uint64_t r : b.radix) b.count = checked_mul(b.count, r);
    if (total_ > std::numeric_limits<std::uint64_t>::max() - b.count)
      throw std::overflow_error("trial count overflows 64 bits");
    total_ += b.count;
    blocks_.push_back(std::move(b));
  }
}

std::vector<SweepAxis> TrialSpace::axes() const {
  std::vector<SweepAxis> out;
  for (const Block& b : blocks_) {
    const ExperimentSpec& e = *b.experiment;
    if (e.kind == "reach") {
      const ReachSpec& r = e.reach;
      for (const GeneratorSpec& g : r.generators)
        for (const NamedAxis& a : g.params)
          if (a.values.size() > 1) out.push_back({e.name, "world." + g.kind + "." + a.name, a.values.size()});
      out.push_back({e.name, "goal_tolerance_m", r.goal_tolerance_m.size()});
      out.push_back({e.name, "uav_radius_m", r.uav_radius_m.size()});
      out.push_back({e.name, "speed_m_s", r.speed_m_s.size()});
      out.push_back({e.name, "vehicle.profile x corner_model", e.vehicle.bases.size()});
      for (const ProfileOverride& o : e.vehicle.overrides)
        out.push_back({e.name, "vehicle." + std::string(o.parameter->name), o.values.size()});
      out.push_back({e.name, "planner configurations", b.radix[b.radix.size() - 2]});
      out.push_back({e.name, "seeds", e.seeds});
      continue;
    }
    const CoverageSpec& c = e.coverage;
    out.push_back({e.name, "region x length x breadth", b.radix[0]});
    out.push_back({e.name, "sweep_width_m", c.sweep_width_m.size()});
    out.push_back({e.name, "altitude_m", c.altitude_m.size()});
    out.push_back({e.name, "speed_m_s", c.speed_m_s.size()});
    out.push_back({e.name, "vehicle.profile x corner_model", e.vehicle.bases.size()});
    for (const ProfileOverride& o : e.vehicle.overrides)
      out.push_back({e.name, "vehicle." + std::string(o.parameter->name), o.values.size()});
    out.push_back({e.name, "patterns", c.patterns.size()});
    out.push_back({e.name, "seeds", e.seeds});
  }
  return out;
}

Trial TrialSpace::reach_trial(Trial t, const std::vector<std::uint64_t>& digit) const {
  const ExperimentSpec& e = *t.experiment;
  const ReachSpec& r = e.reach;
  t.reach = &r;
  std::size_t k = 0;
  auto add_param = [&](const std::string& name, double v) {
    if (!t.params.empty()) t.params += ';';
    t.params += name + "=" + format_number(v);
  };
  for (const GeneratorSpec& g : r.generators) {
    std::vector<double> values;
    for (const NamedAxis& a : g.params) {
      values.push_back(a.values[digit[k++]]);
      if (a.values.size() > 1) add_param(g.kind + "." + a.name, values.back());
    }
    t.generator_values.push_back(std::move(values));
  }
  t.goal_tolerance_m = r.goal_tolerance_m[digit[k++]];
  t.uav_radius_m = r.uav_radius_m[digit[k++]];
  t.speed_m_s = r.speed_m_s[digit[k++]];
  const std::uint64_t vb = digit[k++];
  t.profile = e.vehicle.bases[vb];
  if (!e.vehicle.labels[vb].empty()) t.params += (t.params.empty() ? "" : ";") + e.vehicle.labels[vb];
  for (const ProfileOverride& o : e.vehicle.overrides) {
    const double v = o.values[digit[k++]];
    t.profile.*(o.parameter->field) = v;
    add_param(std::string(o.parameter->name), v);
  }
  // World identity: everything above; the planner configuration is not part
  // of it, so all planners of a seed index fly the same generated world.
  std::uint64_t h = hash_combine(scenario_->seed, fnv1a(e.name));
  for (const auto& values : t.generator_values)
    for (double v : values) h = hash_combine(h, std::bit_cast<std::uint64_t>(v));
  const std::string world_params = t.params;
  std::uint64_t config = digit[k++];
  for (const PlannerSpec& p : r.planners) {
    const std::uint64_t n = p.configurations();
    if (config >= n) {
      config -= n;
      continue;
    }
    t.planner = &p;
    // Decode the configuration: params..., max_iterations, time limit (innermost last).
    std::vector<std::uint64_t> radix;
    for (const NamedAxis& a : p.params) radix.push_back(a.values.size());
    radix.push_back(p.max_iterations.size());
    radix.push_back(p.time_limit_s.size());
    std::vector<std::uint64_t> d(radix.size());
    for (std::size_t j = radix.size(); j-- > 0;) {
      d[j] = config % radix[j];
      config /= radix[j];
    }
    for (std::size_t j = 0; j < p.params.size(); ++j) {
      const double v = p.params[j].values[d[j]];
      t.planner_params[p.params[j].name] = v;
      add_param(p.params[j].name, v);
    }
    t.max_iterations = static_cast<std::int64_t>(p.max_iterations[d[p.params.size()]]);
    t.time_limit_s = p.time_limit_s[d[p.params.size() + 1]];
    if (p.max_iterations.size() > 1) add_param("max_iterations", static_cast<double>(t.max_iterations));
    if (p.time_limit_s.size() > 1) add_param("time_limit_s", t.time_limit_s);
    break;
  }
  t.algorithm = t.planner->name;
  t.seed_index = digit[k++];
  t.world_seed = hash_combine(h, t.seed_index);
  std::uint64_t s = hash_combine(t.world_seed, fnv1a(world_params));
  for (double v : {t.goal_tolerance_m, t.uav_radius_m, t.speed_m_s}) s = hash_combine(s, std::bit_cast<std::uint64_t>(v));
  s = hash_combine(s, fnv1a(t.algorithm));
  s = hash_combine(s, fnv1a(t.params));
  s = hash_combine(s, static_cast<std::uint64_t>(t.max_iterations));
  t.seed = s;
  return t;
}

Trial TrialSpace::trial(std::uint64_t index) const {
  if (index >= total_) throw std::out_of_range("trial index out of range");
  std::size_t bi = 0;
  while (index >= blocks_[bi].first + blocks_[bi].count) ++bi;
  const Block& b = blocks_[bi];
  const ExperimentSpec& e = *b.experiment;
  const CoverageSpec& c = e.coverage;

  // Decode mixed radix, innermost (last) digit first.
  std::vector<std::uint64_t> digit(b.radix.size());
  std::uint64_t rest = index - b.first;
  for (std::size_t k = b.radix.size(); k-- > 0;) {
    digit[k] = rest % b.radix[k];
    rest /= b.radix[k];
  }

  Trial t;
  t.index = index;
  t.experiment = &e;
  t.kind = e.kind;
  if (e.kind == "reach") return reach_trial(std::move(t), digit);
  std::uint64_t rc = digit[0];
  for (const RegionSpec& r : c.regions) {
    const std::uint64_t n = r.length_m.size() * r.breadth_m.size();
    if (rc < n) {
      t.region = &r;
      t.rectangle.length_m = r.length_m[rc / r.breadth_m.size()];
      t.rectangle.breadth_m = r.breadth_m[rc % r.breadth_m.size()];
      break;
    }
    rc -= n;
  }
  t.home = t.region->home.resolve(t.rectangle);
  t.sweep_width_m = c.sweep_width_m[digit[1]];
  t.altitude_m = c.altitude_m[digit[2]];
  t.speed_m_s = c.speed_m_s[digit[3]];
  const std::uint64_t vb = digit[4];
  t.profile = e.vehicle.bases[vb];
  t.params = e.vehicle.labels[vb];
  std::size_t k = 5;
  for (const ProfileOverride& o : e.vehicle.overrides) {
    const double v = o.values[digit[k++]];
    t.profile.*(o.parameter->field) = v;
    if (!t.params.empty()) t.params += ';';
    t.params += std::string(o.parameter->name) + "=" + format_number(v);
  }
  t.pattern = c.patterns[digit[k++]];
  t.algorithm = std::string(pattern_name(t.pattern));
  t.seed_index = digit[k++];

  // Seed from identity: scenario seed, names and parameter values. Adding a
  // pattern or a sweep value elsewhere leaves this trial's seed unchanged.
  std::uint64_t h = hash_combine(scenario_->seed, fnv1a(e.name));
  h = hash_combine(h, fnv1a(t.region->name));
  for (double v : {t.rectangle.length_m, t.rectangle.breadth_m, t.sweep_width_m, t.altitude_m, t.speed_m_s})
    h = hash_combine(h, std::bit_cast<std::uint64_t>(v));
  h = hash_combine(h, fnv1a(t.params));
  h = hash_combine(h, fnv1a(t.algorithm));
  h = hash_combine(h, t.seed_index);
  t.seed = h;
  return t;
}

}  // namespace sarbench
