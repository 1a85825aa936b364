// libsarbench_reach_backend.so's entry point: the table core's
// CollisionChecker and OmplPlanner call through.
#include "core/backend/reach_backend.hpp"
#include "core/plugin/version.hpp"

extern "C" const sarbench::ReachBackend* sarbench_reach_backend_table() {
  namespace b = sarbench::backend;
  static const sarbench::ReachBackend table{
      SARBENCH_VERSION_STRING,
      {b::make_fcl_world, b::free_fcl_world, b::sphere_free, b::capsule_free, b::point_clearance, b::segment_clearance},
      b::ompl_solve};
  return &table;
}
