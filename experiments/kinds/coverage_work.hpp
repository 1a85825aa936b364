#pragma once
// How much work a coverage trial asks for, estimated from the scenario
// before anything runs, and the documented limits beyond which `validate`,
// `plan` and `run` refuse it (a unit slip such as a sweep width in metres
// meant as kilometres, or a camera whose footprint is ten times too small,
// would otherwise run for hours and fill the memory). Each limit can be
// raised per experiment: "limits": {"max_path_km": ..., "max_tracks": ...,
// "max_lattice_points": ..., "max_prior_cells": ...}.
#include <string>

#include "experiments/kinds/coverage_kind.hpp"
#include "experiments/scenario/json_reader.hpp"

namespace sarbench {

struct WorkLimits {
  // The path a full coverage flies, about area / sweep width: no vehicle
  // flies 1000 km in one search, with or without battery swaps.
  double max_path_km = 1000;
  // Tracks one sweep width apart across the region's widest extent: every
  // sweep pattern flies about that many legs, a spiral as many ring sides.
  double max_tracks = 5000;
  // Points of the lattice a prior-aware pattern plans on (one sweep width
  // apart over the searchable area): 1 km^2 at a 10 m sweep, which
  // greedy_lookahead plans in seconds without a budget (docs/search.md).
  double max_lattice_points = 10000;
  // Cells of the prior's grid over the region's bounding box.
  double max_prior_cells = 25e6;
};

// The experiment's "limits" object, or the defaults.
WorkLimits read_work_limits(const JsonReader& experiment);

// Fails `at` (the sweep width or the camera) with one line saying what is
// too large and by how much when the sweep width `sw` over `region` needs
// more tracks (or, for a prior-aware pattern, lattice points) than the
// limits allow. `what` names the sweep ("sweep_width_m 0.04 m"), `slip`
// the likely cause ("the sweep width in another unit?").
void check_sweep_work(const JsonReader& at, const std::string& what, const std::string& slip, double sw,
                      const CoverageRegion& region, bool prior_aware, const WorkLimits& limits);

// Fails `at` (the prior) when its grid of `grid_m` cells over `region`
// would hold more than limits.max_prior_cells cells.
void check_prior_cells(const JsonReader& at, double grid_m, const CoverageRegion& region, const WorkLimits& limits);

}  // namespace sarbench
