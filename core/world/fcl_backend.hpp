#pragma once
// The FCL side of CollisionChecker: functions in the reach backend module
// (libsarbench_reach_backend.so, core/backend/reach_backend.hpp), loaded on
// first use. Declared here, below the backend, so that world/ does not
// include core/backend/ (which includes world/ and planners/).
#include "core/geometry/vec.hpp"
#include "core/world/world.hpp"

namespace sarbench {

// One checker's FCL objects (obstacles already validated): the module's
// functions, part of its table.
struct FclBackend {
  void* (*make_world)(const WorldSpec& world, double uav_radius);
  void (*free_world)(void* world);
  // The UAV sphere at p (a capsule along a -> b, a != b) touches no obstacle.
  bool (*sphere_free)(void* world, Vec3 p);
  bool (*capsule_free)(void* world, Vec3 a, Vec3 b);
  // Distance from p (from the segment a -> b) to the nearest obstacle
  // surface, 0 inside one, +infinity without obstacles.
  double (*point_clearance)(void* world, Vec3 p);
  double (*segment_clearance)(void* world, Vec3 a, Vec3 b);
};

// The loaded module's FCL functions (defined in core/backend/reach_backend.cpp,
// which loads the module on the first call). Throws std::runtime_error
// saying why when it cannot be loaded.
const FclBackend& fcl_backend();

// Inside the module (world/fcl_world.cpp): what its table points to.
namespace backend {
void* make_fcl_world(const WorldSpec& world, double uav_radius);
void free_fcl_world(void* world);
bool sphere_free(void* world, Vec3 p);
bool capsule_free(void* world, Vec3 a, Vec3 b);
double point_clearance(void* world, Vec3 p);
double segment_clearance(void* world, Vec3 a, Vec3 b);
}  // namespace backend

}  // namespace sarbench
