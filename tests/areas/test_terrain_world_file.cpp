// A reach world's "terrain" from an elevation raster (the Davos ridge
// window, LV03): the bounds are the window from the lowest ground of the
// mesh to the highest plus the margin, the mesh covers the window grown by
// the largest UAV radius plus the clearance, its vertices are the coverage
// terrain's heights at the cell centres, a window in degrees is the local
// box round its corners, and given bounds win.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/geo/local_frame.hpp"
#include "experiments/kinds/reach_kind.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sweep/trial_space.hpp"

using namespace sarbench;

namespace {

const std::string kFile = SARBENCH_SOURCE_DIR "/tests/data/terrain/davos_ridge_reach.json";

nlohmann::json ridge() {
  std::ifstream in(kFile);
  return nlohmann::json::parse(in);
}

WorldSpec world_of(const nlohmann::json& j) {
  const Scenario s = parse_scenario(j.dump(), kFile);
  const Trial t = TrialSpace(s).trial(0);
  return static_cast<const ReachRecipe&>(*t.recipe).world;
}

}  // namespace

TEST_CASE("terrain world file: bounds from the window and the ground, the mesh round them", "[terrain_world]") {
  nlohmann::json j = ridge();
  j["experiments"][0]["uav_radius_m"] = nlohmann::json::array({1, 3});
  const WorldSpec w = world_of(j);
  REQUIRE(w.terrain);
  const TerrainMesh& m = *w.terrain;
  CHECK(w.terrain_clearance_m == 5.0);
  CHECK(w.bounds_min.x == -200.0);
  CHECK(w.bounds_min.y == -280.0);
  CHECK(w.bounds_max.x == 200.0);
  CHECK(w.bounds_max.y == 280.0);
  CHECK(w.bounds_min.z == m.min_height());
  CHECK(w.bounds_max.z == m.max_height() + 60.0);
  // Grown by the largest radius (3) plus the clearance (5).
  for (const Vec2 q : {Vec2{-208, -288}, Vec2{208, -288}, Vec2{208, 288}, Vec2{-208, 288}}) CHECK(m.covers(q));
  CHECK_FALSE(m.covers({-230, 0}));
  CHECK(m.min_height() > 2160.0);
  CHECK(m.max_height() < 2590.0);
}

TEST_CASE("terrain world file: a window in degrees is the local box round its corners; bounds win",
          "[terrain_world]") {
  nlohmann::json j = ridge();
  const GeoPoint sw{46.8127, 9.8104, 0.0}, ne{46.8176, 9.8157, 0.0};
  j["experiments"][0]["world"]["terrain"]["window"] = {{"min", {{"lat_deg", sw.lat_deg}, {"lon_deg", sw.lon_deg}}},
                                                         {"max", {{"lat_deg", ne.lat_deg}, {"lon_deg", ne.lon_deg}}}};
  const WorldSpec w = world_of(j);
  const LocalFrame frame({46.81515, 9.81303, 0.0});
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const GeoPoint g : {sw, GeoPoint{sw.lat_deg, ne.lon_deg, 0.0}, ne, GeoPoint{ne.lat_deg, sw.lon_deg, 0.0}}) {
    const Vec3 v = frame.to_local(g);
    x0 = std::min(x0, v.x), x1 = std::max(x1, v.x), y0 = std::min(y0, v.y), y1 = std::max(y1, v.y);
  }
  CHECK(w.bounds_min.x == Approx(x0).margin(1e-9));
  CHECK(w.bounds_max.x == Approx(x1).margin(1e-9));
  CHECK(w.bounds_min.y == Approx(y0).margin(1e-9));
  CHECK(w.bounds_max.y == Approx(y1).margin(1e-9));

  nlohmann::json b = ridge();
  b["experiments"][0]["world"]["bounds"] = {{"min", {-100, -250, 2200}}, {"max", {100, 250, 2700}}};
  const WorldSpec given = world_of(b);
  CHECK(given.bounds_min.x == -100.0);
  CHECK(given.bounds_max.z == 2700.0);
}

TEST_CASE("terrain world file: without a window, the largest box centred in the turned model", "[terrain_world]") {
  nlohmann::json j = ridge();
  j["experiments"][0]["world"]["terrain"].erase("window");
  const WorldSpec w = world_of(j);
  const TerrainMesh& m = *w.terrain;
  CHECK(m.rows() == 70);
  CHECK(m.cols() == 56);
  const Vec3 lo = w.bounds_min, hi = w.bounds_max;
  for (const Vec2 q : {Vec2{lo.x, lo.y}, Vec2{hi.x, lo.y}, Vec2{hi.x, hi.y}, Vec2{lo.x, hi.y}}) CHECK(m.covers(q));
  // Largest: 1 % wider on every side leaves the mesh somewhere.
  const Vec2 c{0.5 * (lo.x + hi.x), 0.5 * (lo.y + hi.y)}, h{0.505 * (hi.x - lo.x), 0.505 * (hi.y - lo.y)};
  bool leaves = false;
  for (const Vec2 q : {c - h, Vec2{c.x + h.x, c.y - h.y}, c + h, Vec2{c.x - h.x, c.y + h.y}}) leaves |= !m.covers(q);
  CHECK(leaves);
  // 550 m x 690 m between the outer cell centres, turned about 1.7 degrees.
  CHECK(hi.x - lo.x > 500.0);
  CHECK(hi.y - lo.y > 630.0);
}
