// The prior-aware patterns (density_strips, greedy_lookahead, orienteering)
// in wind, over random areas (convex and star-shaped, a hole, a no-fly
// square), random gaussian-mixture priors, random winds, for a multirotor
// and a plane under a flight-time budget:
//  - calm air (a flight in still air, or a path-length budget in wind)
//    plans exactly the path planned without a flight;
//  - the plan made in the wind, flown in it by the kinematic model (a
//    plane with its Dubins turns), ends its search within the budget; the
//    still-air plan flown in the same wind overruns it on some cases;
//  - the wind plan's POS at the budget (both flights cut there as the
//    experiment cuts them) is at least the still-air plan's on most cases
//    of each planner, and higher on average (the figures are printed).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/prior_planning.hpp"
#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/flight.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/search/probability_grid.hpp"
#include "support/random_areas.hpp"

using namespace sarbench;

namespace {

constexpr double kAltitude = 30.0;

// One to three gaussians over the area's bounding box.
ProbabilityGrid random_prior(Rng& rng, const SearchArea& area, double r0) {
  ProbabilityGrid g;
  g.cell_m = std::vector<double>{5.0, 10.0, 20.0}[rng.below(3)];
  const Box2 b = area.bounds();
  g.origin = {b.min.x - rng.uniform(0.0, g.cell_m), b.min.y - rng.uniform(0.0, g.cell_m)};
  g.cols = static_cast<std::size_t>(std::ceil((b.max.x - g.origin.x) / g.cell_m)) + 1;
  g.rows = static_cast<std::size_t>(std::ceil((b.max.y - g.origin.y) / g.cell_m)) + 1;
  g.mass.assign(g.rows * g.cols, 0.0);
  std::vector<std::pair<Vec2, double>> blobs;
  for (std::size_t k = 0, n = 1 + rng.below(3); k < n; ++k)
    blobs.push_back({{rng.uniform(-0.6, 0.6) * r0, rng.uniform(-0.6, 0.6) * r0}, rng.uniform(0.08, 0.3) * r0});
  double total = 0.0;
  for (std::size_t r = 0; r < g.rows; ++r)
    for (std::size_t c = 0; c < g.cols; ++c) {
      double m = 0.0;
      for (const auto& [centre, sigma] : blobs) {
        const Vec2 d = g.centre(r, c) - centre;
        m += std::exp(-0.5 * dot(d, d) / (sigma * sigma));
      }
      g.mass[r * g.cols + c] = m;
      total += m;
    }
  for (double& m : g.mass) m /= total;
  return g;
}

// The waypoints as the vehicle's flight flies them from home and back (a
// plane's with its Dubins turns and skip order).
Flight flown(Vec2 home, const Waypoints& w, const FlightConditions& c) {
  std::vector<Vec3> path = w;
  if (cruises_as_plane(*c.profile) && !path.empty())
    path = fixed_wing_plan(home, path, {}, *c.profile, c.speed_m_s, true, c.wind).waypoints;
  return fly(home, std::move(path), home, c);
}

struct Tally {
  int cases = 0, at_least = 0, calm_overran = 0, wind_overran = 0;
  double gain = 0.0, worst_overrun_s = 0.0;
};

// Random cases of `pattern` for the vehicle; `wind_max` the strongest wind.
Tally wind_cases(const char* pattern, const ParamValues& params, const VehicleProfile& profile, double speed,
                 double wind_max, int count, std::uint64_t seed) {
  Rng rng(seed);
  const PatternEntry& e = *find_pattern(pattern);
  const auto planner = e.make(complete_params(e.params, params, pattern));
  Tally t;
  for (int n = 0; n < count; ++n) {
    const auto [area, r0] = test::random_area(rng, n % 2 == 0, false);
    const ProbabilityGrid grid = random_prior(rng, area, r0);
    const double sw = r0 * rng.uniform(0.06, 0.12);
    const Vec2 home = rng.below(3) == 0 ? Vec2{-1.2 * r0, 0.3 * r0} : Vec2{-0.3 * r0, 0.0};
    const double w = rng.uniform(0.4, 1.0) * wind_max, from = rng.uniform(0.0, 2.0 * std::numbers::pi);
    FlightConditions windy{speed, &profile, &area.keep_out};
    windy.wind = {w * std::cos(from), w * std::sin(from)};
    const double v = flown_speed(profile, speed);
    const double takeoff = cruises_as_plane(profile) ? 0.0
                                                     : vertical_move_time(kAltitude, profile.takeoff_speed_m_s,
                                                                          profile.accel_up_m_s2, profile.jerk_m_s3);
    const double budget_s = takeoff + rng.uniform(0.15, 0.5) * area.searchable_area_m2 / sw / v;
    INFO(pattern << " " << profile.name << " case " << n << ": sweep " << sw << " m, wind " << w << " m/s, budget "
                 << budget_s << " s");
    CoverageRequest calm{area, sw, kAltitude, std::nullopt, std::nullopt};
    calm.prior = &grid;
    calm.home = home;
    calm.budget_m = (budget_s - takeoff) * v;
    CoverageRequest in_wind = calm;
    in_wind.flight = &windy;
    in_wind.budget_s = budget_s;
    const Waypoints still = planner->plan(calm), aware = planner->plan(in_wind);
    REQUIRE(!aware.empty());
    const Flight fs = flown(home, still, windy), fa = flown(home, aware, windy);
    if (fs.timing.mission_time_s > budget_s) ++t.calm_overran;
    if (fa.timing.mission_time_s > budget_s + 1e-6) ++t.wind_overran;
    t.worst_overrun_s = std::max(t.worst_overrun_s, fa.timing.mission_time_s - budget_s);
    CHECK(fa.timing.mission_time_s <= budget_s + 1e-6);
    // Both cut at the budget as the experiment cuts a flight.
    const auto pos = [&](const Flight& f) {
      const Flight cut = cut_to_mission_time(f, budget_s, windy);
      return planning_score(grid, home, cut.waypoints, sw);
    };
    const double ps = pos(fs), pa = pos(fa);
    if (pa >= ps - 1e-6) ++t.at_least;
    t.gain += pa - ps;
    ++t.cases;
  }
  t.gain /= t.cases;
  std::printf("%s %s: %d cases, wind plan POS >= still-air plan's on %d, mean gain %.4f; still-air plan overran "
              "the budget on %d, wind plan on %d (worst %.3f s)\n",
              pattern, profile.name.c_str(), t.cases, t.at_least, t.gain, t.calm_overran, t.wind_overran,
              t.worst_overrun_s);
  std::fflush(stdout);
  return t;
}

struct Planner {
  const char* name;
  ParamValues params;
};
const Planner kPlanners[] = {{"density_strips", {{"directions", 4}}},
                             {"greedy_lookahead", {}},
                             {"orienteering", {{"iterations", 40}}}};

}  // namespace

TEST_CASE("prior-aware patterns: calm air and path-length budgets plan exactly as without a flight", "[search][property]") {
  Rng rng(20261225);
  const VehicleProfile iris = *find_profile("px4_iris_sitl");
  const VehicleProfile plane = *find_profile("px4_plane_sitl");
  for (const Planner& p : kPlanners) {
    const PatternEntry& e = *find_pattern(p.name);
    const auto planner = e.make(complete_params(e.params, p.params, p.name));
    for (int n = 0; n < 6; ++n) {
      const auto [area, r0] = test::random_area(rng, n % 2 == 0, false);
      const ProbabilityGrid grid = random_prior(rng, area, r0);
      const double sw = r0 * rng.uniform(0.06, 0.12);
      INFO(p.name << " case " << n);
      CoverageRequest plain{area, sw, kAltitude, std::nullopt, std::nullopt};
      plain.prior = &grid;
      plain.home = Vec2{-0.3 * r0, 0.0};
      plain.budget_m = rng.uniform(0.15, 0.5) * area.searchable_area_m2 / sw;
      const Waypoints expected = planner->plan(plain);
      const VehicleProfile& profile = n % 3 == 2 ? plane : iris;
      // Still air under a flight-time budget.
      FlightConditions calm{10.0, &profile, &area.keep_out};
      CoverageRequest timed = plain;
      timed.flight = &calm;
      timed.budget_s = 100.0 + plain.budget_m / 10.0;
      CHECK(planner->plan(timed) == expected);
      // Wind under a path-length budget: a length is a length.
      FlightConditions windy = calm;
      windy.wind = {4.0, -3.0};
      CoverageRequest length = plain;
      length.flight = &windy;
      CHECK(planner->plan(length) == expected);
    }
  }
}

TEST_CASE("prior-aware patterns in wind: within the flight-time budget as flown, and more POS than the still-air plan",
          "[search][property]") {
  const VehicleProfile iris = *find_profile("px4_iris_sitl");
  const VehicleProfile plane = *find_profile("px4_plane_sitl");
  int overran = 0, cases = 0, at_least = 0;
  double gain = 0.0;
  std::uint64_t seed = 30;
  for (const Planner& p : kPlanners) {
    int planner_cases = 0, planner_at_least = 0;
    for (const VehicleProfile* profile : {&iris, &plane}) {
      // The multirotor near its top speed (a headwind caps its ground speed).
      const Tally t = profile == &iris ? wind_cases(p.name, p.params, iris, 10.0, 9.0, 10, ++seed)
                                       : wind_cases(p.name, p.params, plane, 15.0, 8.0, 6, ++seed);
      CHECK(t.wind_overran == 0);
      overran += t.calm_overran;
      cases += t.cases;
      at_least += t.at_least;
      planner_cases += t.cases;
      planner_at_least += t.at_least;
      gain += t.gain * t.cases;
    }
    // Per planner: the wind plan does at least as well on most cases.
    CHECK(planner_at_least * 2 > planner_cases);
  }
  gain /= cases;
  std::printf("all: %d cases, wind plan POS >= still-air plan's on %d (%.0f %%), mean gain %.4f; still-air plan "
              "overran on %d\n",
              cases, at_least, 100.0 * at_least / cases, gain, overran);
  // The still-air plan flown in the wind overruns the budget (what the
  // wind plan avoids); ignoring the wind would gain nothing.
  CHECK(overran > 0);
  CHECK(at_least >= 0.8 * cases);
  CHECK(gain > 0.05);
}
