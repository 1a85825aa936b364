#pragma once
// The bridge between a results directory and a trial plot: rebuilds the
// trial from the manifest's scenario (expansion decodes it into its typed
// recipe) and hands analysis/ the scene to draw.
#include <cstdint>

#include "analysis/plot/plots.hpp"
#include "analysis/results_set.hpp"

namespace sarbench {

// Throw AnalysisInputError when the trial is not in the results or the
// manifest, is of another kind, or its seed differs (edited files).
CoverageScene coverage_scene(const ResultsSet& set, std::uint64_t trial);
ReachScene reach_scene(const ResultsSet& set, std::uint64_t trial);

}  // namespace sarbench
