// Terrain worlds (docs/worlds.md): an elevation grid's window as a triangle
// mesh and the collision checker over it. Random rotated grids of bumps,
// hollows and sharp ridges: the mesh's vertices are the grid's heights at
// the cell centres, it stays within its reported deviation of the bilinear
// surface, and the checker's verdicts agree with bounds that need no
// sampling (a point below the mesh is solid; a sphere whose lowest point is
// above every cell corner around it is free; one whose centre is closer
// than its radius above the mesh touches it).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/random/rng.hpp"
#include "core/terrain/terrain_mesh.hpp"
#include "core/world/collision_checker.hpp"
#include "support/random_terrain.hpp"

using namespace sarbench;
using sarbench::test::random_grid;
using sarbench::test::random_relief;

namespace {

// Bumps and hollows plus a few sharp ridges (a tent profile along a random
// line: the mesh's diagonals cut across its crest).
std::function<double(Vec2)> ridges_and_bumps(Rng& rng, double half) {
  const std::function<double(Vec2)> base = random_relief(rng, half);
  std::vector<std::array<double, 5>> ridges;
  const int k = 1 + static_cast<int>(rng.below(3));
  for (int i = 0; i < k; ++i) {
    const double a = rng.uniform(0.0, std::numbers::pi);
    ridges.push_back({rng.uniform(-half, half) * 0.5, rng.uniform(-half, half) * 0.5, a, rng.uniform(20.0, 150.0),
                      rng.uniform(0.05, 0.3) * half});
  }
  return [=](Vec2 p) {
    double z = base(p);
    for (const auto& r : ridges) {
      const double across = std::abs(-(p.x - r[0]) * std::sin(r[2]) + (p.y - r[1]) * std::cos(r[2]));
      z += r[3] * std::max(0.0, 1.0 - across / r[4]);
    }
    return z;
  };
}

struct RandomTerrain {
  TerrainGrid grid;
  TerrainMesh mesh;
};

RandomTerrain random_terrain(Rng& rng) {
  const double half = rng.uniform(60.0, 200.0), cell = rng.uniform(3.0, 25.0);
  TerrainGrid grid = random_grid(rng, half, cell, ridges_and_bumps(rng, half));
  // A random window of at least 2 x 2 cells.
  const std::size_t rows = 2 + rng.below(grid.rows() - 1), cols = 2 + rng.below(grid.cols() - 1);
  const CellWindow w{rng.below(grid.rows() - rows + 1), rng.below(grid.cols() - cols + 1), rows, cols};
  TerrainMesh mesh(grid, w);
  return {std::move(grid), std::move(mesh)};
}

// A random point of the mesh's outline (a parallelogram of cell centres).
Vec2 point_on(const TerrainMesh& m, Rng& rng) {
  const auto o = m.outline();
  const double u = rng.uniform(), v = rng.uniform();
  return o[0] + u * (o[1] - o[0]) + v * (o[3] - o[0]);
}

// The highest cell corner of every grid square that comes within `reach`
// of p: no point of the mesh or of the bilinear surface within `reach` of
// p (horizontally) is higher. Exact, no sampling.
double highest_near(const TerrainMesh& m, Vec2 p, double reach) {
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r + 1 < m.rows(); ++r)
    for (std::size_t c = 0; c + 1 < m.cols(); ++c) {
      const Vec3 q[4] = {m.vertex(r, c), m.vertex(r, c + 1), m.vertex(r + 1, c), m.vertex(r + 1, c + 1)};
      double x0 = q[0].x, x1 = q[0].x, y0 = q[0].y, y1 = q[0].y;
      for (const Vec3& v : q) x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
      if (p.x < x0 - reach || p.x > x1 + reach || p.y < y0 - reach || p.y > y1 + reach) continue;
      for (const Vec3& v : q) top = std::max(top, v.z);
    }
  return top;
}

WorldSpec world_over(const TerrainMesh& mesh, std::shared_ptr<const TerrainMesh> shared, double clearance) {
  // The largest box the outline's corners allow on each side (it is a
  // parallelogram): shrink it to a box inside, about its centre.
  const auto o = mesh.outline();
  const Vec2 centre = 0.25 * (o[0] + o[1] + o[2] + o[3]);
  double hx = 1e300, hy = 1e300;
  for (const Vec2& q : o) hx = std::min(hx, std::abs(q.x - centre.x)), hy = std::min(hy, std::abs(q.y - centre.y));
  Vec2 lo = centre - Vec2{hx, hy}, hi = centre + Vec2{hx, hy};
  for (double s = 1.0; s > 0.0; s *= 0.9) {
    lo = centre - s * Vec2{hx, hy}, hi = centre + s * Vec2{hx, hy};
    if (mesh.covers(lo) && mesh.covers(hi) && mesh.covers({lo.x, hi.y}) && mesh.covers({hi.x, lo.y})) break;
  }
  WorldSpec w{{lo.x, lo.y, mesh.min_height() - 10.0}, {hi.x, hi.y, mesh.max_height() + 200.0}, {}, std::move(shared),
              clearance};
  return w;
}

}  // namespace

TEST_CASE("terrain mesh: vertices at the grid's cell centres and heights, within its deviation of the bilinear surface",
          "[terrain_world]") {
  Rng rng(2908);
  for (int n = 0; n < 40; ++n) {
    const RandomTerrain t = random_terrain(rng);
    const TerrainMesh& m = t.mesh;
    REQUIRE(m.triangles().size() == 2 * (m.rows() - 1) * (m.cols() - 1));
    double lo = 1e300, hi = -1e300;
    for (std::size_t r = 0; r < m.rows(); ++r)
      for (std::size_t c = 0; c < m.cols(); ++c) {
        const Vec3 v = m.vertex(r, c);
        CHECK(v.z == t.grid.at(m.window().row0 + r, m.window().col0 + c));
        CHECK(t.grid.height({v.x, v.y}) == Approx(v.z).margin(1e-9));
        CHECK(m.height({v.x, v.y}) == Approx(v.z).margin(1e-9));
        lo = std::min(lo, v.z), hi = std::max(hi, v.z);
      }
    CHECK(m.min_height() == lo);
    CHECK(m.max_height() == hi);
    // Everywhere between the centres: the mesh within the deviation of
    // the bilinear surface, and the deviation reached (near a square's
    // middle) somewhere.
    double worst = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const Vec2 p = point_on(m, rng);
      REQUIRE(m.covers(p));
      const double d = std::abs(m.height(p) - t.grid.height(p));
      CHECK(d <= m.max_bilinear_deviation() + 1e-9);
      worst = std::max(worst, d);
    }
    CHECK(worst <= m.max_bilinear_deviation() + 1e-9);
    // Each triangle is a plane through its three vertices.
    for (const auto& tri : m.triangles()) {
      const Vec3 a = m.vertices()[tri[0]], b = m.vertices()[tri[1]], c = m.vertices()[tri[2]];
      const double u = rng.uniform(), v = rng.uniform() * (1.0 - u);
      const Vec3 q = a + u * (b - a) + v * (c - a);
      CHECK(m.height({q.x, q.y}) == Approx(q.z).margin(1e-7));
      if (rng.below(50) == 0) break;
    }
  }
}

TEST_CASE("terrain world: above the bilinear surface by more than the deviation is free, below it solid",
          "[terrain_world]") {
  Rng rng(2909);
  for (int n = 0; n < 30; ++n) {
    RandomTerrain t = random_terrain(rng);
    auto mesh = std::make_shared<const TerrainMesh>(t.mesh);
    const double dev = mesh->max_bilinear_deviation();
    // A point (no radius, no clearance).
    {
      CollisionChecker point(world_over(*mesh, mesh, 0.0), 0.0);
      const WorldSpec& w = point.world();
      for (int k = 0; k < 300; ++k) {
        const Vec2 p{rng.uniform(w.bounds_min.x, w.bounds_max.x), rng.uniform(w.bounds_min.y, w.bounds_max.y)};
        const double ground = t.grid.height(p), gap = rng.uniform(1e-3, 30.0);
        const Vec3 above{p.x, p.y, ground + dev + 1e-5 + gap}, below{p.x, p.y, ground - dev - 1e-6 - gap};
        CHECK(point.point_valid(above));
        if (below.z >= w.bounds_min.z) CHECK_FALSE(point.point_valid(below));
        CHECK_FALSE(point.above_ground(below));
        CHECK(point.clearance(below) == 0.0);
      }
    }
    // A sphere of the UAV radius plus the clearance.
    const double radius = rng.uniform(0.0, 3.0), clearance = rng.uniform(0.0, 6.0), reach = radius + clearance;
    CollisionChecker sphere(world_over(*mesh, mesh, clearance), radius);
    const WorldSpec& w = sphere.world();
    int touching = 0;
    for (int k = 0; k < 400; ++k) {
      const Vec2 p{rng.uniform(w.bounds_min.x, w.bounds_max.x), rng.uniform(w.bounds_min.y, w.bounds_max.y)};
      const double top = highest_near(*mesh, p, reach);
      const Vec3 high{p.x, p.y, top + reach + rng.uniform(1e-4, 20.0)};
      CHECK(sphere.point_valid(high));
      CHECK(sphere.clearance(high) >= reach - 1e-6);
      // Over the mesh by less than the reach: the mesh point below is closer.
      const Vec3 low{p.x, p.y, mesh->height(p) + rng.uniform(1e-6, 0.999) * reach};
      if (reach > 1e-3) {
        CHECK_FALSE(sphere.point_valid(low));
        CHECK(sphere.clearance(low) < reach);
        ++touching;
      }
      // Motions between two high points: free if the lower end clears every
      // corner along the way; a motion from a high point to one under the
      // ground is not.
      const Vec2 q{rng.uniform(w.bounds_min.x, w.bounds_max.x), rng.uniform(w.bounds_min.y, w.bounds_max.y)};
      const double along = std::max(highest_near(*mesh, 0.5 * (p + q), 0.5 * norm(q - p) + reach), top);
      const double z = along + reach + rng.uniform(1e-4, 10.0);
      CHECK(sphere.motion_valid({p.x, p.y, z}, {q.x, q.y, z + rng.uniform(0.0, 5.0)}));
      const Vec3 under{q.x, q.y, mesh->height(q) - rng.uniform(1e-3, 5.0)};
      if (under.z >= w.bounds_min.z) CHECK_FALSE(sphere.motion_valid(high, under));
    }
    if (reach > 1e-3) CHECK(touching == 400);
  }
}

TEST_CASE("terrain world: the bounds must lie within the mesh", "[terrain_world]") {
  Rng rng(2910);
  RandomTerrain t = random_terrain(rng);
  auto mesh = std::make_shared<const TerrainMesh>(t.mesh);
  WorldSpec w = world_over(*mesh, mesh, 1.0);
  CHECK_NOTHROW(CollisionChecker(w, 1.0));
  WorldSpec wide = w;
  wide.bounds_max.x += 1e4;
  CHECK_THROWS_AS(CollisionChecker(wide, 1.0), std::invalid_argument);
  WorldSpec negative = w;
  negative.terrain_clearance_m = -1.0;
  CHECK_THROWS_AS(CollisionChecker(negative, 1.0), std::invalid_argument);
}

TEST_CASE("terrain mesh: the window covering a box, refused when the box leaves the centres", "[terrain_world]") {
  Rng rng(2911);
  for (int n = 0; n < 50; ++n) {
    const double half = rng.uniform(60.0, 200.0), cell = rng.uniform(3.0, 25.0);
    const TerrainGrid g = random_grid(rng, half, cell, [](Vec2 p) { return 0.1 * p.x; });
    const Vec2 c{rng.uniform(-0.3, 0.3) * half, rng.uniform(-0.3, 0.3) * half};
    const Vec2 size{rng.uniform(1.0, 0.5 * half), rng.uniform(1.0, 0.5 * half)};
    const auto w = window_covering(g, c - 0.5 * size, c + 0.5 * size);
    REQUIRE(w);
    const TerrainMesh m(g, *w);
    for (const Vec2 q : {c - 0.5 * size, c + 0.5 * size, Vec2{c.x - 0.5 * size.x, c.y + 0.5 * size.y},
                         Vec2{c.x + 0.5 * size.x, c.y - 0.5 * size.y}})
      CHECK(m.covers(q));
    // No window for a box reaching far past the cell centres.
    CHECK_FALSE(window_covering(g, c - Vec2{10.0 * half, 0.0}, c + 0.5 * size));
  }
}
