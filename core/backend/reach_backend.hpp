#pragma once
// The code that needs FCL and OMPL (collision queries, the OMPL adapters)
// lives in a module of its own, libsarbench_reach_backend.so, loaded on
// first use. Loading FCL and OMPL costs a process about 20 ms of dynamic
// relocation (FCL alone has 29k symbol relocations), which every sarbench
// command paid, coverage sweeps and `plan` included, for code only reach
// trials run.
//
// CollisionChecker and OmplPlanner forward to this table; nothing else
// needs it. The table's types are core's own, so the module is built from
// this source tree only (its version is checked on load).
#include "core/geometry/vec.hpp"
#include "core/planners/ompl_planner.hpp"
#include "core/world/world.hpp"

namespace sarbench {

class CollisionChecker;

struct ReachBackend {
  const char* version;  // SARBENCH_VERSION_STRING of the module's build
  // One checker's FCL objects (obstacles already validated).
  void* (*make_world)(const WorldSpec& world, double uav_radius);
  void (*free_world)(void* world);
  // The UAV sphere at p (a capsule along a -> b, a != b) touches no obstacle.
  bool (*sphere_free)(void* world, Vec3 p);
  bool (*capsule_free)(void* world, Vec3 a, Vec3 b);
  // Distance from p (from the segment a -> b) to the nearest obstacle
  // surface, 0 inside one, +infinity without obstacles.
  double (*point_clearance)(void* world, Vec3 p);
  double (*segment_clearance)(void* world, Vec3 a, Vec3 b);
  PlanResult (*ompl_solve)(OmplAlgorithm algorithm, const OmplPlannerParams& params, const PlanRequest& request,
                           CollisionChecker& checker);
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
