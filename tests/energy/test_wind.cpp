// A multirotor in a steady wind: it holds its ground speed (the time of a
// leg is the calm one) and flies at the airspeed ground velocity - wind,
// whose power the model gives; where that airspeed would pass the
// profile's maximum, the ground speed drops to what it allows. Checked
// against the closed forms of the wind triangle.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/energy/flight_energy.hpp"
#include "core/energy/power_model.hpp"
#include "core/flight/flight.hpp"
#include "core/kinematics/speed_profile.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/random/rng.hpp"

using namespace sarbench;

namespace {

VehicleProfile iris() { return *find_profile("px4_iris_sitl"); }

Vec2 wind_at(double speed, double towards_rad) { return {speed * std::cos(towards_rad), speed * std::sin(towards_rad)}; }

// A segment flown at constant ground speed v along `dir` for `length`.
FlownSegment cruise(Vec3 dir, double v, double length) {
  FlownSegment s;
  s.timing = segment_timing(length, v, v, v, 3.0, 4.0);
  s.dir = dir;
  s.accel = 3.0;
  s.jerk = 4.0;
  s.cap = v;
  return s;
}

}  // namespace

TEST_CASE("calm air: the wind-aware model is the calm one to the last bit", "[energy][wind]") {
  const VehicleProfile p = iris();
  const PowerModel calm(p), zero(p, {0.0, 0.0});
  CHECK(calm.fingerprint() == zero.fingerprint());
  const std::vector<Vec3> w = {{0, 0, 20}, {300, 0, 20}, {300, 40, 20}, {0, 40, 25}, {0, 80, 20}};
  const FlightFigures a = fly_mission(calm, {0, 0}, w, {0, 0}, 8.0, p);
  const FlightFigures b = fly_mission(zero, {0, 0}, w, {0, 0}, 8.0, p);
  CHECK(a.energy_j() == b.energy_j());
  CHECK(a.timing.flight_time_s == b.timing.flight_time_s);
  CHECK(time_mission({0, 0}, w, 8.0, p).flight_time_s == time_mission({0, 0}, w, 8.0, p, {}, {0.0, 0.0}).flight_time_s);
}

TEST_CASE("a multirotor's cruise in wind costs the still-air power at the wind-triangle airspeed", "[energy][wind][property]") {
  const VehicleProfile p = iris();
  const PowerModel calm(p);
  Rng rng(25);
  for (int n = 0; n < 300; ++n) {
    const double heading = rng.uniform(0.0, 2.0 * std::numbers::pi), climb = rng.below(3) == 0 ? rng.uniform(-0.2, 0.3) : 0.0;
    const Vec3 dir = [&] {
      const double h = std::sqrt(1.0 - climb * climb);
      return Vec3{h * std::cos(heading), h * std::sin(heading), climb};
    }();
    const Vec2 w = wind_at(rng.uniform(0.0, 11.0), rng.uniform(0.0, 2.0 * std::numbers::pi));
    const double v = rng.uniform(1.0, 12.0), length = rng.uniform(10.0, 2000.0);
    const PowerModel windy(p, w);
    const double ax = v * dir.x - w.x, ay = v * dir.y - w.y;
    const double airspeed_h = std::hypot(ax, ay);
    const double expected = calm.power_w({airspeed_h, v * dir.z, 0.0, 0.0}) * length / v;
    INFO("v " << v << " dir (" << dir.x << ", " << dir.y << ", " << dir.z << "), wind (" << w.x << ", " << w.y << ")");
    CHECK(segment_energy_j(windy, cruise(dir, v, length)) == Approx(expected).epsilon(1e-9));
  }
  // Hovering (a vertical climb) in wind w costs the power at airspeed w.
  const Vec2 w = wind_at(7.0, 1.0);
  const PowerModel windy(p, w);
  CHECK(segment_energy_j(windy, cruise({0, 0, 1}, 2.0, 50.0)) ==
        Approx(calm.power_w({7.0, 2.0, 0.0, 0.0}) * 25.0).epsilon(1e-9));
}

TEST_CASE("a multirotor holds its ground speed in wind unless the airspeed would pass its maximum", "[kinematics][wind][property]") {
  const VehicleProfile p = iris();
  const double a_max = p.max_speed_xy_m_s;
  Rng rng(26);
  for (int n = 0; n < 300; ++n) {
    const double heading = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const Vec2 w = wind_at(rng.uniform(0.0, 0.95 * a_max), rng.uniform(0.0, 2.0 * std::numbers::pi));
    const double v = rng.uniform(1.0, a_max), length = rng.uniform(50.0, 3000.0);
    const Vec3 dir{std::cos(heading), std::sin(heading), 0.0};
    const std::vector<Vec3> leg = {{0, 0, 20}, {length * dir.x, length * dir.y, 20}};
    const double cap = wind_speed_cap(dir, w, a_max);
    // At the cap the airspeed is the maximum (the wind triangle's closed form).
    if (std::isfinite(cap) && cap > 0.0) CHECK(std::hypot(cap * dir.x - w.x, cap * dir.y - w.y) == Approx(a_max).epsilon(1e-9));
    const double windy = traverse_time(leg, path_limits(p, v, w));
    INFO("v " << v << ", cap " << cap << ", wind (" << w.x << ", " << w.y << ")");
    if (cap >= v) {
      CHECK(windy == traverse_time(leg, path_limits(p, v)));  // ground speed held: the calm time
    } else {
      CHECK(windy == Approx(traverse_time(leg, path_limits(p, cap))).epsilon(1e-9));  // slowed to the cap
      CHECK(windy > traverse_time(leg, path_limits(p, v)));
    }
  }
  // Straight into a 9 m/s headwind at 12 m/s maximum airspeed: 3 m/s over the ground.
  CHECK(wind_speed_cap({1, 0, 0}, {-9.0, 0.0}, 12.0) == Approx(3.0).epsilon(1e-12));
  CHECK(wind_speed_cap({1, 0, 0}, {9.0, 0.0}, 12.0) == Approx(21.0).epsilon(1e-12));
  CHECK(wind_speed_cap({0, 1, 0}, {9.0, 0.0}, 12.0) == Approx(std::sqrt(144.0 - 81.0)).epsilon(1e-12));
}

TEST_CASE("a flight in wind: same ground time below the cap, energy from the airspeed", "[flight][wind]") {
  const VehicleProfile p = iris();
  const std::vector<Vec3> w = {{0, 0, 30}, {600, 0, 30}, {600, 30, 30}, {0, 30, 30}};
  FlightConditions calm{8.0, &p, nullptr};
  FlightConditions windy = calm;
  windy.wind = {3.0, 0.0};  // 3 m/s toward the east: a tailwind out, a headwind back
  const PowerModel pc(p), pw(p, windy.wind);
  calm.power = &pc;
  windy.power = &pw;
  const Flight a = fly({0, 0}, w, {0, 0}, calm), b = fly({0, 0}, w, {0, 0}, windy);
  CHECK(a.timing.flight_time_s == b.timing.flight_time_s);
  REQUIRE(a.energy);
  REQUIRE(b.energy);
  CHECK(a.energy->energy_j() != b.energy->energy_j());
  // The energy objective reads the same wind: flight_figures agrees with the pass that timed it.
  CHECK(flight_figures(b, pw, windy).energy_j() == b.energy->energy_j());
}
