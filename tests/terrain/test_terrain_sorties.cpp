// Battery sorties over an elevation model: every sortie takes off from and
// lands on its own base's ground, its transit from the base follows the
// terrain as the pattern does, and its times and energies are the flat
// world's of the same flight moved down by its base's ground.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/energy/power_model.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/flight/flight.hpp"
#include "core/flight/flight_agl.hpp"
#include "core/random/rng.hpp"
#include "core/search/sortie_timeline.hpp"
#include "core/terrain/terrain_grid.hpp"
#include "support/random_areas.hpp"
#include "support/random_terrain.hpp"

using namespace sarbench;

namespace {

VehicleProfile iris() { return *find_profile("px4_iris_sitl"); }

bool rel_close(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max({std::abs(a), std::abs(b), 1.0}); }

// A vertical move of h metres from rest to rest at speed v, acceleration a,
// jerk j, long enough to reach v: an S-curve up to v (T long: jerk up,
// constant acceleration when v reaches it, jerk down; v T / 2 metres),
// the cruise, the mirrored S-curve down: h / v + T.
double vertical_move_closed_form(double h, double v, double a, double j) {
  const double ramp = v >= a * a / j ? v / a + a / j : 2.0 * std::sqrt(v / j);
  REQUIRE(h >= v * ramp);
  return h / v + ramp;
}

// The sortie moved down by its takeoff ground, flown by the flat world's
// code: takeoff, transit and piece from z = 0; the return moved down by its
// landing ground and flown to z = 0.
struct FlatPieces {
  FlightFigures mission;
  double rtl_j = 0.0;
  MissionTiming rtl;
};
FlatPieces flat_world(const PowerModel& m, const Sortie& s, double speed, const VehicleProfile& p) {
  const double g0 = s.legs.ground_z, gl = s.legs.landing_z;
  std::vector<Vec3> w = s.waypoints;
  for (Vec3& q : w) q.z -= g0;
  HomeLegs legs(s.legs.outbound, s.legs.inbound);
  for (double z : s.legs.outbound_z) legs.outbound_z.push_back(z - g0);
  if (!std::isnan(s.legs.takeoff_z)) legs.takeoff_z = s.legs.takeoff_z - g0;
  FlatPieces out;
  out.mission = fly_mission(m, s.takeoff, w, s.landing, speed, p, legs);
  Vec3 last = s.waypoints.back();
  last.z -= gl;
  out.rtl_j = return_energy_j(m, last, s.legs.inbound, s.landing, p, &out.rtl);
  return out;
}

// What every sortie of `plan` must satisfy; `climb_m(s)` is the height its
// takeoff must climb from its base's ground.
template <class Climb>
void check_sorties(const SortiePlan& plan, const PowerModel& m, double speed, const VehicleProfile& p,
                   const TerrainGrid& grid, Vec2 home, Climb climb_m) {
  const double ref = grid.height(home);
  double energy = 0.0;
  for (const Sortie& s : plan.sorties) {
    // On its base's own ground, landing on its landing base's.
    CHECK(s.legs.ground_z == Approx(grid.height(s.takeoff) - ref).margin(1e-9));
    CHECK(s.legs.landing_z == Approx(grid.height(s.landing) - ref).margin(1e-9));
    const double up = climb_m(s);
    CHECK(s.legs.takeoff_height(s.waypoints.front().z) - s.legs.ground_z == Approx(up).margin(1e-6));
    CHECK(s.flight.timing.takeoff_s == Approx(vertical_move_time(up, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3)).epsilon(1e-9));
    const double rtl_alt = std::max(s.legs.landing_z + p.rtl_altitude_m, s.waypoints.back().z);
    CHECK(s.flight.timing.rtl_descent_s == Approx(descent_and_landing_time(rtl_alt - s.legs.landing_z, p)).epsilon(1e-9));
    // The same flight on flat ground, piece by piece.
    const FlatPieces flat = flat_world(m, s, speed, p);
    CHECK(rel_close(s.flight.takeoff_j, flat.mission.takeoff_j, 1e-9));
    CHECK(rel_close(s.flight.pattern_j, flat.mission.pattern_j, 1e-9));
    CHECK(rel_close(s.flight.rtl_j, flat.rtl_j, 1e-9));
    CHECK(rel_close(s.flight.timing.mission_time_s, flat.mission.timing.mission_time_s, 1e-9));
    CHECK(rel_close(s.flight.timing.rtl_time_s, flat.rtl.rtl_time_s, 1e-9));
    CHECK(rel_close(s.flight.energy_j(), flat.mission.takeoff_j + flat.mission.pattern_j + flat.rtl_j, 1e-9));
    energy += s.flight.energy_j();
    CHECK(s.flight.energy_j() <= p.battery_wh * 3600.0 * (1.0 - p.reserve_pct / 100.0) * (1.0 + 1e-12));
  }
  CHECK(rel_close(plan.energy_j, energy, 1e-9));
}

}  // namespace

TEST_CASE("battery sorties over a tilted plane take off and land on their own bases' ground", "[terrain][sorties]") {
  // z = 1200 + 0.08 x + 0.05 y; home at (-100, -100) (1187 m), a second
  // base at (900, 700) (1307 m, 120 m higher); a 600 x 600 m field between.
  const double a = 0.08, b = 0.05;
  const std::size_t n = 161;
  std::vector<double> h(n * n);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c)
      h[r * n + c] = 1200.0 + a * (-300.0 + 10.0 * static_cast<double>(c)) + b * (-300.0 + 10.0 * static_cast<double>(r));
  const TerrainGrid grid = TerrainGrid::north_up(n, n, std::move(h), {-300, -300}, 10.0);
  const Vec2 home{-100, -100}, base{900, 700};
  const std::vector<Vec2> bases = {home, base};
  const double ground_base = grid.height(base) - grid.height(home);
  REQUIRE(ground_base == Approx(120.0));
  const SearchArea area = make_search_area(Region({{100, 0}, {700, 0}, {700, 600}, {100, 600}}, {}), {}, 2.0);
  VehicleProfile p = iris();
  p.rtl_altitude_m = 30.0;
  p.min_clearance_m = 10.0;
  const double speed = 8.0;

  SECTION("altitude_ref terrain: the transits follow the ground, the climb is altitude_m from every base") {
    const double agl = 40.0;
    const TerrainFollow follow{&grid, agl, 2.0};
    const Waypoints w = generate_pattern("parallel_line", {area, 40.0, agl, std::nullopt, std::nullopt});
    VehicleProfile big = p;
    big.battery_wh = 1e6;
    FlightConditions c{speed, &big, &area.keep_out, nullptr, &follow, {}, &grid};
    const Flight single = fly(home, w, home, c);
    const double whole_wh = vehicle_figures(single, bases, c).single.energy_wh();
    p.battery_wh = whole_wh / 3.5 / (1.0 - p.reserve_pct / 100.0);
    c.profile = &p;
    const PowerModel m(p);
    const Flight f = refly(single, c);
    const VehicleFigures fig = vehicle_figures(f, bases, c);
    REQUIRE(!fig.fits);
    REQUIRE(fig.split.complete);
    REQUIRE(fig.split.sorties.size() >= 4);
    bool from_base = false, to_base = false;
    for (const Sortie& s : fig.split.sorties) from_base |= s.takeoff == base, to_base |= s.landing == base;
    REQUIRE(from_base);
    REQUIRE(to_base);
    // The climb: altitude_m above each base's own ground, the closed form.
    for (const Sortie& s : fig.split.sorties)
      CHECK(s.flight.timing.takeoff_s ==
            Approx(vertical_move_closed_form(agl, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3)).epsilon(1e-9));
    check_sorties(fig.split, m, speed, p, grid, home, [&](const Sortie&) { return agl; });
    // Transits and pieces at altitude_m above the ground (a plane: nothing
    // added, exact), and the whole sortie, the return included, clear.
    const double ref = grid.height(home);
    for (const Sortie& s : fig.split.sorties) {
      const FlightAgl range = sortie_agl(s, p, grid, ref);
      CHECK(range.mission.min_m == Approx(agl).margin(1e-6));
      CHECK(range.mission.max_m == Approx(agl).margin(1e-6));
      CHECK(range.whole().min_m >= p.min_clearance_m);
      CHECK(!range.whole().nodata);
    }
    // What searches sees from its own height above the ground.
    const TimedPath search = time_sortie_search(f, fig.split, c);
    REQUIRE(search.z.size() == search.xy.size());
    for (std::size_t i = 0; i < search.xy.size(); ++i)
      CHECK(search.z[i] + ref - grid.height(search.xy[i]) == Approx(agl).margin(1e-6));
  }

  SECTION("altitude_ref home: level at altitude_m above home, the climb from each base's ground") {
    const double alt = 150.0;
    const Waypoints w = generate_pattern("parallel_line", {area, 40.0, alt, std::nullopt, std::nullopt});
    VehicleProfile big = p;
    big.battery_wh = 1e6;
    FlightConditions c{speed, &big, &area.keep_out, nullptr, nullptr, {}, &grid};
    const Flight single = fly(home, w, home, c);
    const double whole_wh = vehicle_figures(single, bases, c).single.energy_wh();
    p.battery_wh = whole_wh / 3.5 / (1.0 - p.reserve_pct / 100.0);
    c.profile = &p;
    const PowerModel m(p);
    const Flight f = refly(single, c);
    const VehicleFigures fig = vehicle_figures(f, bases, c);
    REQUIRE(fig.split.complete);
    REQUIRE(fig.split.sorties.size() >= 4);
    bool from_base = false;
    for (const Sortie& s : fig.split.sorties) {
      const double up = alt - (grid.height(s.takeoff) - grid.height(home));
      from_base |= s.takeoff == base;
      CHECK(s.flight.timing.takeoff_s ==
            Approx(vertical_move_closed_form(up, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3)).epsilon(1e-9));
      // Level transits: the pattern's height above home all the way.
      CHECK(s.legs.outbound_z.empty());
      CHECK(std::isnan(s.legs.takeoff_z));
    }
    REQUIRE(from_base);
    check_sorties(fig.split, m, speed, p, grid, home,
                  [&](const Sortie& s) { return alt - (grid.height(s.takeoff) - grid.height(home)); });
  }
}

TEST_CASE("battery sorties over random terrain: every sortie from its own ground, its transits following it",
          "[terrain][sorties][property]") {
  // Random planes and bumps under random areas (a hole, a zone), home and
  // two bases around the area, a battery of a third of the flight or so:
  // every sortie takes off and lands on its bases' ground, climbs altitude_m
  // there, its transits and piece stay within the tolerance of altitude_m
  // above the ground (above min_clearance_m), and its times and energies
  // are the flat world's pieces of the same flight.
  Rng rng(4127);
  int plans = 0, from_other = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const auto [area, r0] = test::random_area(rng, trial % 2 == 0, false);
    auto around = [&, r0 = r0] {
      const double t = rng.uniform(0.0, 2.0 * std::numbers::pi), r = rng.uniform(1.1, 1.4) * r0;
      return Vec2{r * std::cos(t), r * std::sin(t)};
    };
    const Vec2 home = around();
    const std::vector<Vec2> bases = {home, around(), around()};
    const double half = 1.5 * r0;
    const TerrainGrid grid =
        test::random_grid(rng, half, rng.uniform(8.0, 25.0), test::random_relief(rng, half));
    const double agl = rng.uniform(25.0, 60.0), tol = rng.uniform(1.0, 5.0);
    const TerrainFollow follow{&grid, agl, tol};
    VehicleProfile p = iris();
    p.reserve_pct = 15.0;
    Waypoints w;
    try {
      w = generate_pattern("parallel_line", {area, rng.uniform(0.1, 0.2) * r0, agl, std::nullopt, std::nullopt});
    } catch (const std::invalid_argument&) {
      continue;
    }
    if (w.empty()) continue;
    const double speed = rng.uniform(5.0, 12.0);
    VehicleProfile big = p;
    big.battery_wh = 1e6;
    FlightConditions c{speed, &big, &area.keep_out, nullptr, &follow, {}, &grid};
    const Flight single = fly(home, w, home, c);
    const double whole_wh = vehicle_figures(single, bases, c).single.energy_wh();
    p.battery_wh = whole_wh / rng.uniform(1.5, 2.5) / (1.0 - p.reserve_pct / 100.0);
    c.profile = &p;
    const Flight f = refly(single, c);
    const VehicleFigures fig = vehicle_figures(f, bases, c);
    if (fig.fits || !fig.split.complete) continue;
    ++plans;
    const PowerModel m(p);
    check_sorties(fig.split, m, speed, p, grid, home, [&](const Sortie&) { return agl; });
    const double ref = grid.height(home);
    for (std::size_t k = 0; k < fig.split.sorties.size(); ++k) {
      const Sortie& s = fig.split.sorties[k];
      if (k > 0) from_other += s.takeoff != home;
      if (k > 0) REQUIRE(s.takeoff == fig.split.sorties[k - 1].landing);
      const FlightAgl range = sortie_agl(s, p, grid, ref);
      CHECK(range.mission.min_m >= agl - tol - 1e-6);
      CHECK(range.mission.max_m <= agl + tol + 1e-6);
      CHECK(range.mission.min_m >= p.min_clearance_m);
      CHECK(!range.whole().nodata);
    }
    const TimedPath search = time_sortie_search(f, fig.split, c);
    for (std::size_t i = 0; i < search.xy.size(); ++i)
      CHECK(std::abs(search.z[i] + ref - grid.height(search.xy[i]) - agl) <= tol + 1e-6);
  }
  CHECK(plans >= 6);
  CHECK(from_other >= 3);
}
