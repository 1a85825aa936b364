// A plugin whose planner takes a built-in name: registration must fail
// with exit 2 and one line naming the plugin.
#include <memory>

#include "core/planners/rrt_planner.hpp"
#include "core/plugin/plugin.hpp"

SARBENCH_PLUGIN("duplicate", "0.1") {
  sarbench::register_planner({"rrt", "a second rrt", {},
                              [](const sarbench::ParamValues&) -> std::unique_ptr<sarbench::Planner> {
                                return std::make_unique<sarbench::RrtPlanner>(5.0, 0.05);
                              }});
}
