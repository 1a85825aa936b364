// Coverage experiments (kind "coverage").
#include "experiments/kinds/coverage_kind.hpp"

#include <bit>
#include <chrono>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/coverage/swept_coverage.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/path/path_metrics.hpp"
#include "core/random/fnv1a.hpp"
#include "core/random/rng.hpp"
#include "experiments/kinds/sweep_axes.hpp"

namespace sarbench {

namespace {

// Where the vehicle takes off and lands: a corner (A = origin, B = east,
// C = north-east, D = north) or the centre of the region, or a point.
struct HomeSpec {
  enum class Kind { corner, centre, point } kind = Kind::corner;
  char corner = 'A';
  double x_m = 0.0, y_m = 0.0;

  Vec2 resolve(const Rectangle& r) const {
    switch (kind) {
      case Kind::centre: return r.centre();
      case Kind::point: return {x_m, y_m};
      case Kind::corner:
        switch (corner) {
          case 'B': return {r.length_m, 0.0};
          case 'C': return {r.length_m, r.breadth_m};
          case 'D': return {0.0, r.breadth_m};
          default: return {0.0, 0.0};
        }
    }
    return {0.0, 0.0};
  }
  std::string label() const {
    switch (kind) {
      case Kind::centre: return "centre";
      case Kind::corner: return std::string(1, corner);
      case Kind::point: {
        std::ostringstream s;
        s << "(" << x_m << "," << y_m << ")";
        return s.str();
      }
    }
    return "";
  }
};

HomeSpec read_home(const JsonReader& r) {
  HomeSpec h;
  if (r.value().is_string()) {
    const std::string s = r.as_string();
    if (s == "centre" || s == "center") {
      h.kind = HomeSpec::Kind::centre;
    } else if (s.size() == 1 && s[0] >= 'A' && s[0] <= 'D') {
      h.kind = HomeSpec::Kind::corner;
      h.corner = s[0];
    } else {
      r.fail("unknown home \"" + s + "\"; use a corner \"A\", \"B\", \"C\", \"D\", \"centre\" or {\"x_m\": .., \"y_m\": ..}");
    }
    return h;
  }
  r.allow_keys({"x_m", "y_m"});
  h.kind = HomeSpec::Kind::point;
  h.x_m = r.at("x_m").as_number();
  h.y_m = r.at("y_m").as_number();
  return h;
}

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

class CoverageSpec final : public KindSpec {
 public:
  CoverageSpec(const JsonReader& e, const KindContext& context);

  const ExperimentKind& kind() const override { return coverage_kind(); }
  std::vector<SweepAxisInfo> axes() const override { return axis_infos(axes_); }

  void decode(const std::vector<std::uint64_t>& digits, Trial& t) const override {
    auto recipe = std::make_shared<CoverageRecipe>();
    apply_axes(axes_, digits, *recipe, t);
    // Seed from identity: scenario seed, names and parameter values. Adding
    // a pattern or a sweep value elsewhere leaves this trial's seed unchanged.
    std::uint64_t h = hash_combine(scenario_seed_, fnv1a(experiment_));
    h = hash_combine(h, fnv1a(recipe->region->name));
    for (double v : {recipe->region->length_m, recipe->region->breadth_m, recipe->sweep_width_m, recipe->altitude_m,
                     recipe->speed_m_s})
      h = hash_combine(h, std::bit_cast<std::uint64_t>(v));
    h = hash_combine(h, fnv1a(t.params));
    h = hash_combine(h, fnv1a(t.algorithm));
    // A plugin's pattern: its plugin's name and version too (built-ins add
    // nothing, so their seeds are unchanged).
    if (!recipe->pattern->plugin.empty()) h = hash_combine(h, fnv1a("plugin:" + recipe->pattern->plugin));
    t.seed = hash_combine(h, t.seed_index);
    t.recipe = std::move(recipe);
  }

  void fill_identity(const Trial& t, ResultRow& row) const override {
    const auto& r = static_cast<const CoverageRecipe&>(*t.recipe);
    row.set_text(Column::region, r.region->name);
    row.set_text(Column::home, r.region->home_label);
    row.set_real(Column::length_m, r.region->length_m);
    row.set_real(Column::breadth_m, r.region->breadth_m);
    row.set_real(Column::sweep_width_m, r.sweep_width_m);
    row.set_real(Column::altitude_m, r.altitude_m);
    row.set_real(Column::speed_m_s, r.speed_m_s);
  }

  void run(const Trial& t, const RunFlags& flags, ResultRow& row) const override {
    const auto& r = static_cast<const CoverageRecipe&>(*t.recipe);
    const auto start = std::chrono::steady_clock::now();
    const auto pattern = r.pattern->make(r.pattern_params);
    std::vector<Vec3> path = pattern->plan({r.region->shape, r.sweep_width_m, r.altitude_m});
    const MissionTiming timing = time_mission(r.region->home, path, r.speed_m_s, t.profile);
    row.set_real(Column::plan_time_ms,
                 std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    row.set_text(Column::status, "ok");
    row.set_integer(Column::waypoints, static_cast<std::int64_t>(path.size()));
    row.set_real(Column::path_length_m, path_length(path));
    row.set_integer(Column::turns, count_turns(path));
    row.set_real(Column::mission_time_s, timing.mission_time_s);
    row.set_real(Column::rtl_time_s, timing.rtl_time_s);
    row.set_real(Column::flight_time_s, timing.flight_time_s);
    row.set_real(Column::coverage_ratio, coverage_ratio(r.region->shape, path, r.sweep_width_m));
    if (flags.keep_path) row.path = std::move(path);
  }

  std::vector<Column> metric_columns() const override {
    return {Column::waypoints,  Column::path_length_m, Column::turns,         Column::mission_time_s,
            Column::rtl_time_s, Column::flight_time_s, Column::coverage_ratio};
  }

  SummaryStyle summary() const override {
    return {{Column::experiment, Column::algorithm, Column::region},
            {{Column::waypoints, 1},
             {Column::turns, 1},
             {Column::path_length_m, 1},
             {Column::mission_time_s, 1},
             {Column::rtl_time_s, 1},
             {Column::flight_time_s, 1},
             {Column::coverage_ratio, 4}},
            SummaryStyle::Aggregate::mean};
  }

 private:
  std::uint64_t scenario_seed_;
  std::string experiment_;
  VehicleSpec vehicle_;
  std::vector<std::shared_ptr<const CoverageRegion>> regions_;
  std::vector<double> sweep_width_m_, altitude_m_, speed_m_s_;
  std::vector<AlgorithmSpec> patterns_;
  std::vector<Axis<CoverageRecipe>> axes_;
};

CoverageSpec::CoverageSpec(const JsonReader& e, const KindContext& context)
    : scenario_seed_(context.scenario_seed), experiment_(context.experiment), vehicle_(*context.vehicle) {
  const JsonReader regions = e.at("regions");
  const std::size_t n = regions.array_size();
  if (n == 0) regions.fail("expected at least one region");
  std::set<std::string> names;
  double min_short_side = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader r = regions.at(i);
    r.allow_keys({"name", "length_m", "breadth_m", "home"});
    const std::string name = r.has("name") ? read_name(r.at("name")) : "region" + std::to_string(i);
    if (!names.insert(name).second) r.at("name").fail("duplicate region name \"" + name + "\"");
    const std::vector<double> lengths = r.at("length_m").as_positive_list();
    const std::vector<double> breadths = r.at("breadth_m").as_positive_list();
    HomeSpec home;
    if (auto h = r.find("home")) home = read_home(*h);
    // Each length x breadth is one value of the region axis.
    for (double l : lengths)
      for (double b : breadths) {
        min_short_side = std::min(min_short_side, std::min(l, b));
        const Rectangle rect{l, b};
        regions_.push_back(std::make_shared<const CoverageRegion>(
            CoverageRegion{name, Region::rectangle(rect), home.resolve(rect), home.label(), l, b}));
      }
  }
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
  altitude_m_ = e.at("altitude_m").as_positive_list();
  speed_m_s_ = e.at("speed_m_s").as_positive_list();
  const JsonReader pats = e.at("patterns");
  if (!pats.value().is_string() && !pats.value().is_array()) pats.fail("expected an array of pattern names, got " + pats.type_name());
  const std::size_t np = pats.value().is_array() ? pats.array_size() : 1;
  if (np == 0) pats.fail("expected at least one pattern");
  for (std::size_t i = 0; i < np; ++i) {
    const JsonReader item = pats.value().is_array() ? pats.at(i) : pats;
    patterns_.push_back(read_pattern(item));
    for (std::size_t j = 0; j < i; ++j)
      if (pats.value().is_array() && pats.at(j).value() == item.value())
        item.fail("pattern \"" + patterns_.back().name + "\" is listed twice");
  }

  // Axes, outermost first: region (x length x breadth), sweep width,
  // altitude, speed, vehicle, pattern configuration.
  axes_.push_back({{"region x length x breadth", regions_.size(), true},
                   [this](std::uint64_t i, CoverageRecipe& r, Trial&) { r.region = regions_[i]; }});
  axes_.push_back(number_axis("sweep_width_m", sweep_width_m_, &CoverageRecipe::sweep_width_m));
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
    return {"regions", "sweep_width_m", "altitude_m", "speed_m_s", "patterns"};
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
