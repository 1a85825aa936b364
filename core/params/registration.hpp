#pragma once
// The registration every registry shares (planners, patterns, generators):
// the checks, the refusal of a duplicate name, and the
// plugin a registration is attributed to. Below the registries, so that
// each of them can use it without reaching core/plugin/.
#include <stdexcept>
#include <string>

#include "core/params/param_info.hpp"

namespace sarbench {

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
