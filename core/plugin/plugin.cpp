#include "core/plugin/plugin.hpp"

namespace sarbench {

namespace {
std::string& current() {
  static std::string id;
  return id;
}
}  // namespace

const char* plugin_abi_version() { return SARBENCH_PLUGIN_ABI_STRING; }

PluginRegistrationScope::PluginRegistrationScope(const std::string& id) { current() = id; }
PluginRegistrationScope::~PluginRegistrationScope() { current().clear(); }

const std::string& registering_plugin() { return current(); }

}  // namespace sarbench
