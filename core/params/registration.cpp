#include "core/params/registration.hpp"

namespace sarbench {

namespace {
std::string& current() {
  static std::string id;
  return id;
}
}  // namespace

PluginRegistrationScope::PluginRegistrationScope(const std::string& id) { current() = id; }
PluginRegistrationScope::~PluginRegistrationScope() { current().clear(); }

const std::string& registering_plugin() { return current(); }

}  // namespace sarbench
