#include "core/planners/planner.hpp"

namespace sarbench {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::ok: return "ok";
    case PlanStatus::failed: return "failed";
    case PlanStatus::timeout: return "timeout";
  }
  return "unknown";
}

const char* to_string(PlanObjective objective) {
  switch (objective) {
    case PlanObjective::first_solution: return "first_solution";
    case PlanObjective::path_length: return "path_length";
    case PlanObjective::flight_time: return "flight_time";
  }
  return "unknown";
}

bool parse_objective(const std::string& name, PlanObjective& out) {
  for (PlanObjective o : {PlanObjective::first_solution, PlanObjective::path_length, PlanObjective::flight_time})
    if (name == to_string(o)) {
      out = o;
      return true;
    }
  return false;
}

}  // namespace sarbench
