// The speed profile and mission timing against closed forms and monotonicity.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "core/kinematics/mission_timing.hpp"
#include "core/kinematics/speed_profile.hpp"

using namespace sarbench;

namespace {
PathLimits trapezoid(double v, double a) {
  PathLimits l;
  l.speed_xy = v;
  l.accel_xy = a;
  l.jerk = 0.0;
  return l;
}
std::vector<Vec3> corner(double theta_rad, double leg = 100.0) {
  return {{0, 0, 10}, {leg, 0, 10}, {leg + leg * std::cos(theta_rad), leg * std::sin(theta_rad), 10}};
}
}  // namespace

TEST_CASE("a long straight segment takes d/v + v/a under a trapezoidal profile", "[kinematics]") {
  for (double d : {100.0, 1000.0, 5432.1}) {
    const std::vector<Vec3> p = {{0, 0, 0}, {d, 0, 0}};
    CHECK(traverse_time(p, trapezoid(10, 3)) == Approx(d / 10 + 10.0 / 3));
  }
}

TEST_CASE("jerk adds a/j to each rest-to-rest straight", "[kinematics]") {
  PathLimits l = trapezoid(10, 3);
  l.jerk = 4;
  const std::vector<Vec3> p = {{0, 0, 0}, {1000, 0, 0}};
  CHECK(traverse_time(p, l) == Approx(1000.0 / 10 + 10.0 / 3 + 3.0 / 4));
}

TEST_CASE("a segment too short to reach cruise speed", "[kinematics]") {
  const double d = 10, a = 3;  // needs v^2/a = 33 m to reach 10 m/s
  const std::vector<Vec3> p = {{0, 0, 0}, {d, 0, 0}};
  CHECK(traverse_time(p, trapezoid(10, a)) == Approx(2 * std::sqrt(d / a)));
  PathLimits l = trapezoid(10, a);
  l.jerk = 4;
  const double t = traverse_time(p, l);
  CHECK(t > 2 * std::sqrt(d / a));  // the jerk limit only slows it down
  CHECK(t < 10.0);
}

TEST_CASE("reachable speed inverts the speed-change distance", "[kinematics]") {
  for (double jerk : {0.0, 4.0, 0.5})
    for (double v0 : {0.0, 1.0, 4.0})
      for (double d : {0.01, 0.5, 3.0, 20.0}) {
        const double v = reachable_speed(v0, d, 1e9, 3.0, jerk);
        CHECK(speed_change_distance(v0, v, 3.0, jerk) == Approx(d).epsilon(1e-9));
      }
}

TEST_CASE("a sharper corner never makes a path faster", "[kinematics]") {
  for (CornerModel m : {CornerModel::projection, CornerModel::acceptance_radius, CornerModel::stop}) {
    PathLimits l = path_limits(*find_profile("px4_iris_sitl"), 10);
    l.corner_model = m;
    double previous = 0;
    for (int deg = 0; deg <= 180; deg += 5) {
      const double t = traverse_time(corner(deg * std::numbers::pi / 180), l);
      INFO("model " << corner_model_name(m) << ", turn " << deg << " deg");
      CHECK(t >= previous - 1e-9);
      previous = t;
    }
  }
}

TEST_CASE("adding distance never makes a path faster", "[kinematics]") {
  const PathLimits l = path_limits(*find_profile("px4_iris_sitl"), 10);
  double previous = 0;
  for (double leg = 0.5; leg < 300; leg *= 1.3) {
    const double t = traverse_time(corner(std::numbers::pi / 3, leg), l);
    CHECK(t > previous);
    previous = t;
  }
}

TEST_CASE("empty, single-waypoint and repeated-point paths", "[kinematics]") {
  const PathLimits l = path_limits(*find_profile("px4_iris_sitl"), 10);
  CHECK(traverse_time(std::vector<Vec3>{}, l) == 0.0);
  CHECK(traverse_time(std::vector<Vec3>{{1, 2, 3}}, l) == 0.0);
  CHECK(traverse_time(std::vector<Vec3>{{1, 2, 3}, {1, 2, 3}}, l) == 0.0);
  const std::vector<Vec3> p = {{0, 0, 0}, {50, 0, 0}};
  const std::vector<Vec3> q = {{0, 0, 0}, {0, 0, 0}, {50, 0, 0}, {50, 0, 0}};
  CHECK(traverse_time(q, l) == Approx(traverse_time(p, l)));
  const VehicleProfile prof = *find_profile("px4_iris_sitl");
  const MissionTiming none = time_mission({0, 0}, {}, 10, prof);
  CHECK(none.flight_time_s == 0.0);
  const MissionTiming one = time_mission({0, 0}, {{0, 0, 25}}, 10, prof);
  CHECK(one.pattern_s == 0.0);
  CHECK(one.takeoff_s > 25 / prof.takeoff_speed_m_s);
  CHECK(one.rtl_time_s > 0.0);
}

TEST_CASE("vertical segments obey climb and descent limits", "[kinematics]") {
  PathLimits l = trapezoid(10, 3);
  l.climb_speed = 2;
  l.descent_speed = 1;
  l.accel_up = 4;
  l.accel_down = 4;
  const std::vector<Vec3> up = {{0, 0, 0}, {0, 0, 100}};
  const std::vector<Vec3> down = {{0, 0, 100}, {0, 0, 0}};
  CHECK(traverse_time(up, l) == Approx(100.0 / 2 + 2.0 / 4));
  CHECK(traverse_time(down, l) == Approx(100.0 / 1 + 1.0 / 4));
  // A 45-degree climb is limited by the vertical speed: 2 m/s up = 2.83 m/s along.
  const std::vector<Vec3> slope = {{0, 0, 0}, {1000, 0, 1000}};
  CHECK(traverse_time(slope, l) > std::hypot(1000, 1000) / (2 * std::sqrt(2.0)));
}

TEST_CASE("return to launch: climb, cruise home, descend with the landing slowdown", "[kinematics]") {
  VehicleProfile p = *find_profile("px4_iris_sitl");
  p.jerk_m_s3 = 0;
  p.landing_time_s = 0;
  const MissionTiming m = time_mission({0, 0}, {{0, 0, 25}, {1000, 0, 25}}, 10, p);
  CHECK(m.rtl_climb_s == Approx(5.0 / p.climb_speed_m_s + p.climb_speed_m_s / p.accel_up_m_s2));
  CHECK(m.rtl_cruise_s == Approx(1000.0 / p.rtl_speed_m_s + p.rtl_speed_m_s / p.accel_xy_m_s2));
  // 20 m at 1 m/s, 10 -> 5 m blended from 1 to 0.7 m/s, 5 m at 0.7 m/s, plus the start ramp.
  const double blend = 5.0 / 0.3 * std::log(1.0 / 0.7);
  CHECK(m.rtl_descent_s == Approx(20.0 + blend + 5.0 / 0.7 + 0.5 / p.accel_down_m_s2));
  CHECK(m.rtl_time_s == Approx(m.rtl_climb_s + m.rtl_cruise_s + m.rtl_descent_s));
}
