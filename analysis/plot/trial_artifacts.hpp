#pragma once
// What a plot of one trial needs beyond results.csv: the trial's row and
// its saved path and tree files.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/results_set.hpp"
#include "core/geometry/vec.hpp"
#include "core/planners/planner.hpp"

namespace sarbench {

// Index of the row whose trial column is `trial`; AnalysisInputError if none.
std::size_t find_trial_row(const ResultsSet& set, std::uint64_t trial);

// DIR/paths/<trial>.csv (x_m,y_m,z_m); AnalysisInputError when missing.
std::vector<Vec3> read_trial_path(const ResultsSet& set, std::uint64_t trial);
// Every vehicle's path: DIR/paths/<trial>.csv (one vehicle), else
// DIR/paths/<trial>-v1.csv, -v2.csv, ... (a fleet); AnalysisInputError
// when there is neither.
std::vector<std::vector<Vec3>> read_trial_paths(const ResultsSet& set, std::uint64_t trial);
// DIR/curves/<trial>.csv (time_s,distance_m,pos); AnalysisInputError when missing.
std::vector<std::array<double, 3>> read_trial_curve(const ResultsSet& set, std::uint64_t trial);
// DIR/progress/<trial>.csv, an optimising reach trial's progress curve;
// nullopt when the file is absent.
std::optional<std::vector<ProgressSample>> read_trial_progress(const ResultsSet& set, std::uint64_t trial);
// DIR/trees/<trial>.csv (parent then child); empty when the file is absent.
std::vector<std::pair<Vec3, Vec3>> read_trial_tree(const ResultsSet& set, std::uint64_t trial);

}  // namespace sarbench
