#include "core/world/collision_checker.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

namespace sarbench {

namespace {

// Radius of the probe used for clearance queries; FCL has no point or
// segment shape, so a vanishing sphere/capsule stands in and its radius is
// added back to the distance.
constexpr double kProbeRadius = 1e-6;

void check_obstacle(const Obstacle& o, std::size_t index) {
  auto fail = [index](const char* what) {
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
  }
}

// FCL primitives are centred on their local origin; ground-based solids are
// lifted by half their height.
std::unique_ptr<fcl::CollisionObjectd> make_fcl_object(const Obstacle& o) {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  switch (o.kind) {
    case ObstacleKind::cylinder:
      geometry = std::make_shared<fcl::Cylinderd>(o.radius, o.height);
      tf.translation() = fcl::Vector3d(o.position.x, o.position.y, o.position.z + 0.5 * o.height);
      break;
    case ObstacleKind::cone:
      // FCL's cone has its base at local z = -h/2 and its apex at +h/2.
      geometry = std::make_shared<fcl::Coned>(o.radius, o.height);
      tf.translation() = fcl::Vector3d(o.position.x, o.position.y, o.position.z + 0.5 * o.height);
      break;
    case ObstacleKind::sphere:
      geometry = std::make_shared<fcl::Sphered>(o.radius);
      tf.translation() = fcl::Vector3d(o.position.x, o.position.y, o.position.z);
      break;
    case ObstacleKind::box: {
      geometry = std::make_shared<fcl::Boxd>(o.size.x, o.size.y, o.size.z);
      const double yaw = o.yaw_deg * std::numbers::pi / 180.0;
      tf.linear() = fcl::AngleAxisd(yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
      tf.translation() = fcl::Vector3d(o.position.x, o.position.y, o.position.z);
      break;
    }
  }
  auto object = std::make_unique<fcl::CollisionObjectd>(geometry, tf);
  object->computeAABB();
  return object;
}

struct CollideData {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  bool hit = false;
};

// Stops the broadphase traversal at the first contact: validity needs no more.
bool first_contact(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* raw) {
  auto* data = static_cast<CollideData*>(raw);
  if (data->hit) return true;
  data->result.clear();
  fcl::collide(a, b, data->request, data->result);
  data->hit = data->result.isCollision();
  return data->hit;
}

fcl::Vector3d to_fcl(Vec3 v) { return {v.x, v.y, v.z}; }

}  // namespace

struct CollisionChecker::Fcl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
  fcl::DynamicAABBTreeCollisionManagerd manager;

  // Reused query objects; their geometry is resized in place.
  fcl::Capsuled* capsule = nullptr;
  std::unique_ptr<fcl::CollisionObjectd> sphere_query;
  std::unique_ptr<fcl::CollisionObjectd> capsule_query;
  fcl::Capsuled* probe_capsule = nullptr;
  std::unique_ptr<fcl::CollisionObjectd> probe_sphere_query;
  std::unique_ptr<fcl::CollisionObjectd> probe_capsule_query;

  bool collides(fcl::CollisionObjectd& query) {
    if (obstacles.empty()) return false;
    CollideData data;
    manager.collide(&query, &data, first_contact);
    return data.hit;
  }

  double distance(fcl::CollisionObjectd& query) {
    if (obstacles.empty()) return std::numeric_limits<double>::infinity();
    fcl::DefaultDistanceData<double> data;
    // FCL's own GJK: libccd's distance for capsules against cylinders and
    // cones is off by millimetres, the built-in solver by ~1e-6 m.
    data.request.gjk_solver_type = fcl::GST_INDEP;
    manager.distance(&query, &data, fcl::DefaultDistanceFunction<double>);
    return data.result.min_distance;
  }

  static void place_point(fcl::CollisionObjectd& query, Vec3 p) {
    query.setTransform(fcl::Transform3d(Eigen::Translation3d(to_fcl(p))));
    query.computeAABB();  // the broadphase reads the cached world AABB
  }

  // FCL capsules lie along local z, centred on the origin.
  static void place_segment(fcl::CollisionObjectd& query, fcl::Capsuled& shape, Vec3 a, Vec3 b) {
    const Vec3 d = b - a;
    const double length = norm(d);
    shape.lz = length;
    shape.computeLocalAABB();
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = Eigen::Quaterniond::FromTwoVectors(fcl::Vector3d::UnitZ(), to_fcl(d)).toRotationMatrix();
    tf.translation() = to_fcl(a + 0.5 * d);
    query.setTransform(tf);
    query.computeAABB();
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

  std::vector<fcl::CollisionObjectd*> raw;
  for (const Obstacle& o : world.obstacles) {
    fcl_->obstacles.push_back(make_fcl_object(o));
    raw.push_back(fcl_->obstacles.back().get());
  }
  if (!raw.empty()) {
    fcl_->manager.registerObjects(raw);
    fcl_->manager.setup();
  }

  // A zero UAV radius still needs a proper shape for FCL: use the probe size.
  const double r = std::max(uav_radius, kProbeRadius);
  fcl_->sphere_query = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(r));
  auto capsule = std::make_shared<fcl::Capsuled>(r, 1.0);
  fcl_->capsule = capsule.get();
  fcl_->capsule_query = std::make_unique<fcl::CollisionObjectd>(capsule);
  fcl_->probe_sphere_query = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(kProbeRadius));
  auto probe = std::make_shared<fcl::Capsuled>(kProbeRadius, 1.0);
  fcl_->probe_capsule = probe.get();
  fcl_->probe_capsule_query = std::make_unique<fcl::CollisionObjectd>(probe);
}

CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

bool CollisionChecker::inside_bounds(Vec3 p) const {
  const Vec3 lo = world_.bounds_min;
  const Vec3 hi = world_.bounds_max;
  return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
}

bool CollisionChecker::point_valid(Vec3 p) {
  ++point_checks_;
  if (!inside_bounds(p)) return false;
  Fcl::place_point(*fcl_->sphere_query, p);
  return !fcl_->collides(*fcl_->sphere_query);
}

bool CollisionChecker::motion_valid(Vec3 a, Vec3 b) {
  ++motion_checks_;
  // The bounds are a box, hence convex: both ends inside means all inside.
  if (!inside_bounds(a) || !inside_bounds(b)) return false;
  if (a == b) {
    Fcl::place_point(*fcl_->sphere_query, a);
    return !fcl_->collides(*fcl_->sphere_query);
  }
  Fcl::place_segment(*fcl_->capsule_query, *fcl_->capsule, a, b);
  return !fcl_->collides(*fcl_->capsule_query);
}

double CollisionChecker::clearance(Vec3 p) {
  Fcl::place_point(*fcl_->probe_sphere_query, p);
  const double d = fcl_->distance(*fcl_->probe_sphere_query);
  return d <= 0.0 ? 0.0 : d + kProbeRadius;
}

double CollisionChecker::path_clearance(const std::vector<Vec3>& path) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  if (path.size() == 1) return clearance(path.front());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < path.size(); ++i) {
    double d = 0.0;
    if (path[i - 1] == path[i]) {
      d = clearance(path[i]);
    } else {
      Fcl::place_segment(*fcl_->probe_capsule_query, *fcl_->probe_capsule, path[i - 1], path[i]);
      d = fcl_->distance(*fcl_->probe_capsule_query);
      d = d <= 0.0 ? 0.0 : d + kProbeRadius;
    }
    if (d < best) best = d;
    if (best == 0.0) break;
  }
  return best;
}

}  // namespace sarbench
