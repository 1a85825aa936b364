#include "app/trial_scenes.hpp"

#include "core/fleet/area_partition.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/energy/power_model.hpp"
#include "core/flight/flight_agl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "analysis/analysis_error.hpp"
#include "analysis/plot/trial_artifacts.hpp"
#include "core/flight/fixed_wing_sorties.hpp"
#include "core/path/transit.hpp"
#include "core/terrain/terrain_following.hpp"
#include "experiments/kinds/coverage_kind.hpp"
#include "experiments/kinds/reach_kind.hpp"
#include "experiments/plugins/plugin_loader.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/sweep/trial_space.hpp"

namespace sarbench {

namespace {

struct Rebuilt {
  Scenario scenario;
  Trial trial;
};

// The manifest's scenario after its --set/--seeds overrides, and the trial.
Rebuilt rebuild(const ResultsSet& set, std::uint64_t trial) {
  const std::size_t row = find_trial_row(set, trial);
  if (!set.manifest || !set.manifest->contains("scenario") || !(*set.manifest)["scenario"].contains("text"))
    throw AnalysisInputError(set.name + ": needs a results directory with manifest.json (scenario text) to rebuild a trial");
  const nlohmann::json& s = (*set.manifest)["scenario"];
  std::string text = s.contains("effective_text") && s["effective_text"].is_string()
                         ? s["effective_text"].get<std::string>()
                         : s["text"].get<std::string>();
  Rebuilt out;
  try {
    // The plugins the run loaded, by the absolute paths the manifest
    // recorded; the scenario's own (relative) list is dropped, as it is
    // relative to a file that is not here.
    if (set.manifest->contains("plugins") && (*set.manifest)["plugins"].is_array())
      for (const nlohmann::json& p : (*set.manifest)["plugins"])
        if (p.is_object() && p.contains("path") && p["path"].is_string()) load_plugin(p["path"].get<std::string>());
    nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
    if (doc.is_object() && doc.contains("plugins")) {
      doc.erase("plugins");
      text = doc.dump();
    }
    // Under the original file name: area files are relative to it. Its
    // absolute path when that file is still there (the command may run
    // from another directory than the run did).
    std::string file = s.contains("file") && s["file"].is_string() ? s["file"].get<std::string>()
                                                                     : set.name + "/manifest.json#scenario";
    std::error_code ec;
    if (s.contains("path") && s["path"].is_string() && !s["path"].get<std::string>().empty() &&
        std::filesystem::is_regular_file(s["path"].get<std::string>(), ec))
      file = s["path"].get<std::string>();
    out.scenario = parse_scenario(text, file);
  } catch (const InputError& e) {
    throw AnalysisInputError(e.what());
  }
  const TrialSpace space(out.scenario);
  if (trial >= space.size())
    throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + " is not in the manifest's scenario");
  out.trial = space.trial(trial);
  if (std::to_string(out.trial.seed) != set.cell(row, "seed"))
    throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) +
                             ": the manifest's scenario gives another seed than results.csv (edited files?)");
  return out;
}

template <class Recipe>
const Recipe& recipe_of(const ResultsSet& set, const Rebuilt& r, const char* want, const char* command) {
  const auto* recipe = dynamic_cast<const Recipe*>(r.trial.recipe.get());
  if (!recipe)
    throw AnalysisInputError(set.name + ": trial " + std::to_string(r.trial.index) + " is a " +
                             std::string(r.trial.experiment->kind->name()) + " trial, not a " + want + " trial; use `" +
                             command + "`");
  return *recipe;
}

}  // namespace

namespace {
// A fleet's takeoff points, shared out as the runner did (core/fleet:
// vehicle_bases).
std::vector<Vec2> fleet_bases(const CoverageRecipe& c, std::size_t n) {
  const double direction = c.sweep_angle.degrees ? *c.sweep_angle.degrees : default_partition_direction(c.region->area);
  return vehicle_bases(c.bases ? *c.bases : std::vector<Vec2>{}, n, direction, c.region->home);
}
}  // namespace

CoverageScene coverage_scene(const ResultsSet& set, std::uint64_t trial) {
  const Rebuilt r = rebuild(set, trial);
  const auto& c = recipe_of<CoverageRecipe>(set, r, "coverage", "sarbench plot reach");
  std::string origin;
  if (c.region->origin) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "origin %.6f, %.6f (lat, lon)", c.region->origin->lat_deg, c.region->origin->lon_deg);
    origin = buf;
  }
  CoverageScene scene{c.region->area.region, c.region->area.more_parts, c.region->area.no_fly,
                      c.region->area.keep_out, c.region->name, c.region->home, c.sweep_width_m, r.trial.algorithm,
                      origin, {}, nullptr, {}, nullptr, {}};
  if (c.vehicles > 1) scene.vehicle_bases = fleet_bases(c, c.vehicles);
  if (c.target) scene.prior = c.target->grid;
  scene.terrain = c.region->terrain;
  for (const VehicleProfile& p : vehicle_profiles(r.trial.profile, c, r.trial.experiment->vehicle))
    scene.flies_arcs.push_back(cruises_as_plane(p));
  return scene;
}

ProfileScene profile_scene(const ResultsSet& set, std::uint64_t trial, std::optional<std::size_t> vehicle) {
  const Rebuilt r = rebuild(set, trial);
  const auto& c = recipe_of<CoverageRecipe>(set, r, "coverage", "sarbench plot reach");
  const std::string which = set.name + ": trial " + std::to_string(trial);
  if (!c.region->terrain)
    throw AnalysisInputError(which + " flies over flat ground (region " + c.region->name +
                             " has no \"terrain\" model): a profile needs one (docs/terrain.md)");
  std::vector<std::vector<Vec3>> paths = read_trial_paths(set, trial);
  if (vehicle && (*vehicle < 1 || *vehicle > paths.size()))
    throw AnalysisInputError("--vehicle " + std::to_string(*vehicle) + ": " + which + " has " +
                             std::to_string(paths.size()) + (paths.size() == 1 ? " vehicle" : " vehicles"));
  const std::vector<Vec2> bases =
      paths.size() > 1 ? fleet_bases(c, paths.size()) : std::vector<Vec2>(paths.size(), c.region->home);
  const TerrainGrid& grid = *c.region->terrain;
  ProfileScene scene;
  scene.terrain = c.region->terrain;
  scene.algorithm = r.trial.algorithm;
  scene.region_name = c.region->name;
  scene.min_clearance_m = r.trial.profile.min_clearance_m;
  char buf[160];
  switch (c.altitude_ref) {
    case AltitudeRef::terrain:
      std::snprintf(buf, sizeof buf, "%g m above the terrain (tolerance %g m)", c.altitude_m, c.follow.tolerance_m);
      break;
    case AltitudeRef::amsl: std::snprintf(buf, sizeof buf, "%g m above sea level", c.altitude_m); break;
    default: std::snprintf(buf, sizeof buf, "%g m above home", c.altitude_m); break;
  }
  scene.altitude_text = buf;
  const FlightConditions conditions{flown_speed(r.trial.profile, c.speed_m_s), &r.trial.profile,
                                    &c.region->area.keep_out, nullptr,
                                    c.altitude_ref == AltitudeRef::terrain ? &c.follow : nullptr};
  for (std::size_t k = 0; k < paths.size(); ++k) {
    if (vehicle && k + 1 != *vehicle) continue;
    if (paths[k].empty()) throw AnalysisInputError(which + ": the saved path is empty");
    Flight f;
    try {
      f = fly(bases[k], paths[k], bases[k], conditions);
    } catch (const std::invalid_argument& e) {
      throw AnalysisInputError(which + ": " + e.what());
    }
    ProfileFlight out;
    if (paths.size() > 1) out.label = "vehicle " + std::to_string(k + 1);
    out.ground_ref_m = grid.height(f.takeoff);
    using Part = ProfileFlight::Part;
    const std::vector<Vec3> flown = f.outbound_and_pattern();
    const std::size_t corners = f.legs.outbound.size();
    out.pieces.push_back({Part::takeoff, {{f.takeoff.x, f.takeoff.y, 0.0}, flown.front()}});
    out.pieces.push_back({Part::outbound, std::vector<Vec3>(flown.begin(), flown.begin() + static_cast<std::ptrdiff_t>(corners + 2))});
    out.pieces.push_back({Part::pattern, f.waypoints});
    std::vector<Vec3> ret = return_path(f, r.trial.profile, &out.rtl_altitude_m);
    const Vec3 over_landing = ret.back();
    out.pieces.push_back({Part::ret, std::move(ret)});
    out.pieces.push_back({Part::landing, {over_landing, {f.landing.x, f.landing.y, grid.height(f.landing) - out.ground_ref_m}}});
    scene.flights.push_back(std::move(out));
  }
  return scene;
}

ReachScene reach_scene(const ResultsSet& set, std::uint64_t trial) {
  const Rebuilt r = rebuild(set, trial);
  const auto& c = recipe_of<ReachRecipe>(set, r, "reach", "sarbench plot coverage");
  return {c.world, c.start, c.goal, c.goal_tolerance_m, r.trial.algorithm, r.trial.params, r.trial.seed_index};
}

namespace {

// The sorties the runner split `whole` into (flown again from the saved
// path with the trial's vehicle, as the kind flies it); empty when one
// battery suffices.
std::vector<FlownPlan> sortie_plans(const CoverageRecipe& c, const VehicleProfile& profile, const FlownPlan& whole) {
  const Vec2 wind = c.wind();
  const PowerModel power(profile, wind);
  FlightConditions conditions{c.speed_m_s, &profile, &c.region->area.keep_out, &power};
  conditions.wind = wind;
  const Flight flight = fly(whole.home, whole.waypoints, whole.home, conditions);
  // Split as the runner splits it: over a model each sortie on its bases'
  // ground, its transits at the trial's altitude reference (the saved
  // path is already lifted: only the split follows the terrain).
  FlightConditions split = conditions;
  if (c.region->terrain && !c.region->terrain->flat()) split.ground = c.region->terrain.get();
  if (c.follow.grid) split.terrain = &c.follow;
  const VehicleFigures figures = vehicle_figures(flight, c.bases ? *c.bases : std::vector<Vec2>{}, split);
  std::vector<FlownPlan> out;
  if (figures.fits) return out;
  if (!figures.split.complete) throw AnalysisInputError("the battery sorties do not complete: " + figures.split.problem);
  for (const Sortie& s : figures.split.sorties) {
    FlownPlan p = whole;
    p.home = s.takeoff;
    p.landing = s.landing;
    if (whole.fixed_wing) {
      // A plane's mission is its flown path: the turn onto the path included.
      p.waypoints = fixed_wing_sortie_path(s);
      p.outbound.clear();
      p.inbound.clear();
    } else {
      p.waypoints = s.waypoints;
      p.outbound = s.legs.outbound;
      p.inbound = s.legs.inbound;
      // Over a model the trial's heights stay above its takeoff point's ground.
      p.outbound_z = s.legs.outbound_z;
      p.takeoff_z = s.legs.takeoff_z;
    }
    if (whole.terrain) p.z0_amsl_m = whole.terrain->height(whole.home);
    out.push_back(std::move(p));
  }
  return out;
}

// Over an elevation model: the home's ground from the model, the heights
// as altitude_ref states them (QGroundControl's "calculated above terrain"
// for terrain following, AMSL for "amsl", relative to home for "home"),
// and the takeoff and outbound leg as the flight flew them: terrain
// following lifts the leg to the first waypoint as it lifted the pattern
// (core/flight: the same legs, the same points).
void over_terrain(const CoverageRecipe& c, const VehicleProfile& profile, FlownPlan& p) {
  p.terrain = c.region->terrain;
  // The return's height: the inbound corners fly there, not into a slope.
  p.inbound_z = std::max(profile.rtl_altitude_m, p.waypoints.back().z);
  switch (c.altitude_ref) {
    case AltitudeRef::home:
      p.altitude_frame = MissionAltitude::relative_to_home;
      return;
    case AltitudeRef::amsl:
      p.altitude_frame = MissionAltitude::amsl;
      p.altitude_m = p.takeoff_z = p.waypoints.front().z;  // above the takeoff point's ground
      return;
    case AltitudeRef::terrain:
      break;
  }
  p.altitude_frame = MissionAltitude::above_terrain;
  const TerrainGrid& grid = *c.region->terrain;
  const double ref = grid.height(p.home);
  if (std::isnan(ref)) throw std::invalid_argument("the terrain model has no data at the home");
  std::vector<Vec2> route = {p.home};
  route.insert(route.end(), p.outbound.begin(), p.outbound.end());
  route.push_back(xy(p.waypoints.front()));
  const std::vector<Vec3> lifted = follow_terrain(route, grid, ref, c.follow.agl_m, c.follow.tolerance_m);
  p.takeoff_z = lifted.front().z;
  p.outbound.clear();
  p.outbound_z.clear();
  for (std::size_t i = 1; i + 1 < lifted.size(); ++i) {
    p.outbound.push_back(xy(lifted[i]));
    p.outbound_z.push_back(lifted[i].z);
  }
}

}  // namespace

std::vector<TrialFlight> coverage_flights(const ResultsSet& set, std::uint64_t trial) {
  const Rebuilt r = rebuild(set, trial);
  const auto* recipe = dynamic_cast<const CoverageRecipe*>(r.trial.recipe.get());
  if (!recipe)
    throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + " is a " +
                             std::string(r.trial.experiment->kind->name()) +
                             " trial; only coverage trials export as missions");
  const CoverageRecipe& c = *recipe;
  std::vector<TrialFlight> flights;
  std::vector<std::vector<Vec3>> paths = read_trial_paths(set, trial);
  // A fleet's vehicles take off at their bases, shared out as the runner
  // did (core/fleet: vehicle_bases); one vehicle at home.
  const std::vector<Vec2> bases =
      paths.size() > 1 ? fleet_bases(c, paths.size()) : std::vector<Vec2>(paths.size(), c.region->home);
  const std::vector<VehicleProfile> profiles = vehicle_profiles(r.trial.profile, c, r.trial.experiment->vehicle);
  if (profiles.size() < paths.size())
    throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + ": " + std::to_string(paths.size()) +
                             " saved paths for " + std::to_string(profiles.size()) + " vehicles");
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const VehicleProfile& profile = profiles[k];
    TrialFlight out;
    FlownPlan& p = out.plan;
    p.waypoints = std::move(paths[k]);
    if (p.waypoints.empty())
      throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + ": the saved path is empty");
    p.home = bases[k];
    try {
      // A plane's saved path starts at its climb-out's end (a VTOL's at its
      // forward transition's) and its climb-out and approach are straight
      // (core/flight/fixed_wing_flight.hpp).
      const HomeLegs legs = cruises_as_plane(profile)
                                ? HomeLegs{}
                                : home_legs(p.home, p.waypoints, c.region->area.keep_out);
      p.outbound = legs.outbound;
      p.inbound = legs.inbound;
    } catch (const std::invalid_argument& e) {
      throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + ": " + e.what());
    }
    p.altitude_m = c.altitude_m;
    // The speed flown: the model caps the asked speed at the profile's limit.
    p.speed_m_s = flown_speed(profile, c.speed_m_s);
    p.acceptance_radius_m = profile.acceptance_radius_m;
    p.fixed_wing = cruises_as_plane(profile);
    p.vtol = profile.type == VehicleType::vtol;
    p.area = c.region->area.region;
    p.more_parts = c.region->area.more_parts;
    p.no_fly = c.region->area.no_fly;
    if (c.region->terrain) {
      try {
        over_terrain(c, profile, p);
      } catch (const std::invalid_argument& e) {
        throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + ": " + e.what());
      }
    }
    out.origin = c.region->origin;
    out.algorithm = r.trial.algorithm;
    out.profile = profile;
    out.sorties = sortie_plans(c, profile, p);
    flights.push_back(std::move(out));
  }
  return flights;
}

}  // namespace sarbench
