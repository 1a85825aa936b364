#pragma once
// Internal to libsarbench_reach_backend.so: the functions its table points
// to (core/backend/reach_backend.hpp), defined beside the FCL and OMPL code
// they wrap.
#include <vector>

#include "core/backend/reach_backend.hpp"

namespace sarbench::backend {

void* make_fcl_world(const WorldSpec& world, double uav_radius);
void free_fcl_world(void* world);
bool sphere_free(void* world, Vec3 p);
bool capsule_free(void* world, Vec3 a, Vec3 b);
double point_clearance(void* world, Vec3 p);
double segment_clearance(void* world, Vec3 a, Vec3 b);

PlanResult ompl_solve(OmplAlgorithm algorithm, const OmplPlannerParams& params, const PlanRequest& request,
                      CollisionChecker& checker);

}  // namespace sarbench::backend
