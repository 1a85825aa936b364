#pragma once
// A 3D world for reach planning: an axis-aligned flight volume and the solid
// obstacles in it. The volume bounds the UAV's reference point (its centre);
// everything outside the obstacles is free space (there is no implicit ground).
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/world/obstacle.hpp"

namespace sarbench {

struct WorldSpec {
  Vec3 bounds_min{};
  Vec3 bounds_max{};
  std::vector<Obstacle> obstacles;
};

}  // namespace sarbench
