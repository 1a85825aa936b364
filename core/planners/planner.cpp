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

}  // namespace sarbench
