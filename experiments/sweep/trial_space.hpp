#pragma once
// The trial list of a scenario: the cartesian product of every swept
// parameter, times the seeds. Trials are never materialised; a trial index
// decodes (mixed radix) into its parameters, so 10^7 trials cost nothing.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/coverage/pattern.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "experiments/scenario/scenario.hpp"

namespace sarbench {

struct Trial {
  std::uint64_t index = 0;  // position in the scenario's trial order
  const ExperimentSpec* experiment = nullptr;
  std::string kind;
  std::string algorithm;
  // Coverage parameters.
  const RegionSpec* region = nullptr;
  Rectangle rectangle;
  Vec2 home;
  double sweep_width_m = 0.0;
  double altitude_m = 0.0;
  double speed_m_s = 0.0;
  Pattern pattern = Pattern::parallel_line;
  VehicleProfile profile;
  std::string params;  // swept profile overrides, "name=value;..."
  // Reach parameters.
  const ReachSpec* reach = nullptr;
  std::vector<std::vector<double>> generator_values;  // per generator, per parameter
  double goal_tolerance_m = 0.0;
  double uav_radius_m = 0.0;
  const PlannerSpec* planner = nullptr;
  std::map<std::string, double> planner_params;
  std::int64_t max_iterations = 0;
  double time_limit_s = 0.0;
  std::uint64_t world_seed = 0;  // same for every planner of a seed index: a fair comparison

  std::uint64_t seed_index = 0;
  std::uint64_t seed = 0;  // derived from the scenario seed and the trial's identity
};

// One named axis of the sweep, for `plan` and reports.
struct SweepAxis {
  std::string experiment;
  std::string name;
  std::size_t size;
};

class TrialSpace {
 public:
  explicit TrialSpace(const Scenario& scenario);

  std::uint64_t size() const { return total_; }
  Trial trial(std::uint64_t index) const;
  std::vector<SweepAxis> axes() const;

 private:
  Trial reach_trial(Trial t, const std::vector<std::uint64_t>& digit) const;
  struct Block {
    const ExperimentSpec* experiment;
    std::uint64_t first;
    std::uint64_t count;
    std::vector<std::uint64_t> radix;  // innermost last
  };
  const Scenario* scenario_;
  std::vector<Block> blocks_;
  std::uint64_t total_ = 0;
};

}  // namespace sarbench
