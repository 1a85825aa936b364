// A VTOL's battery sorties and bases: its flown path cut in order, every
// sortie a VTOL flight (vertical takeoff at its base, forward transition
// towards the resume point, the cruise, back transition and vertical
// landing at the base nearest to where it stops) landing with the reserve,
// the sorties' search timeline flying every vertex of the path, and with a
// battery that suffices the single flight as before.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/energy/fixed_wing_power.hpp"
#include "core/energy/flight_energy.hpp"
#include "core/energy/power_model.hpp"
#include "core/energy/vtol_power.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/fixed_wing_sorties.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/kinematics/vtol_transitions.hpp"
#include "core/search/sortie_timeline.hpp"
#include "fixed_wing/support.hpp"

using namespace sarbench;

namespace {

VehicleProfile vtol() { return *find_profile("px4_standard_vtol_sitl"); }

// Whether `timeline` passes through every vertex of `path` in order.
bool flies_every_vertex(const TimedPath& timeline, const std::vector<Vec3>& path) {
  std::size_t j = 0;
  for (const Vec3& q : path) {
    while (j < timeline.xy.size() && norm(timeline.xy[j] - xy(q)) > 1e-9) ++j;
    if (j == timeline.xy.size()) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("a VTOL's battery sorties: each a VTOL flight from a base, landing with the reserve, the path cut in order",
          "[vtol][sorties]") {
  std::mt19937_64 rng(30);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const char* patterns[] = {"parallel_line", "creeping_line", "spiral_long_edge_first", "expanding_square"};
  int split = 0, windy_split = 0, from_bases = 0;
  for (int i = 0; i < 40; ++i) {
    VehicleProfile p = vtol();
    p.battery_wh = 80.0 + 120.0 * u(rng);
    const double length = 800.0 + 2200.0 * u(rng), breadth = 400.0 + 1100.0 * u(rng);
    const SearchArea area = SearchArea::plain(Region::rectangle({length, breadth}));
    const Vec2 home{length * u(rng), breadth * u(rng)};
    std::vector<Vec2> bases;
    const int n_bases = static_cast<int>(3.0 * u(rng));
    for (int b = 0; b < n_bases; ++b) bases.push_back({length * u(rng), breadth * u(rng)});
    const double w = i % 3 == 0 ? 0.0 : 8.0 * u(rng), a = 6.283185307179586 * u(rng);
    const Vec2 wind{w * std::cos(a), w * std::sin(a)};
    const double v = 12.0 + 6.0 * u(rng);
    const double altitude = 40.0 + 60.0 * u(rng);
    const TrackedPlan plan = test::tracked(patterns[i % 4], area, 30.0 + 30.0 * u(rng), altitude, home);
    const FixedWingPlan flown = fixed_wing_plan(home, plan.waypoints, plan.search, p, v, true, wind);
    const FixedWingPower power(p);
    const PowerModel rotors(p, wind);
    INFO("case " << i << " battery " << p.battery_wh << " bases " << bases.size() << " wind " << w);

    FlightConditions c{v, &p};
    c.wind = wind;
    const Flight f = fly(home, flown.waypoints, home, c);
    const VehicleFigures figures = vehicle_figures(f, bases, c);
    // The single flight lands (vertically) at the base nearest to where it stops.
    const Vec2 landing = nearest_base_straight(xy(flown.waypoints.back()), bases, home);
    CHECK(figures.single.energy_j() == fly_fixed_wing(home, flown.waypoints, landing, p, v, wind).energy_j());
    if (figures.fits) {
      CHECK(figures.single.energy_j() <= power.usable_j());
      CHECK(figures.sorties() == 1);
      continue;
    }
    const SortiePlan& s = figures.split;
    if (!s.complete) {
      CHECK(s.problem.find("VTOL") != std::string::npos);
      continue;
    }
    ++split;
    if (w > 0.0) ++windy_split;
    REQUIRE(s.sorties.size() >= 2);
    const double total = path_length(flown.waypoints);
    CHECK(s.sorties.front().pattern_from_m == 0.0);
    CHECK(s.sorties.front().takeoff == home);
    CHECK(s.sorties.back().pattern_to_m == Approx(total).margin(1e-9));
    // The hover parts and transitions of every sortie: the VTOL's, at the
    // pattern's height, the rotors' power in the wind.
    const double climb_s = vertical_move_time(altitude, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
    const ForwardTransition forward = forward_transition(p);
    const double down_s = back_transition(p, flown_speed(p, v)).time_s() + descent_and_landing_time(altitude, p);
    const double up_j = takeoff_energy_j(rotors, altitude, p) + forward_transition_energy_j(rotors, p);
    double air = 0.0, energy = 0.0, pieces = 0.0;
    for (std::size_t k = 0; k < s.sorties.size(); ++k) {
      const Sortie& o = s.sorties[k];
      INFO("sortie " << k + 1 << " of " << s.sorties.size());
      if (k > 0) {
        CHECK(o.pattern_from_m == s.sorties[k - 1].pattern_to_m);
        CHECK(o.takeoff == s.sorties[k - 1].landing);
        CHECK(distance(o.waypoints.front(), s.sorties[k - 1].waypoints.back()) < 1e-9);
        // Off the base vertically, then the forward transition towards the
        // resume point: the cruise starts where it ends.
        REQUIRE(!o.legs.outbound.empty());
        CHECK(norm(o.legs.outbound.front() - o.takeoff) == Approx(forward.distance_m).epsilon(1e-9));
        const Vec2 toward = xy(o.waypoints.front()) - o.takeoff;
        if (norm(toward) > 1.0)
          CHECK(norm((1.0 / norm(toward)) * toward - (1.0 / forward.distance_m) * (o.legs.outbound.front() - o.takeoff)) <
                1e-9);
        if (o.takeoff != home) ++from_bases;
      }
      CHECK(o.pattern_to_m > o.pattern_from_m);
      pieces += path_length(o.waypoints);
      CHECK(o.flight.energy_j() <= power.usable_j());
      CHECK(o.landing == nearest_base_straight(xy(o.waypoints.back()), bases, home));
      CHECK(o.flight.timing.takeoff_s == Approx(climb_s + forward.time_s).epsilon(1e-12));
      CHECK(o.flight.timing.rtl_descent_s == Approx(down_s).epsilon(1e-12));
      CHECK(o.flight.takeoff_j == Approx(up_j).epsilon(1e-12));
      const FlightFigures again = fly_fixed_wing(o.takeoff, fixed_wing_sortie_path(o), o.landing, p, v, wind);
      CHECK(again.energy_j() == o.flight.energy_j());
      // Greedy: every sortie but the last flies on until the battery is
      // (all but) used up.
      if (k + 1 < s.sorties.size()) CHECK(o.flight.energy_j() > 0.97 * power.usable_j());
      air += o.flight.timing.flight_time_s;
      energy += o.flight.energy_j();
    }
    CHECK(pieces == Approx(total).epsilon(1e-9));
    CHECK(s.flight_time_s == Approx(air).epsilon(1e-12));
    CHECK(s.energy_j == Approx(energy).epsilon(1e-12));
    CHECK(s.total_time_s == Approx(air + p.swap_time_s * static_cast<double>(s.sorties.size() - 1)).epsilon(1e-12));
    // Fewest sorties within one: no sortie carries more than the usable
    // energy less the hover parts, so at least this many are needed.
    const double cruise_j = s.energy_j - static_cast<double>(s.sorties.size()) * up_j;
    CHECK(static_cast<double>(s.sorties.size()) <= 1.0 + std::ceil(cruise_j / (power.usable_j() - up_j)) + 1.0);
    // The sorties' search timeline flies every vertex of the path, in order,
    // and is as long as the single flight's; time only grows.
    const TimedPath single = search_path(f, c);
    const TimedPath timeline = time_sortie_search(f, s, c);
    CHECK(flies_every_vertex(timeline, flown.waypoints));
    CHECK(timeline.length() == Approx(single.length()).epsilon(1e-9));
    for (std::size_t j = 1; j < timeline.t.size(); ++j) CHECK(timeline.t[j] >= timeline.t[j - 1]);
    CHECK(timeline.end_time() > single.end_time() + p.swap_time_s * static_cast<double>(s.sorties.size() - 1));
    CHECK(timeline.takeoff_s == single.takeoff_s);
    // Sortie 1 flies as the single flight does (the VTOL's vertical climb,
    // its transition at constant acceleration, the cruise at ground
    // speed): the same times up to where it stops.
    const std::size_t first = s.sorties.front().waypoints.size();
    REQUIRE(timeline.t.size() > first);
    for (std::size_t j = 0; j < first; ++j) CHECK(timeline.t[j] == Approx(single.t[j]).epsilon(1e-12));
  }
  CHECK(split >= 15);
  CHECK(windy_split >= 8);
  CHECK(from_bases >= 5);
}

TEST_CASE("a VTOL whose battery suffices flies its single flight as before, calm or windy, with or without bases",
          "[vtol][sorties]") {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 12; ++i) {
    VehicleProfile p = vtol();
    p.battery_wh = 1e6;
    const SearchArea area = SearchArea::plain(Region::rectangle({1200.0, 600.0}));
    const Vec2 home{1200.0 * u(rng), 600.0 * u(rng)};
    const double w = i < 6 ? 0.0 : 8.0 * u(rng), a = 6.283185307179586 * u(rng);
    const Vec2 wind{w * std::cos(a), w * std::sin(a)};
    const TrackedPlan plan = test::tracked(i % 2 ? "parallel_line" : "expanding_square", area, 30.0, 60.0, home);
    const FixedWingPlan flown = fixed_wing_plan(home, plan.waypoints, plan.search, p, 15.0, true, wind);
    const PowerModel model(p, wind);
    FlightConditions c{15.0, &p, nullptr, &model};
    c.wind = wind;
    const Flight f = fly(home, flown.waypoints, home, c);
    const VehicleFigures alone = vehicle_figures(f, {}, c);
    CHECK(alone.fits);
    CHECK(alone.sorties() == 1);
    CHECK(alone.energy_j() == fly_fixed_wing(home, flown.waypoints, home, p, 15.0, wind).energy_j());
    CHECK(alone.total_s() == f.timing.flight_time_s);
    CHECK(alone.split.sorties.empty());
    // A base at home changes nothing; one elsewhere only the landing.
    const VehicleFigures at_home = vehicle_figures(f, {home}, c);
    CHECK(at_home.energy_j() == alone.energy_j());
    const Vec2 far{1200.0 - home.x, 600.0 - home.y};
    const VehicleFigures elsewhere = vehicle_figures(f, {far}, c);
    CHECK(elsewhere.energy_j() == fly_fixed_wing(home, flown.waypoints, far, p, 15.0, wind).energy_j());
    CHECK(elsewhere.timing.flight_time_s == f.timing.flight_time_s);
    const TimedPath timeline = time_sortie_search(f, alone.split, c);
    const TimedPath single = search_path(f, c);
    CHECK(timeline.t == single.t);
    CHECK(timeline.s == single.s);
  }
}

TEST_CASE("a VTOL's battery that cannot fly from a base to the far end of the path and back: the split says so",
          "[vtol][sorties]") {
  VehicleProfile p = vtol();
  p.battery_wh = 100.0;
  const SearchArea area = SearchArea::plain(Region::rectangle({8000.0, 60.0}));
  const Vec2 home{0.0, 0.0};
  const TrackedPlan plan = test::tracked("parallel_line", area, 30.0, 60.0, home);
  const FixedWingPlan flown = fixed_wing_plan(home, plan.waypoints, plan.search, p, 15.0);
  FlightConditions c{15.0, &p};
  const Flight f = fly(home, flown.waypoints, home, c);
  const VehicleFigures figures = vehicle_figures(f, {}, c);
  REQUIRE(!figures.fits);
  CHECK(!figures.split.complete);
  CHECK(figures.split.problem.find("battery too small: 100 Wh with a 15 % reserve cannot fly the VTOL from (0, 0)") == 0);
  CHECK(!figures.split.sorties.empty());
  for (const Sortie& s : figures.split.sorties) CHECK(s.flight.energy_j() <= FixedWingPower(p).usable_j());
}
