// A plane's battery sorties and bases: the pieces are the flown path cut
// in order, every sortie lands with the reserve at the base nearest to
// where it stops, and the search timeline covers the single flight's path.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/energy/fixed_wing_power.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/fixed_wing_sorties.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/search/sortie_timeline.hpp"
#include "fixed_wing/support.hpp"

using namespace sarbench;

TEST_CASE("a plane's battery sorties cut its flown path in order, each landing with the reserve",
          "[fixed_wing][sorties]") {
  std::mt19937_64 rng(33);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const char* patterns[] = {"parallel_line", "creeping_line", "spiral_long_edge_first", "expanding_square"};
  int split = 0;
  for (int i = 0; i < 40; ++i) {
    VehicleProfile p = test::plane();
    p.battery_wh = 3.0 + 10.0 * u(rng);
    const double length = 600.0 + 1400.0 * u(rng), breadth = 300.0 + 700.0 * u(rng);
    const SearchArea area = SearchArea::plain(Region::rectangle({length, breadth}));
    const Vec2 home{length * u(rng), breadth * u(rng)};
    std::vector<Vec2> bases;
    const int n_bases = static_cast<int>(3.0 * u(rng));
    for (int b = 0; b < n_bases; ++b) bases.push_back({length * u(rng), breadth * u(rng)});
    const double w = 6.0 * u(rng), a = 6.283185307179586 * u(rng);
    const Vec2 wind{w * std::cos(a), w * std::sin(a)};
    const double v = 12.0 + 6.0 * u(rng);
    const TrackedPlan plan = test::tracked(patterns[i % 4], area, 25.0 + 25.0 * u(rng), 60.0, home);
    const FixedWingPlan flown = fixed_wing_plan(home, plan.waypoints, plan.search, p, v, true, wind);
    const FixedWingPower power(p);
    INFO("case " << i << " battery " << p.battery_wh << " bases " << bases.size());

    FlightConditions c{v, &p};
    c.wind = wind;
    const Flight f = fly(home, flown.waypoints, home, c);
    const VehicleFigures figures = vehicle_figures(f, bases, c);
    // The single flight lands at the nearest base.
    const Vec2 landing = nearest_base_straight(xy(flown.waypoints.back()), bases, home);
    CHECK(figures.single.energy_j() == fly_fixed_wing(home, flown.waypoints, landing, p, v, wind).energy_j());
    if (figures.fits) {
      CHECK(figures.single.energy_j() <= power.usable_j());
      continue;
    }
    const SortiePlan& s = figures.split;
    if (!s.complete) {
      CHECK(!s.problem.empty());
      continue;
    }
    ++split;
    REQUIRE(s.sorties.size() >= 2);
    const double total = path_length(flown.waypoints);
    CHECK(s.sorties.front().pattern_from_m == 0.0);
    CHECK(s.sorties.front().takeoff == home);
    CHECK(s.sorties.back().pattern_to_m == Approx(total).margin(1e-9));
    double air = 0.0, energy = 0.0, pieces = 0.0;
    for (std::size_t k = 0; k < s.sorties.size(); ++k) {
      const Sortie& o = s.sorties[k];
      if (k > 0) {
        CHECK(o.pattern_from_m == s.sorties[k - 1].pattern_to_m);
        CHECK(o.takeoff == s.sorties[k - 1].landing);
      }
      CHECK(o.pattern_to_m > o.pattern_from_m);
      pieces += path_length(o.waypoints);
      // Lands with the reserve, at the base nearest to where it stops; its
      // figures are the plane's model flying its path.
      CHECK(o.flight.energy_j() <= power.usable_j());
      CHECK(o.landing == nearest_base_straight(xy(o.waypoints.back()), bases, home));
      const FlightFigures again = fly_fixed_wing(o.takeoff, fixed_wing_sortie_path(o), o.landing, p, v, wind);
      CHECK(again.energy_j() == o.flight.energy_j());
      air += o.flight.timing.flight_time_s;
      energy += o.flight.energy_j();
    }
    CHECK(pieces == Approx(total).epsilon(1e-9));
    CHECK(s.flight_time_s == Approx(air).epsilon(1e-12));
    CHECK(s.energy_j == Approx(energy).epsilon(1e-12));
    CHECK(s.total_time_s == Approx(air + p.swap_time_s * static_cast<double>(s.sorties.size() - 1)).epsilon(1e-12));
    // The timeline searches the single flight's path: the same length, every
    // later sortie's piece after the earlier ones (time grows).
    const TimedPath single = search_path(f, c);
    const TimedPath timeline = time_sortie_search(f, s, c);
    CHECK(timeline.length() == Approx(single.length()).epsilon(1e-9));
    for (std::size_t j = 1; j < timeline.t.size(); ++j) CHECK(timeline.t[j] >= timeline.t[j - 1]);
    CHECK(timeline.end_time() > single.end_time());
  }
  CHECK(split >= 15);
}
