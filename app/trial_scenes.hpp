#pragma once
// The bridge between a results directory and a trial plot: rebuilds the
// trial from the manifest's scenario (expansion decodes it into its typed
// recipe) and hands analysis/ the scene to draw.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/plot/plots.hpp"
#include "analysis/results_set.hpp"
#include "core/mission/mission.hpp"

namespace sarbench {

// Throw AnalysisInputError when the trial is not in the results or the
// manifest, is of another kind, or its seed differs (edited files).
CoverageScene coverage_scene(const ResultsSet& set, std::uint64_t trial);
ReachScene reach_scene(const ResultsSet& set, std::uint64_t trial);
// A coverage trial over an elevation model, its flight rebuilt from the
// saved path as the runner flew it (terrain following lifts the outbound
// leg again); `vehicle` (1-based) picks one of a fleet. AnalysisInputError
// without a model, a saved path, or that vehicle.
ProfileScene profile_scene(const ResultsSet& set, std::uint64_t trial, std::optional<std::size_t> vehicle);

// A coverage trial's flown plan for a mission export: its saved path
// (AnalysisInputError without --save-paths), home, detours round the no-fly
// zones to and from home, speed, altitude, the profile's acceptance radius,
// area and no-fly zones; `origin` is the region's geodetic origin, unset
// for a scenario in plain local metres.
struct TrialFlight {
  FlownPlan plan;
  // Its battery sorties when one battery does not fly it (the runner's
  // split, core/energy/sorties.hpp): each takes off where the last landed,
  // resumes where it stopped and lands at its base. Empty: one flight.
  std::vector<FlownPlan> sorties;
  std::optional<GeoPoint> origin;
  std::string algorithm;
  VehicleProfile profile;  // the trial's, for planned arrival times
};
// One per vehicle (a fleet's saved paths/<trial>-v<k>.csv, in order).
std::vector<TrialFlight> coverage_flights(const ResultsSet& set, std::uint64_t trial);

}  // namespace sarbench
