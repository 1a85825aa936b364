#include "core/backend/reach_backend.hpp"

#include <dlfcn.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "core/backend/optional_module.hpp"
#include "core/plugin/version.hpp"

namespace sarbench {

namespace {

const ReachBackend& load() {
  // Never closed: its objects (OMPL's singletons among them) live as long
  // as the process. SARBENCH_REACH_BACKEND names another file.
  std::string failure;
  void* handle = open_optional_module("libsarbench_reach_backend.so", "SARBENCH_REACH_BACKEND",
                                      "sarbench_reach_backend_table", failure);
  if (handle == nullptr) throw std::runtime_error("cannot load the reach backend: " + failure);
  using Entry = const ReachBackend* (*)();
  const ReachBackend* table = reinterpret_cast<Entry>(dlsym(handle, "sarbench_reach_backend_table"))();
  if (table == nullptr || table->version == nullptr || std::strcmp(table->version, SARBENCH_VERSION_STRING) != 0)
    throw std::runtime_error(std::string("the reach backend was built as sarbench ") +
                             (table && table->version ? table->version : "?") + ", this library is " +
                             SARBENCH_VERSION_STRING);
  return *table;
}

}  // namespace

const ReachBackend& reach_backend() {
  // A failed load throws out of the initialisation, which is retried on
  // the next call (and fails the same way).
  static const ReachBackend& table = load();
  return table;
}

const FclBackend& fcl_backend() { return reach_backend().fcl; }

OmplSolve ompl_backend_solve() { return reach_backend().ompl_solve; }

}  // namespace sarbench
