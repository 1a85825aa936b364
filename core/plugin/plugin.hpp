#pragma once
// Writing a sarbench plugin: a shared library (CMake: add_library(mine
// MODULE ...) linked to sarbench::core) that registers planners, coverage
// patterns or world generators in the same registries as the built-in ones.
//
//   #include "core/plugin/plugin.hpp"
//   SARBENCH_PLUGIN("my_plugin", "1.0.0") {
//     sarbench::register_planner({"my_planner", "what it does", {params...}, make_my_planner});
//   }
//
// `sarbench run --plugin libmine.so` (or "plugins": ["libmine.so"] in a
// scenario) loads it: the host checks sarbench_plugin_abi_version() against
// its own version and plugin ABI, then calls sarbench_plugin_register().
// A registration of a name that already exists throws
// std::invalid_argument, which the host reports (exit 2). Algorithms from a
// plugin have "<plugin name>@<plugin version>" in their entry's `plugin`
// field, and that identity enters their trial seeds.
//
// None of these headers includes FCL, OMPL or Boost.
#include "core/coverage/pattern_registry.hpp"
#include "core/params/registration.hpp"
#include "core/planners/planner_registry.hpp"
#include "core/plugin/version.hpp"
#include "core/world/generator_registry.hpp"

#define SARBENCH_PLUGIN_EXPORT __attribute__((visibility("default")))

// Defines the plugin's entry points; the braces that follow are the body of
// its registration function.
#define SARBENCH_PLUGIN(plugin_name, plugin_version)                                                        \
  static void sarbench_plugin_register_body();                                                              \
  extern "C" SARBENCH_PLUGIN_EXPORT const char* sarbench_plugin_abi_version() { return SARBENCH_PLUGIN_ABI_STRING; } \
  extern "C" SARBENCH_PLUGIN_EXPORT const char* sarbench_plugin_name() { return plugin_name; }             \
  extern "C" SARBENCH_PLUGIN_EXPORT const char* sarbench_plugin_version() { return plugin_version; }       \
  extern "C" SARBENCH_PLUGIN_EXPORT void sarbench_plugin_register() { sarbench_plugin_register_body(); }     \
  static void sarbench_plugin_register_body()

namespace sarbench {

// The host's "<version>/<plugin ABI>" (SARBENCH_PLUGIN_ABI_STRING of the
// library itself, not of the headers a caller was compiled with).
const char* plugin_abi_version();

}  // namespace sarbench
