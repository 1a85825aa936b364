#pragma once
// Reach experiments (kind "reach") of scenario format 1.
#include "experiments/scenario/json_reader.hpp"
#include "experiments/scenario/scenario.hpp"

namespace sarbench {

inline constexpr const char* kReachKeys[] = {"name", "kind", "seeds", "vehicle", "world", "start", "goal",
                                              "goal_tolerance_m", "uav_radius_m", "speed_m_s", "planners", "reference"};

ReachSpec read_reach(const JsonReader& experiment, std::uint64_t scenario_seed);

// Builds the trial's world: explicit obstacles plus each generator with the
// given parameter values (one value per generator parameter, in order).
WorldSpec build_world(const ReachSpec& reach, const std::vector<std::vector<double>>& generator_values, double uav_radius,
                      std::uint64_t world_seed);

}  // namespace sarbench
