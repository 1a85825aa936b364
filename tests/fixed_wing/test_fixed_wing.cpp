// The fixed-wing model: the profile, the drag-polar power, turns as flown,
// skip ordering, the climb-out and approach, and the multirotor untouched.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "core/coverage/swept_coverage.hpp"
#include "core/energy/fixed_wing_power.hpp"
#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/flight.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/kinematics/dubins.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"
#include "fixed_wing/support.hpp"

using namespace sarbench;

TEST_CASE("the plane profile: values, airspeed clamp and turn radius", "[fixed_wing]") {
  const VehicleProfile p = test::plane();
  CHECK(p.type == VehicleType::fixed_wing);
  CHECK(find_profile("px4_iris_sitl")->type == VehicleType::multirotor);
  CHECK(flown_speed(p, 5.0) == p.airspeed_min_m_s);
  CHECK(flown_speed(p, 30.0) == p.airspeed_max_m_s);
  CHECK(flown_speed(p, 14.0) == 14.0);
  // r = v^2 / (g tan(bank)): 15 m/s at 50 degrees.
  CHECK(turn_radius_m(p, 15.0) == Approx(225.0 / (9.80665 * std::tan(50.0 * std::numbers::pi / 180.0))));
  for (const ProfileParameter& param : profile_parameters()) {
    INFO(param.name);
    CHECK(!parameter_source(param, VehicleType::fixed_wing).empty());
    if (parameter_applies(param, VehicleType::fixed_wing)) CHECK(profile_parameter_problem(param, p.*(param.field)).empty());
  }
  const ProfileParameter* bank = find_profile_parameter("max_bank_deg");
  REQUIRE(bank);
  CHECK(profile_parameter_problem(*bank, 0.0) != "");
  CHECK(profile_parameter_problem(*bank, 60.0) == "");
  CHECK(profile_parameter_problem(*bank, 61.0) != "");
}

TEST_CASE("the drag polar: parasitic plus induced, the load factor, climb and no regeneration", "[fixed_wing]") {
  const VehicleProfile p = test::plane();
  const FixedWingPower m(p);
  const double rho = p.air_density_kg_m3, S = p.wing_area_m2, W = p.mass_kg * 9.80665;
  const double AR = p.wing_span_m * p.wing_span_m / S;
  for (double v : {10.0, 12.5, 15.0, 20.0}) {
    const double parasitic = 0.5 * rho * v * v * v * S * p.cd0;
    const double induced = 2.0 * W * W / (rho * v * S * std::numbers::pi * p.oswald_efficiency * AR);
    CHECK(m.level_w(v) == Approx((parasitic + induced) / p.propulsion_efficiency).epsilon(1e-12));
    const double phi = 40.0 * std::numbers::pi / 180.0;
    CHECK(m.power_w(v, 0.0, std::tan(phi)) ==
          Approx((parasitic + induced / (std::cos(phi) * std::cos(phi))) / p.propulsion_efficiency).epsilon(1e-12));
    CHECK(m.power_w(v, 2.0) == Approx(m.level_w(v) + W * 2.0 / p.propulsion_efficiency).epsilon(1e-12));
  }
  CHECK(m.power_w(15.0, -20.0) == 0.0);
}

TEST_CASE("turns as flown: headings along the leg leaving each waypoint, tracks flown to their end", "[fixed_wing]") {
  // A square's corners: each waypoint reached already on the next leg.
  const std::vector<Vec3> square = {{0, 0, 50}, {500, 0, 50}, {500, 500, 50}, {0, 500, 50}};
  const std::vector<Pose2> poses = waypoint_poses(square, {});
  CHECK(poses[0].heading == Approx(0.0).margin(1e-12));
  CHECK(poses[1].heading == Approx(std::numbers::pi / 2));
  CHECK(std::fabs(std::remainder(poses[2].heading - std::numbers::pi, 2 * std::numbers::pi)) < 1e-12);
  CHECK(std::fabs(std::remainder(poses[3].heading - std::numbers::pi, 2 * std::numbers::pi)) < 1e-12);
  // A track's end keeps the track's heading; the connection is one U-turn.
  const std::vector<Vec3> lanes = {{0, 0, 50}, {400, 0, 50}, {400, 100, 50}, {0, 100, 50}};
  const std::vector<bool> search = {true, false, true};
  const std::vector<Pose2> lp = waypoint_poses(lanes, search);
  CHECK(lp[1].heading == Approx(0.0).margin(1e-12));
  CHECK(std::fabs(std::remainder(lp[2].heading - std::numbers::pi, 2 * std::numbers::pi)) < 1e-12);
  const double r = 30.0;
  const FixedWingPath f = fly_turns(lanes, search, r);
  REQUIRE(f.legs.size() == 3);
  // 100 m apart at r = 30: the U-turn is pi r + d - 2 r (FACTS 7.4: 134.2 m).
  CHECK(f.legs[1].path.total() == Approx(std::numbers::pi * 30.0 + 100.0 - 60.0));
  CHECK(f.legs[0].path.total() == Approx(400.0));
  // The sampled path: arcs within 1e-4 of their length (chords of at most
  // min(2 m, r/8)), every point on the way, the search marks following.
  CHECK(path_length(f.points) == Approx(400.0 + 400.0 + std::numbers::pi * 30.0 + 40.0).epsilon(1e-4));
  CHECK(f.search.size() == f.points.size() - 1);
  for (std::size_t i = 1; i < f.points.size(); ++i) CHECK(distance(f.points[i - 1], f.points[i]) <= 400.0 + 1e-9);
  CHECK(test::tightest_turn(f.points) >= r * (1.0 - 1e-6));
}

TEST_CASE("skip ordering: tracks closer than 2r, no turn tighter than r, never slower than the plain order",
          "[fixed_wing]") {
  const VehicleProfile p = test::plane();
  std::mt19937_64 rng(2030);
  std::uniform_real_distribution<double> side(200.0, 2500.0), speed(10.0, 20.0), fraction(0.15, 0.95);
  int reordered = 0, cases = 0;
  for (int i = 0; i < 60; ++i) {
    const double v = speed(rng);
    const double r = turn_radius_m(p, v);
    const double length = side(rng), breadth = std::max(8.0 * r, side(rng) / 2);
    const double sweep = fraction(rng) * 2.0 * r;  // below 2r
    const SearchArea area = SearchArea::plain(Region::rectangle({length, breadth}));
    const Vec2 home{0.0, 0.0};
    for (const std::string name : {"parallel_line", "creeping_line"}) {
      const TrackedPlan plan = test::tracked(name, area, sweep, 60.0, home);
      const FixedWingPlan skip = fixed_wing_plan(home, plan.waypoints, plan.search, p, v);
      const FixedWingPlan plain = fixed_wing_plan(home, plan.waypoints, plan.search, p, v, false);
      INFO(name << " " << length << " x " << breadth << " sweep " << sweep << " r " << r << " skip " << skip.skip);
      // The independent curvature check on the saved path (the climb-out from the takeoff point first).
      std::vector<Vec3> saved = {{home.x, home.y, 60.0}};
      saved.insert(saved.end(), skip.waypoints.begin(), skip.waypoints.end());
      CHECK(test::tightest_turn(saved) >= r * (1.0 - 1e-6));
      const FlightFigures a = fly_fixed_wing(home, skip.waypoints, home, p, v);
      const FlightFigures b = fly_fixed_wing(home, plain.waypoints, home, p, v);
      CHECK(a.timing.mission_time_s <= b.timing.mission_time_s * (1.0 + 1e-9));
      // It still searches the whole rectangle.
      CHECK(coverage_figures(area, skip.waypoints, sweep).coverage_ratio >= 0.999);
      if (skip.skip > 1) ++reordered;
      ++cases;
    }
  }
  CHECK(cases == 120);
  WARN(reordered << " of " << cases << " flown in a skip order");
  CHECK(reordered > 30);  // skipping pays off for many of them
}

TEST_CASE("the plane's climb-out and approach are timed and powered as documented", "[fixed_wing]") {
  const VehicleProfile p = test::plane();
  const double v = 15.0, alt = 60.0;
  const std::vector<Vec3> pattern = {{1000, 0, alt}, {2000, 0, alt}};
  const FixedWingPlan plan = fixed_wing_plan({0, 0}, pattern, {}, p, v);
  const FlightFigures f = fly_fixed_wing({0, 0}, plan.waypoints, {0, 0}, p, v);
  const FixedWingPower m(p);
  const double climb = std::min(p.fw_climb_rate_m_s, 0.5 * v);
  CHECK(f.timing.takeoff_s == Approx(alt / climb));
  CHECK(f.takeoff_j == Approx(m.power_w(v, climb) * alt / climb));
  // The climb-out ends on the line to the first waypoint, at altitude.
  CHECK(plan.waypoints.front().x == Approx(std::sqrt(v * v - climb * climb) * alt / climb));
  CHECK(plan.waypoints.front().y == Approx(0.0).margin(1e-9));
  // Straight on: the pattern is flown at the airspeed.
  CHECK(f.timing.pattern_s == Approx((2000.0 - plan.waypoints.front().x) / v));
  CHECK(f.pattern_j == Approx(m.level_w(v) * f.timing.pattern_s));
  // The approach glides at FW_LND_ANG unless that sinks faster than allowed.
  const double slope = std::min(8.0 * std::numbers::pi / 180.0, std::asin(p.fw_sink_rate_max_m_s / v));
  const double glide_s = alt / (v * std::sin(slope));
  const double r = turn_radius_m(p, v);
  const Pose2 entry{{alt / std::tan(slope), 0.0}, std::numbers::pi};
  const DubinsPath back = shortest_dubins({{2000, 0}, 0.0}, entry, r);
  CHECK(f.timing.rtl_cruise_s == Approx(back.total() / v));
  CHECK(f.timing.rtl_descent_s == Approx(glide_s + p.landing_time_s));
  CHECK(f.timing.flight_time_s == Approx(f.timing.mission_time_s + f.timing.rtl_time_s));
  CHECK(f.rtl_j > m.power_w(v, -v * std::sin(slope)) * glide_s);  // the return's arcs and straights cost more
}

TEST_CASE("a fixed-wing Flight: fly, cut and search path agree", "[fixed_wing]") {
  const VehicleProfile p = test::plane();
  const SearchArea area = SearchArea::plain(Region::rectangle({1500, 600}));
  const TrackedPlan plan = test::tracked("parallel_line", area, 25.0, 60.0, {0, 0});
  const FixedWingPlan flown = fixed_wing_plan({0, 0}, plan.waypoints, plan.search, p, 15.0);
  const FlightConditions c{15.0, &p, &area.keep_out};
  const Flight f = fly({0, 0}, flown.waypoints, {0, 0}, c);
  CHECK(f.legs.outbound.empty());
  CHECK(f.timing.flight_time_s == fly_fixed_wing({0, 0}, flown.waypoints, {0, 0}, p, 15.0).timing.flight_time_s);
  const TimedPath t = search_path(f, c);
  CHECK(t.end_time() == Approx(f.timing.mission_time_s).epsilon(1e-12));
  const Flight half = cut_to_mission_time(f, 0.5 * f.timing.mission_time_s, c);
  CHECK(half.timing.mission_time_s == Approx(0.5 * f.timing.mission_time_s).epsilon(1e-4));
  const Flight shorter = cut_to_length(f, 5000.0, c);
  CHECK(path_length(shorter.outbound_and_pattern()) == Approx(5000.0).epsilon(1e-9));
}
