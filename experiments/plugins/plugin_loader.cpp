#include "experiments/plugins/plugin_loader.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

#include "core/plugin/plugin.hpp"
#include "experiments/plugins/sha256.hpp"
#include "experiments/scenario/input_error.hpp"

namespace sarbench {

namespace {

std::deque<LoadedPlugin>& plugins() {
  static std::deque<LoadedPlugin> list;
  return list;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

[[noreturn]] void fail(const std::string& path, const std::string& problem) { throw InputError(path, "", "plugin: " + problem); }

template <typename F>
F symbol(void* handle, const char* name) {
  return reinterpret_cast<F>(dlsym(handle, name));
}

}  // namespace

const std::deque<LoadedPlugin>& loaded_plugins() { return plugins(); }

const LoadedPlugin& load_plugin(const std::string& given) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (given.empty()) fail(given, "empty plugin path");
  if (!fs::exists(given, ec)) fail(given, "no such file");
  if (!fs::is_regular_file(given, ec)) fail(given, "not a regular file");
  // Absolute, so that dlopen never searches the library path for it.
  const std::string path = fs::weakly_canonical(fs::absolute(given), ec).string();
  for (const LoadedPlugin& p : plugins())
    if (p.path == path) return p;

  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    fail(given, "cannot load it as a shared library: " + one_line(err ? err : "unknown error"));
  }
  using StringFn = const char* (*)();
  using RegisterFn = void (*)();
  const auto abi = symbol<StringFn>(handle, "sarbench_plugin_abi_version");
  const auto name = symbol<StringFn>(handle, "sarbench_plugin_name");
  const auto version = symbol<StringFn>(handle, "sarbench_plugin_version");
  const auto reg = symbol<RegisterFn>(handle, "sarbench_plugin_register");
  if (!abi || !name || !version || !reg)
    fail(given, "not a sarbench plugin (it lacks the symbols SARBENCH_PLUGIN defines, e.g. sarbench_plugin_abi_version)");
  const std::string theirs = abi() ? abi() : "";
  const std::string ours = plugin_abi_version();
  if (theirs != ours)
    fail(given, "built against sarbench " + theirs + ", this is sarbench " + ours +
                    " (version/plugin ABI); rebuild the plugin against this sarbench");
  LoadedPlugin rec;
  rec.path = path;
  rec.name = name() ? name() : "";
  rec.version = version() ? version() : "";
  if (rec.name.empty()) fail(given, "the plugin declares an empty name");
  for (const LoadedPlugin& p : plugins())
    if (p.name == rec.name) fail(given, "a plugin named \"" + rec.name + "\" is already loaded from " + p.path);
  try {
    rec.sha256 = sha256_file_hex(path);
  } catch (const std::exception& e) {
    fail(given, e.what());
  }
  try {
    const PluginRegistrationScope scope(rec.name + "@" + rec.version);
    reg();
  } catch (const std::exception& e) {
    fail(given, "registration of " + rec.name + "@" + rec.version + " failed: " + one_line(e.what()));
  }
  // Never dlclose: registered entries point into the library.
  plugins().push_back(std::move(rec));
  return plugins().back();
}

}  // namespace sarbench
