// Our Dubins paths against OMPL's DubinsStateSpace (the exact shortest
// Dubins path): on random pose pairs and on every turn of the shipped
// patterns as the plane flies them. Only this test sees OMPL.
#include <catch2/catch.hpp>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>

#include "core/flight/fixed_wing_flight.hpp"
#include "core/kinematics/dubins.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"
#include "fixed_wing/support.hpp"

using namespace sarbench;

namespace {

// OMPL's shortest Dubins distance between two poses at `radius` (one
// state space per radius: making one costs more than the distance).
double ompl_distance(const Pose2& a, const Pose2& b, double radius) {
  static std::map<double, std::shared_ptr<ompl::base::DubinsStateSpace>> spaces;
  auto& space = spaces[radius];
  if (!space) space = std::make_shared<ompl::base::DubinsStateSpace>(radius);
  ompl::base::ScopedState<ompl::base::SE2StateSpace> s1(space), s2(space);
  s1->setXY(a.p.x, a.p.y);
  s1->setYaw(a.heading);
  s2->setXY(b.p.x, b.p.y);
  s2->setYaw(b.heading);
  return space->distance(s1.get(), s2.get());
}

double angle_gap(double a, double b) { return std::fabs(std::remainder(a - b, 2.0 * std::numbers::pi)); }

}  // namespace

TEST_CASE("Dubins lengths equal OMPL's on 10^4 random pose pairs, and the paths end at the goal", "[fixed_wing]") {
  std::mt19937_64 rng(30);
  std::uniform_real_distribution<double> pos(-300.0, 300.0), yaw(-std::numbers::pi, std::numbers::pi),
      near(-3.0, 3.0);
  // 64 radii from 1 to 120 m, drawn per pair.
  std::vector<double> radii;
  for (int k = 0; k < 64; ++k) radii.push_back(1.0 + 119.0 * std::pow(k / 63.0, 2.0) + 0.013 * k);
  std::uniform_int_distribution<std::size_t> pick(0, radii.size() - 1);
  int checked = 0;
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const double r = radii[pick(rng)];
    const Pose2 a{{pos(rng), pos(rng)}, yaw(rng)};
    // A quarter of the pairs lie within a few radii (the CCC words' range).
    const Pose2 b = i % 4 == 0 ? Pose2{{a.p.x + near(rng) * r, a.p.y + near(rng) * r}, yaw(rng)}
                               : Pose2{{pos(rng), pos(rng)}, yaw(rng)};
    const DubinsPath path = shortest_dubins(a, b, r);
    const double ours = path.total(), theirs = ompl_distance(a, b, r);
    worst = std::max(worst, std::fabs(ours - theirs));
    INFO("pair " << i << " r " << r << " ours " << ours << " OMPL " << theirs);
    REQUIRE(std::fabs(ours - theirs) <= 1e-6);
    // Independently of OMPL: the path flown from a reaches b at b's heading.
    const Pose2 end = dubins_pose_at(a, path, ours);
    REQUIRE(norm(end.p - b.p) <= 1e-6);
    REQUIRE(angle_gap(end.heading, b.heading) <= 1e-6);
    ++checked;
  }
  CHECK(checked == 10000);
  WARN("largest difference from OMPL over 10^4 pairs: " << worst << " m");
}

TEST_CASE("every turn of the shipped patterns, as the plane flies them, is OMPL's shortest", "[fixed_wing]") {
  const VehicleProfile p = test::plane();
  struct Case {
    double length, breadth, sweep, altitude, speed;
    Vec2 home;
  };
  // The shipped scenarios' rectangles: thesis_coverage.json and
  // iamsar_patterns.json (300 x 100 from corner A, 400 x 400 from its
  // centre, sweeps 10 and 20 m) at their 10 m/s and at the trim 15 m/s,
  // fixed_wing.json's 1200 x 600 at 30 m, and a 2 km square (4 km^2).
  const Case cases[] = {{300, 100, 10, 25, 10, {0, 0}},     {300, 100, 10, 25, 15, {0, 0}},
                        {300, 100, 20, 25, 10, {0, 0}},     {400, 400, 10, 25, 10, {200, 200}},
                        {400, 400, 20, 25, 15, {200, 200}}, {1200, 600, 30, 60, 15, {0, 0}},
                        {2000, 2000, 40, 80, 15, {0, 0}}};
  int turns = 0;
  for (const Case& c : cases)
    for (const std::string& name : pattern_names()) {
      const PatternEntry* entry = find_pattern(name);
      if (entry->needs_prior || !entry->plugin.empty()) continue;
      const SearchArea area = SearchArea::plain(Region::rectangle({c.length, c.breadth}));
      // The sector search with one pass and two (iamsar_patterns.json).
      for (double sectors : name == "sector_search" ? std::vector<double>{3, 6} : std::vector<double>{0}) {
        const ParamValues given = sectors > 0 ? ParamValues{{"sectors", sectors}} : ParamValues{};
        const TrackedPlan plan = test::tracked(name, area, c.sweep, c.altitude, c.home, given);
        const FixedWingPlan flown = fixed_wing_plan(c.home, plan.waypoints, plan.search, p, c.speed);
        const double r = turn_radius_m(p, flown_speed(p, c.speed));
        REQUIRE(!flown.legs.empty());
        for (const FlownLeg& leg : flown.legs) {
          INFO(name << " over " << c.length << " x " << c.breadth << " m, sweep " << c.sweep << ", " << c.speed << " m/s");
          REQUIRE(leg.path.radius == r);
          REQUIRE(std::fabs(leg.path.total() - ompl_distance(leg.from, leg.to, r)) <= 1e-6);
          ++turns;
        }
      }
    }
  CHECK(turns > 1000);
}
