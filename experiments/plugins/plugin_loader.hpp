#pragma once
// Loading plugins (core/plugin/plugin.hpp): dlopen, the version and ABI
// check, registration, and the record the manifest keeps.
#include <deque>
#include <string>

namespace sarbench {

struct LoadedPlugin {
  std::string path;     // absolute, normalised
  std::string sha256;   // of the file's bytes
  std::string name;     // sarbench_plugin_name()
  std::string version;  // sarbench_plugin_version()
};

// Loads the shared library at `path` (relative to the working directory)
// and runs its registration. A path already loaded (same file) is not
// loaded again. Throws InputError naming the plugin for a missing file, a
// file that is not a shared library, a library that is not a sarbench
// plugin, a plugin built against another sarbench version or plugin ABI,
// and a registration the registries refuse (a name that already exists).
const LoadedPlugin& load_plugin(const std::string& path);

// Every plugin loaded so far, in load order.
const std::deque<LoadedPlugin>& loaded_plugins();

}  // namespace sarbench
