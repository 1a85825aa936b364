#pragma once
// A solid obstacle of a 3D world. Plain data: the collision checker turns it
// into FCL geometry, the tests into exact distance functions.
#include <utility>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/region/region.hpp"

namespace sarbench {

enum class ObstacleKind { cylinder, cone, sphere, box, prism };

// Field use per kind (unused fields stay zero):
//   cylinder: position = centre of the base disc, radius, height (upwards, along +z)
//   cone:     position = centre of the base disc, radius = base radius, height (apex above)
//   sphere:   position = centre, radius
//   box:      position = centre, size = full edge lengths, yaw_deg = rotation about +z
//   prism:    rings = a footprint polygon in the xy plane (outer ring, then
//             holes; any winding, not closed), extruded from position.z up
//             by height (a building; position.x and .y stay zero)
struct Obstacle {
  ObstacleKind kind = ObstacleKind::sphere;
  Vec3 position{};
  double radius = 0.0;
  double height = 0.0;
  Vec3 size{};
  double yaw_deg = 0.0;
  std::vector<Ring> rings;
};

inline Obstacle make_cylinder(Vec3 base_centre, double radius, double height) {
  return {ObstacleKind::cylinder, base_centre, radius, height, {}, 0.0, {}};
}
inline Obstacle make_cone(Vec3 base_centre, double base_radius, double height) {
  return {ObstacleKind::cone, base_centre, base_radius, height, {}, 0.0, {}};
}
inline Obstacle make_sphere(Vec3 centre, double radius) {
  return {ObstacleKind::sphere, centre, radius, 0.0, {}, 0.0, {}};
}
inline Obstacle make_box(Vec3 centre, Vec3 size, double yaw_deg = 0.0) {
  return {ObstacleKind::box, centre, 0.0, 0.0, size, yaw_deg, {}};
}
inline Obstacle make_prism(std::vector<Ring> rings, double base_z, double height) {
  return {ObstacleKind::prism, {0.0, 0.0, base_z}, 0.0, height, {}, 0.0, std::move(rings)};
}

}  // namespace sarbench
