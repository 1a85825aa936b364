#pragma once
// Exact collision and clearance queries of a spherical UAV against a world,
// backed by one FCL broadphase manager. FCL stays inside the .cpp (pimpl):
// its headers cost seconds per including file.
//
// One checker per planning trial: queries reuse internal FCL objects and bump
// counters, so a checker is not safe to share between threads.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/world/world.hpp"

namespace sarbench {

class CollisionChecker {
 public:
  // Throws std::invalid_argument for a negative radius, inverted bounds, a
  // degenerate obstacle (non-positive radius, height or size; a prism footprint
  // that polygon_problem refuses), a negative terrain clearance or bounds
  // whose xy rectangle leaves the terrain mesh.
  CollisionChecker(const WorldSpec& world, double uav_radius);
  ~CollisionChecker();
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // The centre lies inside the closed bounds (and above the terrain mesh)
  // and the UAV sphere does not touch any obstacle (nor comes within
  // radius + terrain_clearance_m of the mesh). (Bounds limit the centre, as the thesis clamps
  // positions to them; the sphere may overhang the volume's faces.)
  bool point_valid(Vec3 p);

  // The whole straight motion a -> b is free: both ends inside the bounds and
  // the swept sphere, an FCL capsule of the UAV radius around the segment,
  // touches no obstacle (one of radius + terrain_clearance_m no terrain
  // triangle, both ends above the mesh). Exact, no sampling. a == b is a
  // point check.
  bool motion_valid(Vec3 a, Vec3 b);

  // Distance from the point to the nearest obstacle surface (the UAV radius
  // is not subtracted); 0 when inside an obstacle, +infinity without
  // obstacles. FCL distance query with a sphere of 1e-6 m radius (added
  // back), so the figure is exact to about 1e-6 m. The terrain mesh is a
  // surface among them; 0 below it. Not counted as a check.
  double clearance(Vec3 p);

  // Smallest distance from any segment of the polyline to an obstacle
  // surface, same conventions as clearance(); each segment is queried as a
  // capsule of 1e-6 m radius. A single point is a point query; an empty
  // path gives +infinity.
  double path_clearance(const std::vector<Vec3>& path);

  bool inside_bounds(Vec3 p) const;
  // Above the terrain mesh (strictly); true without a terrain.
  bool above_ground(Vec3 p) const;

  // Counters of this instance: point_valid and motion_valid calls.
  std::int64_t collision_checks() const { return point_checks_ + motion_checks_; }
  std::int64_t point_checks() const { return point_checks_; }
  std::int64_t motion_checks() const { return motion_checks_; }

  double uav_radius() const { return uav_radius_; }
  const WorldSpec& world() const { return world_; }

 private:
  struct Fcl;
  WorldSpec world_;
  double uav_radius_ = 0.0;
  std::int64_t point_checks_ = 0;
  std::int64_t motion_checks_ = 0;
  std::unique_ptr<Fcl> fcl_;
};

}  // namespace sarbench
