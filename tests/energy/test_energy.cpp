// The energy model and the battery sorties: closed forms (hover), the
// quadrature against a fine-step integral, monotonicity, the optimum-speed
// curve, the sortie split walked sortie by sortie, and the search figures
// on the sorties' timeline.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/path/transit.hpp"
#include "core/energy/flight_energy.hpp"
#include "core/energy/sorties.hpp"
#include "core/energy/speed_curve.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/region/search_area.hpp"
#include "core/search/detection.hpp"
#include "core/search/sortie_timeline.hpp"
#include "core/flight/timed_path.hpp"

using namespace sarbench;

namespace {

VehicleProfile iris() { return *find_profile("px4_iris_sitl"); }

Waypoints plan(const SearchArea& area, const char* pattern, double sweep, double altitude = 25.0) {
  const PatternEntry* e = find_pattern(pattern);
  return e->make(with_defaults(e->params, {}))->plan({area, sweep, altitude, std::nullopt, std::nullopt});
}

// The path with every leg cut into equal pieces of at most `piece` metres.
Waypoints cut_into_pieces(const Waypoints& w, double piece) {
  Waypoints out;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (i > 0) {
      const int n = static_cast<int>(std::ceil(distance(w[i - 1], w[i]) / piece));
      for (int k = 1; k < n; ++k) out.push_back(w[i - 1] + (static_cast<double>(k) / n) * (w[i] - w[i - 1]));
    }
    out.push_back(w[i]);
  }
  return out;
}

double level_length(const std::vector<Vec3>& p) {
  double len = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) len += distance(p[i - 1], p[i]);
  return len;
}

}  // namespace

TEST_CASE("hover power is momentum theory's ideal power over figure of merit and efficiency", "[energy]") {
  const VehicleProfile p = iris();
  const PowerModel m(p);
  const double weight = p.mass_kg * 9.80665;
  const double ideal = weight * std::sqrt(weight / (2.0 * p.air_density_kg_m3 * p.rotor_disc_area_m2));
  CHECK(m.ideal_hover_w() == Approx(ideal).epsilon(1e-12));
  CHECK(m.hover_w() == Approx(ideal / (p.figure_of_merit * p.motor_esc_efficiency)).epsilon(1e-12));
  // Di Franco & Buttazzo measured 221.28 W hovering with the Iris.
  CHECK(m.hover_w() == Approx(221.28).epsilon(0.005));
  // 60 s of hover, integrated in 1 ms steps, costs 60 x hover power.
  double e = 0.0;
  for (int i = 0; i < 60000; ++i) e += m.power_w({}) * 1e-3;
  CHECK(e == Approx(60.0 * m.hover_w()).epsilon(1e-9));
  CHECK(hover_energy_j(m, 60.0) == Approx(e).epsilon(1e-9));
  // A heavier vehicle needs more: P grows as m^1.5.
  VehicleProfile heavy = p;
  heavy.mass_kg *= 2.0;
  CHECK(PowerModel(heavy).ideal_hover_w() == Approx(m.ideal_hover_w() * std::pow(2.0, 1.5)));
}

TEST_CASE("the Iris power curve follows Di Franco and Buttazzo's measured polynomial", "[energy]") {
  const PowerModel m(iris());
  auto measured = [](double v) {
    return 0.003684 * std::pow(v, 4) + 0.02254 * std::pow(v, 3) - 0.6962 * v * v + 0.3298 * v + 221.28;
  };
  for (double v = 0.0; v <= 15.0; v += 0.5) CHECK(std::fabs(m.level_w(v) - measured(v)) < 8.0);
  // Their climb at 2.09 m/s about 249 W; descent at 1.28 m/s about 212.5 W.
  CHECK(m.power_w({0.0, 2.09, 0.0, 0.0}) == Approx(249.0).margin(3.0));
  CHECK(m.power_w({0.0, -1.28, 0.0, 0.0}) == Approx(212.5).margin(8.0));
  CHECK(m.power_w({0.0, -1.28, 0.0, 0.0}) < m.hover_w());
}

TEST_CASE("energy per metre against speed has exactly one minimum", "[energy]") {
  for (const std::string& name : profile_names()) {
    if (find_profile(name)->type != VehicleType::multirotor) continue;  // the plane's drag polar: test_fixed_wing.cpp
    const PowerModel m(*find_profile(name));
    int direction_changes = 0;
    double prev = m.level_w(0.5) / 0.5, prev_slope = -1.0;
    for (double v = 0.75; v <= 25.0; v += 0.25) {
      const double epm = m.level_w(v) / v;
      const double slope = epm - prev;
      if ((slope > 0.0) != (prev_slope > 0.0)) ++direction_changes;
      prev = epm, prev_slope = slope;
    }
    INFO(name);
    CHECK(direction_changes == 1);  // down, then up
    // The golden-section minimum is the sampled one's, and the lowest point.
    const SpeedPoint best = best_range_speed(m, 25.0);
    for (const SpeedPoint& p : energy_per_metre(m, 25.0, 0.05)) CHECK(p.j_per_m >= best.j_per_m - 1e-9);
    const SpeedPoint longest = best_endurance_speed(m, 25.0);
    CHECK(longest.speed_m_s < best.speed_m_s);  // least power comes before least energy per metre
    CHECK(longest.power_w < m.hover_w());
  }
}

TEST_CASE("the combined induced velocity reduces to the closed forms", "[energy]") {
  const PowerModel m(iris());
  // Just off the axes the iteration must agree with the closed forms.
  CHECK(m.power_w({8.0, 1e-9, 0.0, 0.0}) == Approx(m.level_w(8.0)).epsilon(1e-6));
  CHECK(m.power_w({1e-9, 2.0, 0.0, 0.0}) == Approx(m.power_w({0.0, 2.0, 0.0, 0.0})).epsilon(1e-6));
  // Climbing while cruising costs more than cruising.
  CHECK(m.power_w({8.0, 1.0, 0.0, 0.0}) > m.level_w(8.0));
}

TEST_CASE("a speed change integrates like a fine-step simulation", "[energy]") {
  const PowerModel m(iris());
  const Vec3 east{1.0, 0.0, 0.0};
  for (double jerk : {0.0, 4.0}) {
    for (auto [v0, v1, a] : {std::tuple{0.0, 10.0, 3.0}, {10.0, 0.0, 3.0}, {2.0, 3.0, 3.0}, {0.0, 12.0, 1.5}}) {
      // Simulate: jerk towards the acceleration the S-curve needs, in 10 us steps.
      const double dv = std::fabs(v1 - v0), sign = v1 > v0 ? 1.0 : -1.0;
      double tj = 0.0, tc = 0.0;
      if (jerk <= 0.0) tc = dv / a;
      else if (dv >= a * a / jerk) tj = a / jerk, tc = dv / a - tj;
      else tj = std::sqrt(dv / jerk);
      const double total = 2.0 * tj + tc;
      const int steps = static_cast<int>(std::ceil(total / 1e-5));
      const double dt = total / steps;
      double v = v0, e = 0.0;
      for (int i = 0; i < steps; ++i) {
        const double t = (i + 0.5) * dt;
        const double acc = jerk <= 0.0 ? a : t < tj ? jerk * t : t < tj + tc ? a : jerk * (total - t);
        const double acc_signed = sign * acc;
        const double v_mid = v + 0.5 * acc_signed * dt;  // midpoint
        e += m.power_w({v_mid, 0.0, acc_signed, 0.0}) * dt;
        v += acc_signed * dt;
      }
      INFO("jerk " << jerk << " " << v0 << " -> " << v1);
      CHECK(v == Approx(v1).margin(1e-3));
      CHECK(total == Approx(speed_change_time(v0, v1, a, jerk)).epsilon(1e-12));
      CHECK(speed_change_energy_j(m, v0, v1, a, jerk, east) == Approx(e).epsilon(1e-5));
    }
  }
}

TEST_CASE("flying a mission times it exactly as time_mission and costs energy", "[energy]") {
  const VehicleProfile p = iris();
  const SearchArea area = SearchArea::plain(Region::rectangle({300, 100}));
  for (const char* pattern : {"parallel_line", "creeping_line", "spiral_long_edge_first", "sector_search", "expanding_square"}) {
    const Waypoints w = plan(area, pattern, 10);
    const MissionTiming t = time_mission({0, 0}, w, 10, p);
    const FlightFigures f = fly_mission({0, 0}, w, {0, 0}, 10, p);
    INFO(pattern);
    CHECK(f.timing.flight_time_s == t.flight_time_s);  // bit for bit
    CHECK(f.timing.mission_time_s == t.mission_time_s);
    CHECK(f.timing.rtl_time_s == t.rtl_time_s);
    // Mean power lies between the cheapest level flight and a hard climb.
    CHECK(f.mean_power_w() > 150.0);
    CHECK(f.mean_power_w() < 300.0);
    CHECK(f.transit_m == Approx(norm(xy(w.front())) + norm(xy(w.back()))));
  }
}

TEST_CASE("a longer path at the same speed costs more energy", "[energy]") {
  const VehicleProfile p = iris();
  const PowerModel m(p);
  const PathLimits l = path_limits(p, 10);
  double prev = 0.0;
  for (double len : {50.0, 100.0, 200.0, 400.0, 800.0}) {
    const std::vector<Vec3> path = {{0, 0, 25}, {len, 0, 25}};
    const double e = traverse_energy_j(m, path, l);
    CHECK(e > prev);
    prev = e;
  }
  // Same for whole missions: a larger region at the same sweep and speed.
  double prev_mission = 0.0;
  for (double side : {100.0, 200.0, 400.0}) {
    const Waypoints w = plan(SearchArea::plain(Region::rectangle({side, side})), "parallel_line", 10);
    const double e = fly_mission({0, 0}, w, {0, 0}, 10, p).energy_j();
    CHECK(e > prev_mission);
    prev_mission = e;
  }
}

TEST_CASE("the Iris's estimated endurance lies in the published 16-22 minutes' neighbourhood", "[energy]") {
  const VehicleProfile p = iris();
  const PowerModel m(p);
  const double hover_min = p.battery_wh * 3600.0 / m.hover_w() / 60.0;
  double best = 1e300;
  for (double v = 1.0; v <= 12.0; v += 0.5) best = std::min(best, m.level_w(v));
  const double cruise_min = p.battery_wh * 3600.0 / best / 60.0;
  CHECK(hover_min > 14.0);
  CHECK(cruise_min > hover_min);
  CHECK(cruise_min < 22.0);
}

// The pattern between the distances a and b along it, cut points included
// (to its end when b lies beyond it).
static Waypoints pattern_piece(const Waypoints& w, double a, double b) {
  Waypoints out;
  auto add = [&](Vec3 q) {
    if (out.empty() || distance(out.back(), q) > 1e-12) out.push_back(q);
  };
  double along = 0.0;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const double len = distance(w[i], w[i + 1]), next = along + len;
    if (len > 0.0) {
      if (along > a && along < b) add(w[i]);
      if (a >= along && a < next) add(w[i] + ((a - along) / len) * (w[i + 1] - w[i]));
      if (b > along && b <= next) {
        add(w[i] + ((b - along) / len) * (w[i + 1] - w[i]));
        return out;
      }
    }
    along = next;
  }
  if (!w.empty()) add(w.back());
  return out;
}

TEST_CASE("a large battery flies one sortie with today's times", "[energy][sorties]") {
  VehicleProfile p = iris();
  p.battery_wh = 1e6;
  const SearchArea area = SearchArea::plain(Region::rectangle({300, 100}));
  const Waypoints w = plan(area, "parallel_line", 10);
  const MissionTiming t = time_mission({0, 0}, w, 10, p);
  const SortiePlan plan = plan_sorties({{0, 0}, &w, 10, &p, {}, nullptr});
  REQUIRE(plan.sorties.size() == 1);
  CHECK(plan.total_time_s == t.flight_time_s);
  CHECK(plan.flight_time_s == t.flight_time_s);
  CHECK(plan.energy_j == fly_mission({0, 0}, w, {0, 0}, 10, p).energy_j());
  CHECK(plan.sorties[0].waypoints.size() == w.size());
}

TEST_CASE("a small battery splits the mission; every sortie keeps the reserve", "[energy][sorties]") {
  VehicleProfile p = iris();
  p.battery_wh = 30.0;
  p.reserve_pct = 20.0;
  const Ring zone = {{240, 240}, {360, 240}, {360, 360}, {240, 360}};
  const SearchArea area = make_search_area(Region::rectangle({600, 600}), {zone}, 0.0);
  const Waypoints w = route_around(plan(area, "parallel_line", 20), area.keep_out);
  const std::vector<Vec2> bases = {{0, 0}, {600, 600}};
  const SortiePlan sp = plan_sorties({{0, 0}, &w, 10, &p, bases, &area.keep_out});
  const PowerModel model(p);
  const double usable = p.battery_wh * 3600.0 * (1.0 - p.reserve_pct / 100.0);
  REQUIRE(sp.sorties.size() >= 3);
  const double total = level_length(w);
  Waypoints flown;  // the pattern pieces one after the other
  double time = 0.0, energy = 0.0;
  for (std::size_t k = 0; k < sp.sorties.size(); ++k) {
    const Sortie& s = sp.sorties[k];
    INFO("sortie " << k);
    // Its energy, flown again from its own description, stays above the reserve.
    const FlightFigures f = fly_mission(s.takeoff, s.waypoints, s.landing, 10, p, s.legs);
    CHECK(f.energy_j() == Approx(s.flight.energy_j()));
    CHECK(f.energy_j() <= usable);
    // It takes off where the last one landed, lands at a base and resumes
    // the pattern where the last one stopped.
    if (k == 0) CHECK(s.takeoff == Vec2{0, 0});
    else CHECK(s.takeoff == sp.sorties[k - 1].landing);
    CHECK((s.landing == bases[0] || s.landing == bases[1]));
    CHECK(s.pattern_from_m == (k == 0 ? 0.0 : sp.sorties[k - 1].pattern_to_m));
    CHECK(s.pattern_to_m > s.pattern_from_m);
    CHECK(level_length(s.waypoints) == Approx(s.pattern_to_m - s.pattern_from_m).margin(1e-6));
    // A sortie that is not the last used most of its battery: it left at the last point it could.
    if (k + 1 < sp.sorties.size()) CHECK(f.energy_j() > 0.97 * usable);
    // Leaving the pattern anywhere further along (1 cm on, or up to 300 m
    // on) and returning to the nearest base would eat into the reserve.
    if (k + 1 < sp.sorties.size())
      for (double on : {0.01, 1.0, 10.0, 30.0, 100.0, 300.0}) {
        const Waypoints longer = pattern_piece(w, s.pattern_from_m, s.pattern_to_m + on);
        const BaseRoute land = nearest_base(xy(longer.back()), bases, area.keep_out);
        HomeLegs legs_out{s.legs.outbound, land.corners};
        INFO("leaving " << on << " m further along");
        CHECK(fly_mission(s.takeoff, longer, land.base, 10, p, legs_out).energy_j() > usable);
      }
    // No leg enters a no-fly zone: the transits out and back, and its piece.
    std::vector<Vec2> legs = {s.takeoff};
    legs.insert(legs.end(), s.legs.outbound.begin(), s.legs.outbound.end());
    for (const Vec3& q : s.waypoints) legs.push_back(xy(q));
    legs.insert(legs.end(), s.legs.inbound.begin(), s.legs.inbound.end());
    legs.push_back(s.landing);
    for (std::size_t i = 1; i < legs.size(); ++i)
      for (int j = 1; j < 100; ++j) {
        const Vec2 q = legs[i - 1] + (j / 100.0) * (legs[i] - legs[i - 1]);
        CHECK_FALSE(ring_contains(inflate_ring(zone, -1e-3), q));
      }
    for (const Vec3& q : s.waypoints)
      if (flown.empty() || distance(flown.back(), q) > 1e-9) flown.push_back(q);
    time += f.timing.flight_time_s;
    energy += f.energy_j();
  }
  CHECK(sp.sorties.back().pattern_to_m == Approx(total));
  CHECK(sp.total_time_s == Approx(time + p.swap_time_s * static_cast<double>(sp.sorties.size() - 1)));
  CHECK(sp.energy_j == Approx(energy));
  CHECK(sp.transit_m > 0.0);
  // Coverage of the pieces together is at least the single-sortie figure.
  const double single = coverage_figures(area, w, 20).coverage_ratio;
  CHECK(coverage_figures(area, flown, 20).coverage_ratio >= single - 1e-12);
}

TEST_CASE("a dense pattern (a spiral over a polygon in pieces of at most 5 m) splits with every sortie cut where it must be",
          "[energy][sorties]") {
  // Short segments brake less than their total length would (each ramp
  // starts from zero acceleration): a stop lowers speeds further back than
  // braking distance, which a fixed window missed (a sortie 43 J over the
  // reserve, so no sortie at all). The spiral's legs are cut into short
  // pieces (its offsets no longer carry the jitter that made it dense).
  const VehicleProfile p = iris();
  const Ring outer = {{206.751, 0.0},     {248.728, 96.358},   {132.442, 120.737},  {101.251, 203.339},
                      {20.1, 216.918},    {-51.437, 180.781},  {-166.228, 220.122}, {-164.163, 101.645},
                      {-174.578, 32.634}, {-195.976, -36.634}, {-156.113, -96.661}, {-113.981, -150.936},
                      {-48.835, -171.636}, {25.649, -276.798}, {78.122, -156.89},   {181.486, -165.447},
                      {228.143, -88.383}};
  const Ring hole = {{-111.531, -27.883}, {-111.531, 27.883}, {-55.765, 27.883}, {-55.765, -27.883}};
  const Ring zone = {{75.283, -22.306}, {119.896, -22.306}, {119.896, 22.306}, {75.283, 22.306}};
  const SearchArea area = make_search_area(Region(outer, {hole}), {zone}, 0.0);
  const Waypoints w = cut_into_pieces(route_around(plan(area, "spiral_long_edge_first", 20, 30), area.keep_out), 5.0);
  REQUIRE(w.size() > 400);
  const Vec2 home{206.751, 0.0};
  const SortiePlan sp = plan_sorties({home, &w, 8, &p, {}, &area.keep_out});
  INFO(sp.problem);
  REQUIRE(sp.complete);
  REQUIRE(sp.sorties.size() >= 3);
  const double usable = p.battery_wh * 3600.0 * (1.0 - p.reserve_pct / 100.0);
  for (std::size_t k = 0; k < sp.sorties.size(); ++k) {
    const Sortie& s = sp.sorties[k];
    INFO("sortie " << k);
    CHECK(fly_mission(s.takeoff, s.waypoints, s.landing, 8, p, s.legs).energy_j() <= usable);
    if (k + 1 < sp.sorties.size())
      for (double on : {0.01, 1.0, 10.0, 100.0}) {
        const Waypoints longer = pattern_piece(w, s.pattern_from_m, s.pattern_to_m + on);
        const BaseRoute land = nearest_base(xy(longer.back()), {home}, area.keep_out);
        INFO("leaving " << on << " m further along");
        CHECK(fly_mission(s.takeoff, longer, land.base, 8, p, {s.legs.outbound, land.corners}).energy_j() > usable);
      }
  }
  CHECK(sp.sorties.back().pattern_to_m == Approx(level_length(w)));
}

TEST_CASE("a battery that cannot reach the pattern and return leaves the plan incomplete", "[energy][sorties]") {
  VehicleProfile p = iris();
  p.battery_wh = 1.0;
  const SearchArea area = SearchArea::plain(Region::rectangle({300, 100}));
  const Waypoints w = plan(area, "parallel_line", 10);
  const SortiePlan none = plan_sorties({{0, 0}, &w, 10, &p, {}, nullptr});
  CHECK_FALSE(none.complete);
  CHECK(none.sorties.empty());
  CHECK_THAT(none.problem, Catch::Contains("battery too small"));
  // A field whose far end lies beyond a battery's round trip: the sorties
  // that could be flown, then incomplete; each of them kept the reserve.
  p.battery_wh = 12.0;
  const Waypoints far = plan(SearchArea::plain(Region::rectangle({3000, 200})), "parallel_line", 20);
  const SortiePlan part = plan_sorties({{0, 0}, &far, 10, &p, {}, nullptr});
  CHECK_FALSE(part.complete);
  REQUIRE_FALSE(part.sorties.empty());
  for (const Sortie& s : part.sorties) CHECK(s.flight.energy_j() <= PowerModel(p).usable_j());
  CHECK(part.sorties.back().pattern_to_m < level_length(far));
}

namespace {

// A uniform prior on 10 m cells over a w x h field.
ProbabilityGrid uniform_grid(double w, double h) {
  ProbabilityGrid g;
  g.origin = {0, 0};
  g.cell_m = 10;
  g.cols = static_cast<std::size_t>(w / 10);
  g.rows = static_cast<std::size_t>(h / 10);
  g.mass.assign(g.cols * g.rows, 1.0 / static_cast<double>(g.cols * g.rows));
  return g;
}

// The sortie flying at mission-clock time t (the last to take off by then).
std::size_t sortie_at(const SortiePlan& plan, double t, double swap) {
  std::size_t k = 0;
  while (k + 1 < plan.sorties.size() && sortie_start_s(plan, k + 1, swap) <= t) ++k;
  return k;
}

}  // namespace

TEST_CASE("search on the sortie timeline: each sortie's swaps delay its detections, the cells searched stay",
          "[energy][sorties][search]") {
  VehicleProfile p = iris();
  p.battery_wh = 25.0;
  const SearchArea area = SearchArea::plain(Region::rectangle({600, 600}));
  const Waypoints w = plan(area, "parallel_line", 20);
  const Vec2 home{0, 0};
  const SortiePlan sp = plan_sorties({home, &w, 10, &p, {}, nullptr});
  REQUIRE(sp.complete);
  REQUIRE(sp.sorties.size() >= 3);
  const TimedPath single = time_search_path(home, w, 10, p);
  const FlightConditions at{10, &p, nullptr};
  const TimedPath timeline = time_sortie_search(fly(home, w, home, at), sp, at);
  // The single flight's trajectory (a vertex more at each cut), timed by the
  // sorties: it ends when the last sortie reaches its last waypoint.
  CHECK(timeline.length() == Approx(single.length()).epsilon(1e-12));
  CHECK(timeline.segments() >= single.segments());
  const Sortie& last = sp.sorties.back();
  CHECK(timeline.end_time() ==
        Approx(sortie_start_s(sp, sp.sorties.size() - 1, p.swap_time_s) + last.flight.timing.mission_time_s));
  CHECK(timeline.end_time() >= single.end_time() + p.swap_time_s * static_cast<double>(sp.sorties.size() - 1));
  for (std::size_t i = 1; i < timeline.t.size(); ++i) CHECK(timeline.t[i] >= timeline.t[i - 1]);

  const ProbabilityGrid grid = uniform_grid(600, 600);
  for (double pd : {1.0, 0.6}) {
    INFO("pd " << pd);
    DetectionModel model;
    model.width_m = 20;
    model.pd = pd;
    const SearchFigures a = evaluate_search(grid, single, model, 1.0, 50);
    const SearchFigures b = evaluate_search(grid, timeline, model, 1.0, 50);
    // The same cells, the same passes (a pass across a cut is one pass):
    // the same final POS; later times.
    CHECK(b.pos == Approx(a.pos).epsilon(1e-12));
    REQUIRE(a.t_pos50_s);
    REQUIRE(b.t_pos50_s);
    CHECK(*b.t_pos50_s >= *a.t_pos50_s + p.swap_time_s * static_cast<double>(sortie_at(sp, *b.t_pos50_s, p.swap_time_s)));
    CHECK(*b.t_pos50_s > *a.t_pos50_s);  // half the field lies beyond the first battery
    if (a.t_pos90_s) {
      REQUIRE(b.t_pos90_s);
      CHECK(*b.t_pos90_s >= *a.t_pos90_s + p.swap_time_s * static_cast<double>(sortie_at(sp, *b.t_pos90_s, p.swap_time_s)));
    }
    CHECK(*b.etd_s > *a.etd_s);
    // The curve follows the timeline up to its end, at the same POS.
    REQUIRE(b.curve.size() >= 2);
    CHECK(b.curve.back().time_s == Approx(timeline.end_time()));
    CHECK(b.curve.back().pos == Approx(a.pos).epsilon(1e-12));
    for (std::size_t i = 1; i < b.curve.size(); ++i) CHECK(b.curve[i].time_s >= b.curve[i - 1].time_s);
  }
  // Each target, alone: found at the same point of the pattern, so at least
  // k swaps later in sortie k (and the flights before it).
  DetectionModel model;
  model.width_m = 20;
  std::size_t latest = 0, found = 0;
  for (double x = 15; x < 600; x += 47)
    for (double y = 12; y < 600; y += 53) {
      Rng ra(7), rb(7);
      const TargetFigures fa = find_targets({{x, y}}, single, model, ra);
      const TargetFigures fb = find_targets({{x, y}}, timeline, model, rb);
      INFO("target " << x << ", " << y);
      REQUIRE(fa.found == fb.found);
      if (fa.found == 0) continue;
      ++found;
      const std::size_t k = sortie_at(sp, fb.times_s[0], p.swap_time_s);
      latest = std::max(latest, k);
      CHECK(fb.times_s[0] >= fa.times_s[0] + p.swap_time_s * static_cast<double>(k));
      if (k == 0) CHECK(fb.times_s[0] == Approx(fa.times_s[0]).epsilon(1e-9));
    }
  CHECK(found > 100);
  CHECK(latest + 1 == sp.sorties.size());
}

TEST_CASE("search with a battery that suffices: the single flight's figures exactly", "[energy][sorties][search]") {
  VehicleProfile p = iris();
  p.battery_wh = 1e6;
  const SearchArea area = SearchArea::plain(Region::rectangle({600, 600}));
  const Waypoints w = plan(area, "parallel_line", 20);
  const SortiePlan sp = plan_sorties({{0, 0}, &w, 10, &p, {}, nullptr});
  REQUIRE(sp.sorties.size() == 1);
  const TimedPath single = time_search_path({0, 0}, w, 10, p);
  const FlightConditions at{10, &p, nullptr};
  const TimedPath timeline = time_sortie_search(fly({0, 0}, w, {0, 0}, at), sp, at);
  CHECK(timeline.t == single.t);
  CHECK(timeline.s == single.s);
  const ProbabilityGrid grid = uniform_grid(600, 600);
  DetectionModel model;
  model.width_m = 20;
  model.pd = 0.7;
  const SearchFigures a = evaluate_search(grid, single, model, 1.0);
  const SearchFigures b = evaluate_search(grid, timeline, model, 1.0);
  CHECK(b.pos == a.pos);
  CHECK(b.t_pos50_s == a.t_pos50_s);
  CHECK(b.t_pos90_s == a.t_pos90_s);
  CHECK(b.etd_s == a.etd_s);
}
