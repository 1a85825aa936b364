#pragma once
// Planners by name, with their declared parameters, for scenarios and the
// CLI. A new planner is one file in core/planners/ with its class and its
// registered entry (see planner_registry() below), or a plugin calling
// register_planner (core/plugin/plugin.hpp).
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "core/params/param_info.hpp"
#include "core/params/registry.hpp"
#include "core/planners/planner.hpp"

namespace sarbench {

struct PlannerEntry {
  std::string name;
  std::string description;
  std::vector<ParamInfo> params;
  // Builds the planner from complete, validated values (complete_params).
  std::unique_ptr<Planner> (*make)(const ParamValues& values);
  // "" for a built-in planner; "<plugin name>@<version>" for one a plugin
  // registered (set by register_planner).
  std::string plugin = {};
  // The planner uses process-wide state (OMPL seeds every RNG from one
  // global generator), so threads must take turns: the runner gives its
  // trials worker processes, which also isolates crashes and hangs.
  bool process_isolation = false;
  // The planner can keep improving its path after the first solution: it
  // honours PlanRequest::objective and records progress. OMPL's optimising
  // planners say so by declaring `optimize` instead (planner_optimises).
  bool anytime = false;
};

// The planner improves its path when an objective other than
// first_solution is asked for: `anytime`, or it declares `optimize`.
bool planner_optimises(const PlannerEntry& entry);

// Built-ins first, then registrations in order. Entries never move (a
// deque), so pointers from find_planner stay valid after a registration.
const std::deque<PlannerEntry>& planner_entries();
// nullptr for an unknown name.
const PlannerEntry* find_planner(const std::string& name);

// thesis_rrt, thesis_rrt_biased, thesis_rrt_goal, rrt, then the OMPL
// baselines (ompl_rrt ... ompl_sbl, core/planners/ompl_planner.cpp), then
// plugins' planners.
std::vector<std::string> planner_names();

// Throw std::invalid_argument for an unknown name (listing the known ones).
std::string planner_description(const std::string& name);
std::vector<ParamInfo> planner_params(const std::string& name);

// Builds a planner; missing parameters take their defaults. Throws
// std::invalid_argument naming the known planners for an unknown name, the
// known parameters for an unknown parameter, and the range for a value out
// of range.
std::unique_ptr<Planner> make_planner(const std::string& name, const ParamValues& params = {});

// Appends a planner (from a plugin). Throws std::invalid_argument when the
// name is already registered, the name is empty, make is null or a default
// parameter value is out of its own range. Not thread-safe: register before
// running trials.
void register_planner(PlannerEntry entry);

// The registry itself, for the static registrars of the built-in planners:
// a planner's file defines a function returning its entry and registers it
// beside it (the rank orders `sarbench planners`: lower first, ties by name):
//
//   PlannerEntry my_planner_entry() { return {"my_planner", ...}; }
//   const BuiltInPlanner kRegistered{900, my_planner_entry};
Registry<PlannerEntry>& planner_registry();
using BuiltInPlanner = BuiltIn<PlannerEntry, planner_registry>;

}  // namespace sarbench
