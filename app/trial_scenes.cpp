#include "app/trial_scenes.hpp"

#include "core/fleet/area_partition.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/energy/power_model.hpp"

#include <cstdio>
#include <filesystem>

#include "analysis/analysis_error.hpp"
#include "analysis/plot/trial_artifacts.hpp"
#include "core/path/transit.hpp"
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
                      origin, {}, nullptr, {}};
  if (c.vehicles > 1) scene.vehicle_bases = fleet_bases(c, c.vehicles);
  if (c.target) scene.prior = c.target->grid;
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
  const PowerModel power(profile);
  const FlightConditions conditions{c.speed_m_s, &profile, &c.region->area.keep_out, &power};
  const Flight flight = fly(whole.home, whole.waypoints, whole.home, conditions);
  const VehicleFigures figures = vehicle_figures(flight, c.bases ? *c.bases : std::vector<Vec2>{}, conditions);
  std::vector<FlownPlan> out;
  if (figures.fits) return out;
  if (!figures.split.complete) throw AnalysisInputError("the battery sorties do not complete: " + figures.split.problem);
  for (const Sortie& s : figures.split.sorties) {
    FlownPlan p = whole;
    p.home = s.takeoff;
    p.waypoints = s.waypoints;
    p.outbound = s.legs.outbound;
    p.inbound = s.legs.inbound;
    p.landing = s.landing;
    out.push_back(std::move(p));
  }
  return out;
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
  for (std::size_t k = 0; k < paths.size(); ++k) {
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
      const HomeLegs legs = cruises_as_plane(r.trial.profile)
                                ? HomeLegs{}
                                : home_legs(p.home, p.waypoints, c.region->area.keep_out);
      p.outbound = legs.outbound;
      p.inbound = legs.inbound;
    } catch (const std::invalid_argument& e) {
      throw AnalysisInputError(set.name + ": trial " + std::to_string(trial) + ": " + e.what());
    }
    p.altitude_m = c.altitude_m;
    // The speed flown: the model caps the asked speed at the profile's limit.
    p.speed_m_s = flown_speed(r.trial.profile, c.speed_m_s);
    p.acceptance_radius_m = r.trial.profile.acceptance_radius_m;
    p.fixed_wing = cruises_as_plane(r.trial.profile);
    p.vtol = r.trial.profile.type == VehicleType::vtol;
    p.area = c.region->area.region;
    p.more_parts = c.region->area.more_parts;
    p.no_fly = c.region->area.no_fly;
    out.origin = c.region->origin;
    out.algorithm = r.trial.algorithm;
    out.profile = r.trial.profile;
    out.sorties = sortie_plans(c, r.trial.profile, p);
    flights.push_back(std::move(out));
  }
  return flights;
}

}  // namespace sarbench
