#pragma once
// A coverage experiment's `target` (prior, detection model, sampled
// targets) and `budget`, validated when the scenario is read; the prior's
// grid and its probability of area are made once per region.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/search/detection.hpp"
#include "core/search/probability_grid.hpp"
#include "experiments/scenario/json_reader.hpp"

namespace sarbench {

struct GeoContext;

struct DetectionSpec {
  DetectionModel::Kind kind = DetectionModel::Kind::footprint;
  double pd = 1.0;
  std::optional<double> radius_m, fov_deg;  // disc: one of them
  std::optional<double> sweep_width_m;       // inverse cube: W (default: the trial's sweep width)
  // The model for a trial's sweep width and altitude.
  DetectionModel model(double sweep_width_m, double altitude_m) const;
};

struct TargetSpec {
  TargetPrior prior;
  DetectionSpec detection;
  std::size_t targets_per_trial = 0;
  // A raster's score: its cell centres (SAREnv's likelihood score, the
  // default) or its cells' areas (core/search/area_detection.hpp).
  bool evaluate_area = false;
  std::string prior_pointer;  // for errors found later (a prior outside a region)
  std::string file;
};

// A fleet's budget ("per": "fleet", the default) is the whole fleet's,
// split among its vehicles by their parts' shares of the searchable area;
// "per": "vehicle" gives each vehicle the whole budget.
struct Budget {
  std::optional<double> path_length_m, flight_time_s;
  bool per_vehicle = false;
  bool any() const { return path_length_m || flight_time_s; }
};

// The target of one region: the prior on its grid, which of its cells lie
// in the searchable area (the cells `poa` and `pos` count) and its POA (> 0).
struct RegionTarget {
  const TargetSpec* spec = nullptr;
  std::shared_ptr<const ProbabilityGrid> grid;
  std::vector<char> searchable;
  double poa = 0.0;
};

TargetSpec read_target(const JsonReader& r, const GeoContext& geo);
Budget read_budget(const JsonReader& r);

}  // namespace sarbench
