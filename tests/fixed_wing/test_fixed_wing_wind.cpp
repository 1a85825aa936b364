// A plane in a steady wind: straight legs against the wind triangle's
// closed forms, the return's Dubins turns against an independent fine
// integration, turns no tighter than the wind's radius, and lanes across a
// strong wind faster than lanes along it.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "core/energy/fixed_wing_power.hpp"
#include "core/flight/fixed_wing_flight.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/kinematics/dubins.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"
#include "fixed_wing/support.hpp"

using namespace sarbench;

namespace {

Vec2 dir(double a) { return {std::cos(a), std::sin(a)}; }

double relative(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

}  // namespace

TEST_CASE("a plane's straight legs in wind take the wind triangle's times", "[fixed_wing][wind]") {
  const VehicleProfile p = test::plane();
  std::mt19937_64 rng(30);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double v = flown_speed(p, 10.0 + 10.0 * u(rng));
    const double w = 0.95 * headway_airspeed(p, v) * u(rng);
    const double length = 10.0 + 5000.0 * u(rng);
    const double heading = 2.0 * std::numbers::pi * u(rng);
    const Vec2 d = dir(heading);
    const std::vector<Vec3> leg{{0.0, 0.0, 60.0}, {length * d.x, length * d.y, 60.0}};
    INFO("v " << v << " w " << w << " L " << length);
    // Along the wind, against it, across it (either side).
    CHECK(relative(fixed_wing_path_time(leg, p, v, w * d), length / (v + w)) < 1e-9);
    CHECK(relative(fixed_wing_path_time(leg, p, v, -w * d), length / (v - w)) < 1e-9);
    const Vec2 n{-d.y, d.x};
    const double cross = length / std::sqrt(v * v - w * w);
    CHECK(relative(fixed_wing_path_time(leg, p, v, w * n), cross) < 1e-9);
    CHECK(relative(fixed_wing_path_time(leg, p, v, -w * n), cross) < 1e-9);
    // There and back costs 1 / (1 - r^2) of the calm time along the wind.
    const std::vector<Vec3> back{leg[1], leg[0]};
    const double r = w / v;
    CHECK(relative(fixed_wing_path_time(leg, p, v, w * d) + fixed_wing_path_time(back, p, v, w * d),
                   2.0 * length / v / (1.0 - r * r)) < 1e-9);
  }
}

TEST_CASE("a plane's return in wind: Dubins turns at the wind radius, timed and powered along their headings",
          "[fixed_wing][wind]") {
  const VehicleProfile p = test::plane();
  const FixedWingPower power(p);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 60; ++i) {
    const double v = flown_speed(p, 12.0 + 8.0 * u(rng));
    const double w = 0.8 * headway_airspeed(p, v) * u(rng);
    const Vec2 wind = w * dir(2.0 * std::numbers::pi * u(rng));
    const double h = 40.0 + 80.0 * u(rng);
    const Vec2 home{0.0, 0.0};
    // A last leg pointing anywhere, ending up to 1 km from home.
    const Vec2 last = (200.0 + 800.0 * u(rng)) * dir(2.0 * std::numbers::pi * u(rng));
    const Vec2 before = last - 100.0 * dir(2.0 * std::numbers::pi * u(rng));
    const std::vector<Vec3> flown{{before.x, before.y, h}, {last.x, last.y, h}};
    const FlightFigures f = fly_fixed_wing(home, flown, home, p, v, wind);

    // Independently: the Dubins path to the approach, integrated in 20000 steps.
    const double radius = turn_radius_m(p, v + w);
    const Approach a = approach(p, v, h);
    const Vec2 in = (1.0 / norm(home - last)) * (home - last);
    const Pose2 from{last, std::atan2(last.y - before.y, last.x - before.x)};
    const Pose2 entry{home - a.horizontal_m * in, std::atan2(in.y, in.x)};
    const DubinsPath path = shortest_dubins(from, entry, radius);
    constexpr int steps = 20000;  // per piece
    double time = 0.0, energy = 0.0, max_tan = 0.0, start = 0.0;
    for (int piece = 0; piece < 3; ++piece) {
      const double len = path.length[piece];
      const bool arc = path.word[piece] != DubinsPiece::straight;
      for (int k = 0; k < steps && len > 0.0; ++k) {
        const Pose2 q = dubins_pose_at(from, path, start + (k + 0.5) * len / steps);
        const double g = fixed_wing_ground_speed(v, dir(q.heading), wind);
        const double dt = len / steps / g;
        // Arcs bank to hold the circle over the ground at the ground speed.
        const double tan_bank = arc ? g * g / (9.80665 * radius) : 0.0;
        max_tan = std::max(max_tan, tan_bank);
        time += dt;
        energy += power.power_w(v, 0.0, tan_bank) * dt;
      }
      start += len;
    }
    INFO("v " << v << " wind (" << wind.x << ", " << wind.y << ")");
    CHECK(relative(f.timing.rtl_cruise_s, time) < 1e-6);
    CHECK(max_tan <= std::tan(p.max_bank_deg * std::numbers::pi / 180.0) * (1.0 + 1e-12));
    // The glide holds its slope over the ground: its ground length at the
    // ground speed of its horizontal airspeed.
    const double glide = a.horizontal_m / fixed_wing_ground_speed(std::sqrt(v * v - a.sink_rate * a.sink_rate), in, wind);
    CHECK(relative(f.timing.rtl_descent_s, glide + p.landing_time_s) < 1e-12);
    CHECK(relative(f.rtl_j, energy + power.power_w(v, -h / glide) * glide) < 1e-6);
  }
}

TEST_CASE("a plane's flown pattern in wind turns no tighter than the wind radius, and strong wind favours lanes across it",
          "[fixed_wing][wind]") {
  const VehicleProfile p = test::plane();
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int across_faster = 0, cases = 0;
  for (int i = 0; i < 40; ++i) {
    const double v = 15.0;
    const double w = (0.3 + 0.3 * u(rng)) * v;
    const double radius = turn_radius_m(p, v + w);
    // Longer along x: the parallel line's lanes run along it.
    const double length = 12.0 * radius + 1500.0 * u(rng), breadth = (0.2 + 0.7 * u(rng)) * length;
    const double sweep = 20.0 + 40.0 * u(rng);
    const SearchArea area = SearchArea::plain(Region::rectangle({length, breadth}));
    const Vec2 home{0.0, 0.0};
    double times[2];
    for (int across = 0; across < 2; ++across) {
      // Lanes along x; the wind along them, or across them.
      const Vec2 wind = across ? Vec2{0.0, w} : Vec2{w, 0.0};
      ParamValues none;
      TrackedPlan plan = test::tracked("parallel_line", area, sweep, 60.0, home, none);
      const FixedWingPlan flown = fixed_wing_plan(home, plan.waypoints, plan.search, p, v, true, wind);
      INFO("case " << i << " across " << across);
      CHECK(test::tightest_turn(flown.waypoints) >= radius * (1.0 - 1e-6));
      times[across] = fly_fixed_wing(home, flown.waypoints, home, p, v, wind).timing.flight_time_s;
    }
    ++cases;
    if (times[1] < times[0]) ++across_faster;
  }
  CHECK(across_faster == cases);
}
