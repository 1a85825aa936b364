// Reading a coverage experiment (JSON) into its spec: regions, sweep axes,
// patterns, target, budget, fleet and bases, each checked where it is read.
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/coverage/part_by_part.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"
#include "experiments/areas/area_reader.hpp"
#include "experiments/kinds/bases.hpp"
#include "experiments/kinds/coverage_spec.hpp"
#include "experiments/kinds/coverage_warnings.hpp"
#include "experiments/kinds/coverage_work.hpp"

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

}  // namespace

namespace {

// A mixed fleet: profile names, each a preset.
std::shared_ptr<const std::vector<std::string>> read_fleet_mix(const JsonReader& names) {
  auto mix = std::make_shared<std::vector<std::string>>();
  for (std::size_t i = 0; i < names.array_size(); ++i) {
    const JsonReader item = names.at(i);
    const std::string name = item.as_string();
    if (!find_profile(name)) {
      const std::string hint = closest_match(name, profile_names());
      item.fail("unknown profile \"" + name + "\"" + (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") +
                "; a mixed fleet lists vehicle profiles (known: " + join(profile_names()) + ")");
    }
    mix->push_back(name);
  }
  if (mix->empty()) names.fail("a mixed fleet needs at least 1 vehicle profile");
  if (mix->size() > 64) names.fail("at most 64 vehicles, got " + std::to_string(mix->size()));
  return mix;
}

}  // namespace

// "fleet": {"vehicles": ..., "partition": "strips" | "balanced" or a list
// of them}; both may be sweep axes. vehicles: N, a list of profile names
// (one mixed fleet), or a list whose items are either (a sweep axis).
void CoverageSpec::read_fleet(const JsonReader& f) {
  f.expect_object();
  f.allow_keys({"vehicles", "partition"});
  fleet_ = true;
  const JsonReader v = f.at("vehicles");
  fleet_vehicles_.clear();
  fleet_mixes_.clear();
  auto one = [&](const JsonReader& item) {
    if (item.value().is_array()) {
      const auto mix = read_fleet_mix(item);
      for (const std::string& name : *mix)
        if (std::none_of(presets_.begin(), presets_.end(), [&](const VehicleProfile& p) { return p.name == name; }))
          presets_.push_back(*find_profile(name));
      fleet_vehicles_.push_back(static_cast<std::int64_t>(mix->size()));
      fleet_mixes_.push_back(mix);
      return;
    }
    if (!item.value().is_number())
      item.fail("expected a positive integer, a list of vehicle profiles, or a list of them, got " + item.type_name());
    const std::int64_t n = item.as_integer();
    if (n < 1) item.fail("a fleet needs at least 1 vehicle, got " + std::to_string(n));
    if (n > 64) item.fail("at most 64 vehicles, got " + std::to_string(n));
    fleet_vehicles_.push_back(n);
    fleet_mixes_.push_back(nullptr);
  };
  const bool all_names = v.value().is_array() && v.array_size() > 0 &&
                         std::all_of(v.value().begin(), v.value().end(), [](const auto& x) { return x.is_string(); });
  if (all_names) {
    one(v);
  } else if (v.value().is_array()) {
    if (v.array_size() == 0) v.fail("expected a positive integer or a non-empty list");
    for (std::size_t i = 0; i < v.array_size(); ++i) one(v.at(i));
  } else {
    one(v);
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

// A part of a multi-part area smaller than one sweep-width square is not
// flown (core/coverage/part_by_part.hpp): one line per part and sweep width.
// altitude_ref and terrain_tolerance_m: checked against every region's
// model (terrain following and AMSL heights need one).
void CoverageSpec::read_altitude_ref(const JsonReader& e) {
  if (auto t = e.find("terrain_tolerance_m")) {
    if (!t->value().is_number() || !(t->as_number() > 0.0))
      t->fail("must be a number greater than 0 (metres the ground may depart from a straight leg before a waypoint "
              "is added), got " + t->value().dump());
    terrain_tolerance_m_ = t->as_number();
  }
  if (auto o = e.find("occlusion")) {
    occlusion_ = o->as_bool();
    for (const auto& region : regions_)
      if (occlusion_ && !region->terrain)
        o->fail("occlusion needs a terrain model, and region \"" + region->name +
                "\" has none: add \"terrain\": {\"file\": \"dem.tif\"} to the scenario or the region");
  }
  const std::optional<JsonReader> ref = e.find("altitude_ref");
  if (!ref) return;
  const std::string name = read_known_name(*ref, {"home", "terrain", "amsl"}, "altitude_ref");
  altitude_ref_ = name == "terrain" ? AltitudeRef::terrain : name == "amsl" ? AltitudeRef::amsl : AltitudeRef::home;
  if (altitude_ref_ == AltitudeRef::home) return;
  for (const VehicleProfile& p : presets_)
    if (cruises_as_plane(p))
      ref->fail("altitude_ref \"" + name + "\" is not modelled for fixed-wing and VTOL profiles yet (profile " + p.name +
                "): fly them with altitude_ref \"home\"");
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    const CoverageRegion& region = *regions_[i];
    if (!region.terrain)
      ref->fail("altitude_ref \"" + name + "\" needs a terrain model, and region \"" + region.name +
                "\" has none: add \"terrain\": {\"file\": \"dem.tif\"} to the scenario or the region");
    if (altitude_ref_ != AltitudeRef::amsl) continue;
    // An AMSL altitude must lie above every takeoff point's ground.
    std::vector<Vec2> points = {region.home};
    if (!bases_.empty()) points.insert(points.end(), bases_[i].begin(), bases_[i].end());
    for (const Vec2& p : points)
      for (double alt : altitude_m_) {
        const double ground = region.terrain->height(p);
        if (alt > ground) continue;
        std::ostringstream s;
        s << "altitude_m " << alt << " above sea level is not above the ground at the takeoff point (" << p.x << ", "
          << p.y << ") of region \"" << region.name << "\", " << ground << " m: with altitude_ref \"amsl\" give the "
          << "altitude above sea level, not above home";
        e.at("altitude_m").fail(s.str());
      }
  }
}

void CoverageSpec::warn_small_parts(const std::string& file, std::vector<std::string>& warnings) const {
  std::vector<double> widths = sweep_width_m_;
  if (camera_)
    for (double alt : altitude_m_) widths.push_back(camera_footprint(*camera_, alt).sweep_width_m);
  for (const auto& region : regions_) {
    const SearchArea& area = region->area;
    if (area.more_parts.empty()) continue;
    for (std::size_t k = 0; k < area.part_count(); ++k)
      for (double sw : widths)
        if (part_too_small(area.part(k), sw)) {
          std::ostringstream s;
          s << file << ": " << region->pointer << ": part " << k << " of region \"" << region->name << "\" ("
            << area.part(k).area() << " m^2) is smaller than one sweep-width square (" << sw * sw
            << " m^2 at sweep width " << sw << " m): it is not flown (its area still counts in area_m2 and coverage_ratio)";
          warnings.push_back(s.str());
        }
  }
}

// A number or a list of numbers, each checked by `check` (empty: fine;
// else what is wrong), failing at the element.
static std::vector<double> checked_list(const JsonReader& j, const std::function<std::string(double)>& check) {
  std::vector<double> out;
  auto one = [&](const JsonReader& x) {
    const double v = x.as_number();
    if (const std::string problem = check(v); !problem.empty()) x.fail(problem);
    out.push_back(v);
  };
  if (j.type_name() == "an array") {
    if (j.array_size() == 0) j.fail("expected at least one value");
    for (std::size_t i = 0; i < j.array_size(); ++i) one(j.at(i));
  } else {
    one(j);
  }
  return out;
}

void CoverageSpec::read_wind(const JsonReader& w) {
  w.expect_object();
  w.allow_keys({"speed_m_s", "from_deg"});
  if (auto s = w.find("speed_m_s"))
    wind_speed_m_s_ = checked_list(*s, [&](double v) -> std::string {
      if (v < 0.0) return "must be at least 0 (m/s; the direction goes in from_deg)";
      for (const VehicleProfile& p : presets_)
        if (p.type == VehicleType::multirotor && v >= p.max_speed_xy_m_s)
        {
          std::ostringstream m;
          m << "is at or above profile " << p.name << "'s max_speed_xy_m_s (" << p.max_speed_xy_m_s
            << " m/s): a multirotor cannot hold its position in it";
          return m.str();
        }
      return "";
    });
  if (auto d = w.find("from_deg"))
    wind_from_deg_ = checked_list(*d, [](double v) -> std::string {
      if (v < 0.0 || v >= 360.0)
        return "must be in [0, 360): the direction the wind blows from, degrees clockwise from north (0 north, 90 east)";
      return "";
    });
}

// A plane flies at its airspeed: a wind at or above its slowest horizontal
// airspeed (climbing out or gliding in; a VTOL's cruise airspeed, its
// transitions being flown as in still air) leaves it no headway there.
void CoverageSpec::check_headway(const JsonReader& wind_speed) const {
  const double wind = *std::max_element(wind_speed_m_s_.begin(), wind_speed_m_s_.end());
  for (const VehicleProfile& p : presets_) {
    if (!cruises_as_plane(p)) continue;
    for (double asked : speed_m_s_) {
      const double v = flown_speed(p, asked);
      const double headway = p.type == VehicleType::vtol ? v : headway_airspeed(p, v);
      if (wind < headway) continue;
      std::ostringstream m;
      m << "wind speed " << wind << " m/s is at or above what profile " << p.name << " makes headway against ("
        << headway;
      if (p.type == VehicleType::vtol) m << " m/s, its cruise airspeed";
      else m << " m/s horizontal airspeed climbing out or gliding in at " << v << " m/s airspeed";
      m << "): it cannot fly its pattern; fly faster or in less wind";
      wind_speed.fail(m.str());
    }
  }
}

// The vehicle spec with every preset a trial may fly (a mixed fleet's too).
VehicleSpec CoverageSpec::presets_spec() const {
  VehicleSpec v = vehicle_;
  v.bases = presets_;
  return v;
}

CoverageSpec::CoverageSpec(const JsonReader& e, const KindContext& context, const ExperimentKind& kind,
                           const RoutesForRegion* routes)
    : kind_(&kind), scenario_seed_(context.scenario_seed), experiment_(context.experiment), vehicle_(*context.vehicle),
      presets_(vehicle_.bases) {
  double margin = 0.0;
  if (auto m = e.find("no_fly_margin_m")) {
    margin = m->as_number();
    if (margin < 0.0) m->fail("must be at least 0");
  }
  if (auto t = e.find("turnaround_m")) {
    turnaround_m_ = t->as_number();
    if (turnaround_m_ < 0.0) t->fail("must be at least 0 (metres flown past each track end before turning)");
  }
  if (auto f = e.find("fleet")) read_fleet(*f);
  if (auto w = e.find("wind")) read_wind(*w);
  const JsonReader regions = e.at("regions");
  const std::size_t n = regions.array_size();
  if (n == 0) regions.fail("expected at least one region");
  std::set<std::string> names;
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader r = regions.at(i);
    for (auto& region : read_region(r, i, margin, *context.geo)) {
      if (region == nullptr) continue;
      if (context.warnings) warn_about_region(r, *region, *context.warnings);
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
  const CoverageRegion* narrowest = nullptr;
  for (const auto& r : regions_)
    if (std::min(r->length_m, r->breadth_m) < min_short_side) min_short_side = std::min(r->length_m, r->breadth_m), narrowest = r.get();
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
        s << "sweep width " << sweep_width_m_[i] << " m is larger than the short side of region \"" << narrowest->name
          << "\" (" << min_short_side << " m)" << degrees_hint(*narrowest);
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
  objective_ = find_direction_objective("flight_time");
  if (auto o = e.find("best_angle_objective"))
    objective_ = find_direction_objective(read_known_name(*o, direction_objective_names(), "objective"));
  if (auto d = e.find("datum")) {
    if (d->array_size() != 2) d->fail("expected [x, y], an array of 2 numbers");
    datum_ = Vec2{d->at(std::size_t{0}).as_number(), d->at(std::size_t{1}).as_number()};
    for (const auto& r : regions_)
      if (!r->area.contains(*datum_)) d->fail("the datum lies outside region \"" + r->name + "\"");
  }
  if (auto b = e.find("budget")) budget_ = read_budget(*b);
  if (auto t = e.find("time_limit_s")) time_limit_s_ = t->as_positive();
  if (auto m = e.find("memory_limit_mb")) memory_limit_mb_ = m->as_positive();
  const WorkLimits limits = read_work_limits(e);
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
        const Box2 b = region->area.bounds();
        p.grid_m = std::max(1.0, std::max(b.width(), b.height()) / 500.0);
      }
      if (target_->prior.grid_m > 0.0)
        check_prior_cells(prior.value().is_object() && prior.has("grid_m") ? prior.at("grid_m") : prior, p.grid_m,
                          *region, limits);
      try {
        rt->grid = p.grid_for(region->area);
      } catch (const std::invalid_argument& ex) {
        prior.fail(std::string(ex.what()) + " (region \"" + region->name + "\")");
      }
      rt->searchable = searchable_cells(*rt->grid, region->area);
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
  if (e.has("speed_m_s") && context.warnings) warn_speed_above_limit(e.at("speed_m_s"), vehicle_, *context.warnings);
  if (e.has("wind") && e.at("wind").has("speed_m_s")) check_headway(e.at("wind").at("speed_m_s"));
  if (auto b = e.find("bases")) bases_ = read_bases(*b, regions_, *context.geo);
  read_altitude_ref(e);
  if (e.has("altitude_m") && context.warnings && altitude_ref_ != AltitudeRef::amsl)
    warn_altitude_above_ceiling(e.at("altitude_m"), *context.warnings);
  if (context.warnings) warn_small_parts(e.file(), *context.warnings);
  // The patterns' reach at their altitudes and speeds (a mission's own is
  // checked when it is flown). A battery that reaches the region but not
  // every point of its pattern fails the trial when it is flown (run()).
  if (with_patterns)
    check_battery_reach(e.has("bases") ? e.at("bases") : e.at("regions"), presets_spec(), regions_,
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
  check_fixed_wing_patterns(pats);
  bool prior_aware = false;
  for (const AlgorithmSpec& p : patterns_) prior_aware = prior_aware || find_pattern(p.name)->needs_prior;
  for (const auto& region : regions_) {
    if (camera_) {
      for (double alt : altitude_m_) {
        const double sw = camera_footprint(*camera_, alt).sweep_width_m;
        std::ostringstream what;
        what << "the camera at altitude_m " << alt << " (sweep width " << sw << " m)";
        check_sweep_work(e.at("camera"), what.str(), "a camera value off by a factor, e.g. focal_length_mm?", sw, *region,
                         prior_aware, limits);
      }
    } else {
      const JsonReader sw = e.at("sweep_width_m");
      for (std::size_t i = 0; i < sweep_width_m_.size(); ++i) {
        std::ostringstream what;
        what << "sweep_width_m " << sweep_width_m_[i] << " m";
        check_sweep_work(sw.value().is_array() ? sw.at(i) : sw, what.str(), "the sweep width in another unit?",
                         sweep_width_m_[i], *region, prior_aware, limits);
      }
    }
  }
  if (auto b = e.find("budget")) check_fleet_budget(*b);
  build_axes(routes != nullptr);
}

// A fixed-wing cannot fly a sector search whose radius is below two turn
// radii (each leg would be all turn): a given radius_m is checked against
// every fixed-wing profile, override of the bank angle and speed flown.
void CoverageSpec::check_fixed_wing_patterns(const JsonReader& pats) const {
  std::vector<double> banks;
  for (const ProfileOverride& o : vehicle_.overrides)
    if (o.parameter->name == "max_bank_deg") banks = o.values;
  for (std::size_t i = 0; i < patterns_.size(); ++i) {
    if (patterns_[i].name != "sector_search") continue;
    for (const NamedAxis& a : patterns_[i].params) {
      if (a.name != "radius_m") continue;
      for (std::size_t j = 0; j < a.values.size(); ++j) {
        const double radius = a.values[j];
        if (!(radius > 0.0)) continue;  // 0: the largest that fits, checked when planned
        for (VehicleProfile p : presets_) {
          if (!cruises_as_plane(p)) continue;
          for (double bank : banks.empty() ? std::vector<double>{p.max_bank_deg} : banks)
            for (double v : speed_m_s_) {
              p.max_bank_deg = bank;
              const double wind = *std::max_element(wind_speed_m_s_.begin(), wind_speed_m_s_.end());
              const double r = turn_radius_m(p, flown_speed(p, v) + wind);
              if (radius >= 2.0 * r) continue;
              const JsonReader item = pats.value().is_array() ? pats.at(i) : pats;
              const JsonReader at = item.at("params").at("radius_m");
              std::ostringstream s;
              s << "sector_search radius_m " << radius << " m is below two turn radii of profile \"" << p.name
                << "\" (" << 2.0 * r << " m at " << flown_speed(p, v) << " m/s"
                << (wind > 0.0 ? " in a " : "");
              if (wind > 0.0) s << wind << " m/s wind";
              s << " and a " << bank
                << " degree bank): a plane cannot fly it; give radius_m >= " << 2.0 * r
                << " m, or 0 for the largest that fits";
              (at.value().is_array() ? at.at(j) : at).fail(s.str());
            }
        }
      }
    }
  }
}

// A fleet budget must take every vehicle to its part and back: checked on
// the strips partition (where a balanced one starts) of every region,
// fleet size and given sweep direction, a flight-time budget at the
// fastest speed flown.
void CoverageSpec::check_fleet_budget(const JsonReader& at) const {
  if (!budget_ || budget_->per_vehicle || !fleet_) return;
  double speed = 0.0;
  for (const VehicleProfile& p : presets_)
    for (double v : speed_m_s_) speed = std::max(speed, flown_speed(p, v));
  const double length = budget_->path_length_m ? *budget_->path_length_m : *budget_->flight_time_s * speed;
  for (std::size_t i = 0; i < regions_.size(); ++i) {
    const SearchArea& area = regions_[i]->area;
    std::vector<double> directions;
    for (const SweepAngle& a : sweep_angles_)
      directions.push_back(a.degrees ? *a.degrees : default_partition_direction(area));
    for (std::int64_t n : fleet_vehicles_) {
      if (n < 2) continue;
      for (double direction : directions) {
        const Partition split = strips_partition(area, static_cast<std::size_t>(n), direction);
        const std::vector<Vec2> base =
            vehicle_bases(bases_.empty() ? std::vector<Vec2>{} : bases_[i], static_cast<std::size_t>(n), direction,
                          regions_[i]->home);
        for (std::size_t k = 0; k < split.parts.size(); ++k) {
          const SearchArea& part = split.parts[k];
          double way = 0.0;
          if (!parts_contain(part.searchable, base[k])) {
            way = std::numeric_limits<double>::infinity();
            for (const Region& piece : part.searchable) way = std::min(way, piece.boundary_distance(base[k]));
          }
          const double mine = length * part.searchable_area_m2 / area.searchable_area_m2;
          if (mine >= 2.0 * way) continue;
          std::ostringstream s;
          s << "a fleet budget of " << length << " m" << (budget_->flight_time_s ? " (its flight time at the fastest speed)" : "")
            << " gives vehicle " << k + 1 << " of " << n << " over region \"" << regions_[i]->name << "\" " << mine
            << " m (its part's share of the searchable area), less than its way to its part and back (" << 2.0 * way
            << " m): raise the budget, or give \"per\": \"vehicle\" for a budget of each vehicle";
          at.fail(s.str());
        }
      }
    }
  }
}

void CoverageSpec::build_axes(bool with_routes) {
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
  // The wind changes what a "best" direction is: outside the axes that
  // share one plan.
  if (wind_speed_m_s_.size() > 1 || wind_speed_m_s_.front() != 0.0) {
    axes_.push_back(number_axis("wind.speed_m_s", wind_speed_m_s_, &CoverageRecipe::wind_speed_m_s));
    axes_.push_back(number_axis("wind.from_deg", wind_from_deg_, &CoverageRecipe::wind_from_deg));
  }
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
                       r.fleet_mix = fleet_mixes_[i];
                       t.add_label("vehicles=" + (r.fleet_mix ? join(*r.fleet_mix, "+") : std::to_string(fleet_vehicles_[i])));
                     }});
    axes_.push_back({{"fleet.partition", fleet_partitions_.size(), true},
                     [this](std::uint64_t i, CoverageRecipe& r, Trial& t) {
                       r.partition = fleet_partitions_[i];
                       t.add_label(std::string("partition=") +
                                   (r.partition == PartitionMethod::strips ? "strips" : "balanced"));
                     }});
  }
  axes_.push_back({{with_routes ? "patterns + missions" : "patterns", n_patterns + n_routes, true},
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

}  // namespace sarbench
