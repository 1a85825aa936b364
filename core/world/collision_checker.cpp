#include "core/world/collision_checker.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/world/fcl_backend.hpp"

namespace sarbench {

namespace {

void check_obstacle(const Obstacle& o, std::size_t index) {
  auto fail = [index](const std::string& what) {
    throw std::invalid_argument("obstacle " + std::to_string(index) + ": " + what);
  };
  switch (o.kind) {
    case ObstacleKind::cylinder:
    case ObstacleKind::cone:
      if (!(o.radius > 0.0) || !(o.height > 0.0)) fail("radius and height must be positive");
      break;
    case ObstacleKind::sphere:
      if (!(o.radius > 0.0)) fail("radius must be positive");
      break;
    case ObstacleKind::box:
      if (!(o.size.x > 0.0) || !(o.size.y > 0.0) || !(o.size.z > 0.0)) fail("box size must be positive");
      break;
    case ObstacleKind::prism: {
      if (!(o.height > 0.0)) fail("height must be positive");
      if (o.rings.empty()) fail("a prism needs a footprint ring");
      for (const Ring& ring : o.rings)
        for (const Vec2& p : ring)
          if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail("footprint vertices must be finite");
      const std::string p = polygon_problem(o.rings.front(), {o.rings.begin() + 1, o.rings.end()});
      if (!p.empty()) fail("footprint: " + p);
      break;
    }
  }
}

}  // namespace

// The FCL objects live in the reach backend (loaded on first use); this
// holds them and frees them there.
struct CollisionChecker::Fcl {
  const FclBackend* backend = nullptr;
  void* world = nullptr;
  ~Fcl() {
    if (world) backend->free_world(world);
  }
};

CollisionChecker::CollisionChecker(const WorldSpec& world, double uav_radius)
    : world_(world), uav_radius_(uav_radius), fcl_(std::make_unique<Fcl>()) {
  if (!(uav_radius >= 0.0)) throw std::invalid_argument("UAV radius must be non-negative");
  const Vec3 lo = world.bounds_min;
  const Vec3 hi = world.bounds_max;
  if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z))
    throw std::invalid_argument("world bounds_min must not exceed bounds_max");
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) check_obstacle(world.obstacles[i], i);
  if (world.terrain) {
    if (!(world.terrain_clearance_m >= 0.0) || !std::isfinite(world.terrain_clearance_m))
      throw std::invalid_argument("terrain clearance must be a finite number >= 0");
    // The mesh is a surface: above it is free, below it solid, so its outline
    // must hold every centre the bounds allow.
    for (const Vec2 corner : {Vec2{lo.x, lo.y}, Vec2{hi.x, lo.y}, Vec2{hi.x, hi.y}, Vec2{lo.x, hi.y}})
      if (!world.terrain->covers(corner)) throw std::invalid_argument("the world bounds leave the terrain mesh");
  }
  fcl_->backend = &fcl_backend();
  fcl_->world = fcl_->backend->make_world(world, uav_radius);
}

CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

bool CollisionChecker::inside_bounds(Vec3 p) const {
  const Vec3 lo = world_.bounds_min;
  const Vec3 hi = world_.bounds_max;
  return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}

bool CollisionChecker::above_ground(Vec3 p) const {
  // NaN (outside the mesh) compares false: not above it.
  return !world_.terrain || p.z > world_.terrain->height({p.x, p.y});
}

bool CollisionChecker::point_valid(Vec3 p) {
  ++point_checks_;
  if (!inside_bounds(p) || !above_ground(p)) return false;
  return fcl_->backend->sphere_free(fcl_->world, p);
}

bool CollisionChecker::motion_valid(Vec3 a, Vec3 b) {
  ++motion_checks_;
  // The bounds are a box, hence convex: both ends inside means all inside.
  if (!inside_bounds(a) || !inside_bounds(b)) return false;
  // Above the ground at both ends and not touching the mesh between them:
  // above it all along (a segment that went under would cross the mesh).
  if (!above_ground(a) || !above_ground(b)) return false;
  if (a == b) return fcl_->backend->sphere_free(fcl_->world, a);
  return fcl_->backend->capsule_free(fcl_->world, a, b);
}

double CollisionChecker::clearance(Vec3 p) {
  if (!above_ground(p)) return 0.0;
  return fcl_->backend->point_clearance(fcl_->world, p);
}

double CollisionChecker::path_clearance(const std::vector<Vec3>& path) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  if (path.size() == 1) return clearance(path.front());
  for (const Vec3& p : path)
    if (!above_ground(p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double d = path[i - 1] == path[i] ? clearance(path[i])
                                            : fcl_->backend->segment_clearance(fcl_->world, path[i - 1], path[i]);
    if (d < best) best = d;
    if (best == 0.0) break;
  }
  return best;
}

}  // namespace sarbench
