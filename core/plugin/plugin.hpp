#pragma once
#include <stdexcept>
#include <string>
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

// While alive, every register_planner / register_pattern / register_generator
// call is attributed to plugin `id` ("name@version"). Used by the host's
// loader around sarbench_plugin_register(); not for plugins themselves.
class PluginRegistrationScope {
 public:
  explicit PluginRegistrationScope(const std::string& id);
  ~PluginRegistrationScope();
  PluginRegistrationScope(const PluginRegistrationScope&) = delete;
  PluginRegistrationScope& operator=(const PluginRegistrationScope&) = delete;
};

// The plugin being registered ("" outside a PluginRegistrationScope).
const std::string& registering_plugin();

// The registration every registry shares: checks the entry, refuses a name
// that is already registered (saying by whom), stamps the registering
// plugin and appends. `kind` is "planner", "pattern" or "generator".
template <class Entries, class Entry>
void append_registration(Entries& registry, Entry entry, const char* kind, bool has_factory) {
  check_registration(kind, entry.name, has_factory, entry.params);
  for (const auto& e : registry)
    if (e.name == entry.name)
      throw std::invalid_argument(std::string(kind) + " '" + entry.name + "' is already registered" +
                                  (e.plugin.empty() ? " (built in)" : " by plugin " + e.plugin));
  entry.plugin = registering_plugin();
  registry.push_back(std::move(entry));
}

}  // namespace sarbench
