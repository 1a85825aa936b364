#pragma once
// The code that needs FCL and OMPL (collision queries, the OMPL adapters)
// lives in a module of its own, libsarbench_reach_backend.so, loaded on
// first use. Loading FCL and OMPL costs a process about 20 ms of dynamic
// relocation (FCL alone has 29k symbol relocations), which every sarbench
// command paid, coverage sweeps and `plan` included, for code only reach
// trials run.
//
// CollisionChecker and OmplPlanner forward to this table through
// fcl_backend() and ompl_backend_solve(), declared beside them (world/,
// planners/) and defined in reach_backend.cpp: the backend sits above the
// folders it serves. The table's types are core's own, so the module is
// built from this source tree only (its version is checked on load).
#include "core/planners/ompl_backend.hpp"
#include "core/world/fcl_backend.hpp"

namespace sarbench {

struct ReachBackend {
  const char* version;  // SARBENCH_VERSION_STRING of the module's build
  FclBackend fcl;       // core/world/fcl_backend.hpp
  OmplSolve ompl_solve;  // core/planners/ompl_backend.hpp
};

// The module's table, loaded once (thread-safe) where the optional modules
// are looked for (core/backend/optional_module.hpp: beside the executable,
// in ../lib, beside libsarbench_core.so; SARBENCH_REACH_BACKEND overrides).
// Throws std::runtime_error saying why when it cannot be loaded or was
// built as another version.
const ReachBackend& reach_backend();

}  // namespace sarbench

// The module's entry point (the one symbol it exports).
extern "C" __attribute__((visibility("default"))) const sarbench::ReachBackend* sarbench_reach_backend_table();
