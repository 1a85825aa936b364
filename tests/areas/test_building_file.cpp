// A reach world's "buildings" from a GeoJSON file: footprints land in the
// scenario's local frame where they were drawn, heights come from the named
// property (scaled, or the default), a MultiPolygon gives one prism per
// polygon, and the bounds are the footprints plus the margin unless given.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/geo/local_frame.hpp"
#include "experiments/kinds/reach_kind.hpp"
#include "experiments/scenario/input_error.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sweep/trial_space.hpp"

using namespace sarbench;

namespace {

const GeoPoint kOrigin{47.3769, 8.5417, 0.0};

// A GeoJSON polygon of local rings, through the frame's inverse.
std::string polygon(const std::vector<Ring>& rings) {
  const LocalFrame frame(kOrigin);
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (std::size_t r = 0; r < rings.size(); ++r) {
    s << (r ? ", [" : "[");
    for (std::size_t i = 0; i <= rings[r].size(); ++i) {
      const Vec2 p = rings[r][i % rings[r].size()];
      const GeoPoint g = frame.to_geodetic({p.x, p.y, 0.0});
      s << (i ? ", " : "") << "[" << g.lon_deg << ", " << g.lat_deg << "]";
    }
    s << "]";
  }
  s << "]";
  return s.str();
}

const Ring kL = {{-40, -40}, {-20, -40}, {-20, -32}, {-32, -32}, {-32, -20}, {-40, -20}};
const Ring kCourt = {{0, 0}, {30, 0}, {30, 30}, {0, 30}};
const Ring kYard = {{10, 10}, {10, 20}, {20, 20}, {20, 10}};
const Ring kShed = {{50, -10}, {56, -10}, {56, -4}, {50, -4}};

std::string write_file() {
  const auto path = std::filesystem::temp_directory_path() / "sarbench_test_buildings.geojson";
  std::ofstream out(path);
  out << R"({"type": "FeatureCollection", "features": [)"
      << R"({"type": "Feature", "properties": {"name": "L", "levels": 4}, "geometry": {"type": "Polygon", "coordinates": )"
      << polygon({kL}) << "}},\n"
      << R"({"type": "Feature", "properties": {"name": "court", "levels": "2.5 m"}, "geometry": {"type": "Polygon", "coordinates": )"
      << polygon({kCourt, kYard}) << "}},\n"
      << R"({"type": "Feature", "properties": {"name": "sheds"}, "geometry": {"type": "MultiPolygon", "coordinates": [)"
      << polygon({kShed}) << ", " << polygon({{{60, -10}, {64, -10}, {64, -6}, {60, -6}}}) << "]}},\n"
      << R"({"type": "Feature", "properties": {"name": "tree"}, "geometry": {"type": "Point", "coordinates": [8.5417, 47.3769]}}]})";
  return path.string();
}

std::string scenario(const std::string& file, const std::string& extra_world) {
  return R"({"format_version": 1, "name": "t", "origin": {"lat_deg": 47.3769, "lon_deg": 8.5417},
    "experiments": [{"kind": "reach", "world": {"buildings": {"file": ")" +
         file + R"(", "height_property": "levels", "height_scale": 3, "default_height_m": 5, "margin_m": 10})" + extra_world +
         R"(}, "start": [-45, -45, 3], "goal": [40, 40, 3], "goal_tolerance_m": 3, "planners": ["rrt"]}]})";
}

WorldSpec world_of(const std::string& text) {
  const Scenario s = parse_scenario(text, "t.json");
  const Trial t = TrialSpace(s).trial(0);
  return static_cast<const ReachRecipe&>(*t.recipe).world;
}

void check_ring(const Ring& got, const Ring& want) {
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    CHECK(got[i].x == Approx(want[i].x).margin(1e-6));
    CHECK(got[i].y == Approx(want[i].y).margin(1e-6));
  }
}

}  // namespace

TEST_CASE("buildings: footprints in the local frame, heights, bounds from the footprints", "[buildings][areas]") {
  const std::string file = write_file();
  const WorldSpec w = world_of(scenario(file, ""));
  REQUIRE(w.obstacles.size() == 4);  // L, court, two sheds; the tree is skipped
  for (const Obstacle& o : w.obstacles) {
    CHECK(o.kind == ObstacleKind::prism);
    CHECK(o.position.z == 0.0);
  }
  check_ring(w.obstacles[0].rings.at(0), kL);
  CHECK(w.obstacles[0].height == Approx(12.0));  // 4 levels at 3 m
  REQUIRE(w.obstacles[1].rings.size() == 2);
  check_ring(w.obstacles[1].rings[0], kCourt);
  check_ring(w.obstacles[1].rings[1], kYard);
  CHECK(w.obstacles[1].height == Approx(7.5));  // "2.5 m" at 3 m a unit
  check_ring(w.obstacles[2].rings.at(0), kShed);
  CHECK(w.obstacles[2].height == 5.0);  // the default
  CHECK(w.obstacles[3].height == 5.0);
  CHECK(w.bounds_min.x == Approx(-50.0).margin(1e-6));
  CHECK(w.bounds_min.y == Approx(-50.0).margin(1e-6));
  CHECK(w.bounds_min.z == 0.0);
  CHECK(w.bounds_max.x == Approx(74.0).margin(1e-6));
  CHECK(w.bounds_max.y == Approx(40.0).margin(1e-6));
  CHECK(w.bounds_max.z == Approx(22.0));  // tallest roof 12 m plus the margin

  // Given bounds win; explicit obstacles join the buildings.
  const WorldSpec given = world_of(scenario(
      file, R"(, "bounds": {"min": [-60, -60, 0], "max": [80, 80, 50]}, "obstacles": [{"kind": "sphere", "centre": [70, 70, 20], "radius": 3}])"));
  CHECK(given.bounds_min.x == -60.0);
  CHECK(given.bounds_max.z == 50.0);
  REQUIRE(given.obstacles.size() == 5);
  CHECK(given.obstacles[4].kind == ObstacleKind::sphere);
}

TEST_CASE("buildings: a start in the L's notch is free, one in the L is not", "[buildings][areas]") {
  const std::string file = write_file();
  auto with_start = [&](const std::string& start) {
    std::string text = scenario(file, "");
    text.replace(text.find("[-45, -45, 3]"), 13, start);
    return text;
  };
  CHECK_NOTHROW(parse_scenario(with_start("[-26, -26, 3]"), "t.json"));
  CHECK_NOTHROW(parse_scenario(with_start("[15, 15, 3]"), "t.json"));  // the courtyard
  CHECK_THROWS_AS(parse_scenario(with_start("[-36, -26, 3]"), "t.json"), InputError);
  CHECK_THROWS_AS(parse_scenario(with_start("[5, 15, 3]"), "t.json"), InputError);
}
