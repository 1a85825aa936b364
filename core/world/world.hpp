#pragma once
// A 3D world for reach planning: an axis-aligned flight volume and the solid
// obstacles in it. The volume bounds the UAV's reference point (its centre);
// everything outside the obstacles is free space (there is no implicit
// ground), unless the world has a terrain: then everything below its mesh
// is solid, and the UAV keeps terrain_clearance_m more than its radius from
// the mesh.
#include <memory>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/terrain/terrain_mesh.hpp"
#include "core/world/obstacle.hpp"

namespace sarbench {

struct WorldSpec {
  Vec3 bounds_min{};
  Vec3 bounds_max{};
  std::vector<Obstacle> obstacles;
  // Shared: the same model for every trial of an experiment. Its outline
  // must contain the bounds' xy rectangle (CollisionChecker checks).
  std::shared_ptr<const TerrainMesh> terrain = nullptr;
  double terrain_clearance_m = 0.0;
};

}  // namespace sarbench
