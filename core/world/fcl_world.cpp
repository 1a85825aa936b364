// The FCL side of CollisionChecker (core/world/collision_checker.hpp), in
// libsarbench_reach_backend.so: one broadphase manager over the obstacles,
// the terrain's triangle mesh (a BVH of its own, queried with the UAV
// radius plus the terrain clearance) and reused query objects.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <vector>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "core/world/fcl_backend.hpp"
#include "core/world/footprint_pieces.hpp"

namespace sarbench::backend {

namespace {

// Radius of the probe used for clearance queries; FCL has no point or
// segment shape, so a vanishing sphere/capsule stands in and its radius is
// added back to the distance.
constexpr double kProbeRadius = 1e-6;

// A convex footprint piece (counter-clockwise) extruded from z0 to z1: a
// solid FCL convex whose faces (top, bottom, one per side) wind outwards.
std::shared_ptr<fcl::CollisionGeometryd> make_convex_prism(const Ring& piece, double z0, double z1) {
  const int n = static_cast<int>(piece.size());
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const Vec2& p : piece) vertices->emplace_back(p.x, p.y, z0);
  for (const Vec2& p : piece) vertices->emplace_back(p.x, p.y, z1);
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);
  for (int i = 0; i < n; ++i) faces->push_back(n + i);  // top, counter-clockwise seen from above
  faces->push_back(n);
  for (int i = n; i-- > 0;) faces->push_back(i);  // bottom, reversed
  for (int i = 0; i < n; ++i) faces->insert(faces->end(), {4, i, (i + 1) % n, n + (i + 1) % n, n + i});
  return std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
}

// FCL primitives are centred on their local origin; ground-based solids are
// lifted by half their height. A prism (a building footprint, possibly
// non-convex) is one object per convex piece of its footprint.
std::vector<std::unique_ptr<fcl::CollisionObjectd>> make_fcl_objects(const Obstacle& o) {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> out;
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
    case ObstacleKind::prism:
      for (const Ring& piece : convex_pieces(o.rings)) {
        out.push_back(std::make_unique<fcl::CollisionObjectd>(
            make_convex_prism(piece, o.position.z, o.position.z + o.height), tf));
        out.back()->computeAABB();
      }
      return out;
  }
  out.push_back(std::make_unique<fcl::CollisionObjectd>(geometry, tf));
  out.back()->computeAABB();
  return out;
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

// The terrain's triangles as one FCL mesh: a surface, not a solid (the
// checker refuses points below it, core/world/collision_checker.cpp).
// Built once per TerrainMesh and shared by every checker over it (the
// trials of an experiment, on any thread: queries only read it), since the
// BVH of a whole model takes seconds to build.
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> terrain_model(const std::shared_ptr<const TerrainMesh>& mesh) {
  using Model = fcl::BVHModel<fcl::OBBRSSd>;
  static std::mutex mutex;
  static std::vector<std::pair<std::weak_ptr<const TerrainMesh>, std::shared_ptr<Model>>> built;
  const std::lock_guard<std::mutex> lock(mutex);
  std::erase_if(built, [](const auto& e) { return e.first.expired(); });
  for (const auto& [owner, model] : built)
    if (owner.lock() == mesh) return model;
  auto model = std::make_shared<Model>();
  std::vector<fcl::Vector3d> points;
  points.reserve(mesh->vertices().size());
  for (const Vec3& v : mesh->vertices()) points.push_back(to_fcl(v));
  std::vector<fcl::Triangle> triangles;
  for (const auto& t : mesh->triangles()) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  built.emplace_back(mesh, model);
  return model;
}

struct FclWorld {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::unique_ptr<fcl::CollisionObjectd> terrain;

  // Reused query objects; their geometry is resized in place.
  fcl::Capsuled* capsule = nullptr;
  std::unique_ptr<fcl::CollisionObjectd> sphere_query;
  std::unique_ptr<fcl::CollisionObjectd> capsule_query;
  fcl::Capsuled* probe_capsule = nullptr;
  std::unique_ptr<fcl::CollisionObjectd> probe_sphere_query;
  std::unique_ptr<fcl::CollisionObjectd> probe_capsule_query;

  // The terrain's query shapes: the UAV radius plus the clearance.
  fcl::Capsuled* terrain_capsule = nullptr;
  std::unique_ptr<fcl::CollisionObjectd> terrain_sphere_query;
  std::unique_ptr<fcl::CollisionObjectd> terrain_capsule_query;

  bool collides(fcl::CollisionObjectd& query) {
    if (obstacles.empty()) return false;
    CollideData data;
    manager.collide(&query, &data, first_contact);
    return data.hit;
  }

  bool touches_terrain(fcl::CollisionObjectd& query) {
    if (!terrain) return false;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&query, terrain.get(), request, result);
    return result.isCollision();
  }

  double distance(fcl::CollisionObjectd& query) {
    double best = std::numeric_limits<double>::infinity();
    if (!obstacles.empty()) {
      fcl::DefaultDistanceData<double> data;
      // FCL's own GJK: libccd's distance for capsules against cylinders and
      // cones is off by millimetres, the built-in solver by ~1e-6 m.
      data.request.gjk_solver_type = fcl::GST_INDEP;
      manager.distance(&query, &data, fcl::DefaultDistanceFunction<double>);
      best = data.result.min_distance;
    }
    if (terrain) {
      fcl::DistanceRequestd request;
      request.gjk_solver_type = fcl::GST_INDEP;
      fcl::DistanceResultd result;
      fcl::distance(&query, terrain.get(), request, result);
      best = std::min(best, result.min_distance);
    }
    return best;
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

}  // namespace

void* make_fcl_world(const WorldSpec& world, double uav_radius) {
  auto w = std::make_unique<FclWorld>();
  std::vector<fcl::CollisionObjectd*> raw;
  for (const Obstacle& o : world.obstacles) {
    for (auto& object : make_fcl_objects(o)) {
      raw.push_back(object.get());
      w->obstacles.push_back(std::move(object));
    }
  }
  if (!raw.empty()) {
    w->manager.registerObjects(raw);
    w->manager.setup();
  }
  if (world.terrain) {
    w->terrain = std::make_unique<fcl::CollisionObjectd>(terrain_model(world.terrain));
    w->terrain->computeAABB();
    const double rt = std::max(uav_radius + world.terrain_clearance_m, kProbeRadius);
    w->terrain_sphere_query = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(rt));
    auto tc = std::make_shared<fcl::Capsuled>(rt, 1.0);
    w->terrain_capsule = tc.get();
    w->terrain_capsule_query = std::make_unique<fcl::CollisionObjectd>(tc);
  }
  // A zero UAV radius still needs a proper shape for FCL: use the probe size.
  const double r = std::max(uav_radius, kProbeRadius);
  w->sphere_query = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(r));
  auto capsule = std::make_shared<fcl::Capsuled>(r, 1.0);
  w->capsule = capsule.get();
  w->capsule_query = std::make_unique<fcl::CollisionObjectd>(capsule);
  w->probe_sphere_query = std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Sphered>(kProbeRadius));
  auto probe = std::make_shared<fcl::Capsuled>(kProbeRadius, 1.0);
  w->probe_capsule = probe.get();
  w->probe_capsule_query = std::make_unique<fcl::CollisionObjectd>(probe);
  return w.release();
}

void free_fcl_world(void* world) { delete static_cast<FclWorld*>(world); }

bool sphere_free(void* world, Vec3 p) {
  FclWorld& w = *static_cast<FclWorld*>(world);
  FclWorld::place_point(*w.sphere_query, p);
  if (w.collides(*w.sphere_query)) return false;
  if (!w.terrain) return true;
  FclWorld::place_point(*w.terrain_sphere_query, p);
  return !w.touches_terrain(*w.terrain_sphere_query);
}

bool capsule_free(void* world, Vec3 a, Vec3 b) {
  FclWorld& w = *static_cast<FclWorld*>(world);
  FclWorld::place_segment(*w.capsule_query, *w.capsule, a, b);
  if (w.collides(*w.capsule_query)) return false;
  if (!w.terrain) return true;
  FclWorld::place_segment(*w.terrain_capsule_query, *w.terrain_capsule, a, b);
  return !w.touches_terrain(*w.terrain_capsule_query);
}

double point_clearance(void* world, Vec3 p) {
  FclWorld& w = *static_cast<FclWorld*>(world);
  FclWorld::place_point(*w.probe_sphere_query, p);
  const double d = w.distance(*w.probe_sphere_query);
  return d <= 0.0 ? 0.0 : d + kProbeRadius;
}

double segment_clearance(void* world, Vec3 a, Vec3 b) {
  FclWorld& w = *static_cast<FclWorld*>(world);
  FclWorld::place_segment(*w.probe_capsule_query, *w.probe_capsule, a, b);
  const double d = w.distance(*w.probe_capsule_query);
  return d <= 0.0 ? 0.0 : d + kProbeRadius;
}

}  // namespace sarbench::backend
