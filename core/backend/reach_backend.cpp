#include "core/backend/reach_backend.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/plugin/version.hpp"

namespace sarbench {

namespace {

std::atomic<bool> g_loaded{false};

// Beside this library: the build tree keeps both in core/, an install in
// lib/ (and the Debian package in /usr/lib/<triplet>).
std::string module_path() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&module_path), &info) == 0 || info.dli_fname == nullptr)
    throw std::runtime_error("cannot locate libsarbench_core.so to load the reach backend beside it");
  std::string dir = info.dli_fname;
  const std::size_t slash = dir.rfind('/');
  dir = slash == std::string::npos ? "." : dir.substr(0, slash);
  return dir + "/libsarbench_reach_backend.so";
}

const ReachBackend& load() {
  const std::string path = module_path();
  // Never closed: its objects (OMPL's singletons among them) live as long
  // as the process.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw std::runtime_error("cannot load the reach backend: " + std::string(dlerror()));
  using Entry = const ReachBackend* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "sarbench_reach_backend_table"));
  if (entry == nullptr) throw std::runtime_error(path + " is not a sarbench reach backend (no entry point)");
  const ReachBackend* table = entry();
  if (table == nullptr || table->version == nullptr || std::strcmp(table->version, SARBENCH_VERSION_STRING) != 0)
    throw std::runtime_error(path + " was built as sarbench " + (table && table->version ? table->version : "?") +
                             ", this library is " + SARBENCH_VERSION_STRING);
  g_loaded = true;
  return *table;
}

}  // namespace

const ReachBackend& reach_backend() {
  // A failed load throws out of the initialisation, which is retried on
  // the next call (and fails the same way).
  static const ReachBackend& table = load();
  return table;
}

bool reach_backend_loaded() { return g_loaded; }

}  // namespace sarbench
