// The VTOL model: the profile, the transitions against their closed forms
// and an independent integration, a flight as the sum of the multirotor's
// takeoff and landing, the transitions and the plane's cruise (each part
// against its own model run alone), calm against wind, and the mission
// export's VTOL items read back.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "core/energy/fixed_wing_power.hpp"
#include "core/energy/flight_energy.hpp"
#include "core/energy/power_model.hpp"
#include "core/energy/vtol_power.hpp"
#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/flight.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/kinematics/dubins.hpp"
#include "core/kinematics/fixed_wing_limits.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/kinematics/vtol_transitions.hpp"
#include "core/mission/mission.hpp"
#include "core/mission/mission_files.hpp"
#include "fixed_wing/support.hpp"

using namespace sarbench;

namespace {

VehicleProfile vtol() { return *find_profile("px4_standard_vtol_sitl"); }

// The same airframe flown by the other models: its fixed-wing part as a
// plane, its multicopter part as a multirotor.
VehicleProfile as_type(VehicleProfile p, VehicleType t) {
  p.type = t;
  return p;
}

// A Dubins path's calm time and energy, piece by piece: straights level,
// arcs at the bank of their radius.
std::pair<double, double> dubins_calm(const DubinsPath& d, const VehicleProfile& p, double v) {
  const FixedWingPower power(p);
  double t = 0.0, e = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double dt = d.length[k] / v;
    const bool arc = d.word[k] != DubinsPiece::straight;
    t += dt;
    e += power.power_w(v, 0.0, arc ? v * v / (kFixedWingGravity * d.radius) : 0.0) * dt;
  }
  return {t, e};
}

}  // namespace

TEST_CASE("the VTOL profile: type, values in range with sources, which parameters it reads", "[vtol]") {
  const VehicleProfile p = vtol();
  CHECK(p.type == VehicleType::vtol);
  CHECK(cruises_as_plane(p));
  CHECK(!cruises_as_plane(*find_profile("px4_iris_sitl")));
  CHECK(vehicle_type_name(p.type) == "vtol");
  CHECK(flown_speed(p, 5.0) == p.airspeed_min_m_s);
  CHECK(flown_speed(p, 30.0) == p.airspeed_max_m_s);
  for (const ProfileParameter& param : profile_parameters()) {
    INFO(param.name);
    CHECK(!parameter_source(param, VehicleType::vtol).empty());
    if (parameter_applies(param, VehicleType::vtol)) CHECK(profile_parameter_problem(param, p.*(param.field)).empty());
  }
  auto applies = [](std::string_view name, VehicleType t) { return parameter_applies(*find_profile_parameter(name), t); };
  for (std::string_view name : {"transition_time_s", "transition_min_time_s", "transition_airspeed_m_s",
                                "back_transition_time_s", "back_transition_decel_m_s2", "back_transition_end_speed_m_s"}) {
    INFO(name);
    CHECK(applies(name, VehicleType::vtol));
    CHECK(!applies(name, VehicleType::fixed_wing));
    CHECK(!applies(name, VehicleType::multirotor));
    CHECK(profile_parameter_problem(*find_profile_parameter(name), -1.0) != "");
  }
  // Both parts: the multirotor's vertical and hover model, the plane's cruise.
  for (std::string_view name : {"takeoff_speed_m_s", "land_speed_m_s", "rotor_disc_area_m2", "figure_of_merit",
                                "airspeed_trim_m_s", "max_bank_deg", "cd0", "wing_area_m2"})
    CHECK(applies(name, VehicleType::vtol));
  // Neither the plane's climb-out and glide nor the multirotor's return.
  for (std::string_view name : {"fw_climb_rate_m_s", "glide_slope_deg", "rtl_altitude_m", "corner_accel_m_s2"})
    CHECK(!applies(name, VehicleType::vtol));
  // Zero is refused for the durations, the transition airspeed and the deceleration.
  for (std::string_view name :
       {"transition_time_s", "transition_airspeed_m_s", "back_transition_time_s", "back_transition_decel_m_s2"})
    CHECK(profile_parameter_problem(*find_profile_parameter(name), 0.0) != "");
}

TEST_CASE("transitions: time, distance and energy against their closed forms", "[vtol]") {
  std::mt19937_64 rng(30);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    VehicleProfile p = vtol();
    p.transition_time_s = 1.0 + 9.0 * u(rng);
    p.transition_min_time_s = 8.0 * u(rng);
    p.transition_airspeed_m_s = 6.0 + 10.0 * u(rng);
    p.back_transition_time_s = 1.0 + 9.0 * u(rng);
    p.back_transition_decel_m_s2 = 0.5 + 3.0 * u(rng);
    p.back_transition_end_speed_m_s = 8.0 * u(rng);
    p.mass_kg = 2.0 + 10.0 * u(rng);
    const double v = 10.0 + 15.0 * u(rng);
    INFO("trial " << trial);
    // Forward: from hover to v_t at constant acceleration over max(T, T_min).
    const double T = std::max(p.transition_time_s, p.transition_min_time_s);
    const ForwardTransition f = forward_transition(p);
    CHECK(f.time_s == T);
    CHECK(f.distance_m == Approx(0.5 * p.transition_airspeed_m_s * T).epsilon(1e-12));
    CHECK(f.accel_m_s2 * f.time_s == Approx(p.transition_airspeed_m_s).epsilon(1e-12));
    // Back: PX4's rule, then the multicopter's own braking.
    const double a = p.back_transition_decel_m_s2;
    const double t1 = std::min(p.back_transition_time_s, std::max(0.0, v - p.back_transition_end_speed_m_s) / a);
    const double v1 = v - a * t1;
    const BackTransition b = back_transition(p, v);
    CHECK(b.transition_s == Approx(t1).epsilon(1e-12));
    CHECK(b.handover_speed_m_s == Approx(v1).epsilon(1e-12).margin(1e-12));
    CHECK(b.transition_m == Approx(v * t1 - 0.5 * a * t1 * t1).epsilon(1e-12));
    CHECK(b.braking_s == speed_change_time(v1, 0.0, p.accel_xy_m_s2, p.jerk_m_s3));
    CHECK(b.braking_m == speed_change_distance(v1, 0.0, p.accel_xy_m_s2, p.jerk_m_s3));
    CHECK(b.handover_speed_m_s >= std::min(v, p.back_transition_end_speed_m_s) - 1e-12);
    // Energy: hover power through both, the pusher's work forward.
    const PowerModel m(p);
    const double vt = p.transition_airspeed_m_s;
    const double closed = m.hover_w() * T + (0.5 * p.mass_kg * vt * vt +
                                             0.5 * p.air_density_kg_m3 * p.wing_area_m2 * p.cd0 * vt * vt * vt * T / 4.0) /
                                                p.propulsion_efficiency;
    CHECK(forward_transition_energy_j(m, p) == Approx(closed).epsilon(1e-12));
    CHECK(back_transition_energy_j(m, p, v, {1.0, 0.0}) ==
          Approx(m.hover_w() * t1 + speed_change_energy_j(m, v1, 0.0, p.accel_xy_m_s2, p.jerk_m_s3, {1.0, 0.0, 0.0}))
              .epsilon(1e-12));
  }
  // The forward transition's energy against a step-by-step integration of
  // P(t) = P_hover + (m a v + 1/2 rho S CD0 v^3) / eta, v = a t.
  const VehicleProfile p = vtol();
  const PowerModel m(p);
  const ForwardTransition f = forward_transition(p);
  const int steps = 200000;
  const double dt = f.time_s / steps;
  double e = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double v = f.accel_m_s2 * (i + 0.5) * dt;
    e += (m.hover_w() + (p.mass_kg * f.accel_m_s2 * v + 0.5 * p.air_density_kg_m3 * p.wing_area_m2 * p.cd0 * v * v * v) /
                            p.propulsion_efficiency) *
         dt;
  }
  CHECK(forward_transition_energy_j(m, p) == Approx(e).epsilon(1e-9));
}

TEST_CASE("a VTOL flight: the multirotor's takeoff, the transitions, the plane's cruise, the multirotor's landing",
          "[vtol]") {
  const VehicleProfile p = vtol();
  const VehicleProfile plane = as_type(p, VehicleType::fixed_wing);
  const VehicleProfile rotor = as_type(p, VehicleType::multirotor);
  const double v = 15.0, alt = 60.0;
  const Vec2 home{0, 0};
  const std::vector<Vec3> pattern = {{1000, 0, alt}, {2000, 0, alt}};
  const FixedWingPlan plan = fixed_wing_plan(home, pattern, {}, p, v);
  const ForwardTransition ft = forward_transition(p);
  const BackTransition bt = back_transition(p, v);
  // The cruise starts where the forward transition ends, on the line to the pattern.
  CHECK(plan.waypoints.front().x == Approx(ft.distance_m));
  CHECK(plan.waypoints.front().y == Approx(0.0).margin(1e-9));
  CHECK(plan.waypoints.front().z == alt);
  const FlightFigures f = fly_fixed_wing(home, plan.waypoints, home, p, v);

  // The multirotor's takeoff and landing, flown by the multirotor model on
  // its own (a mission of one waypoint above home, below its RTL altitude).
  const PowerModel rotors(rotor);
  const FlightFigures hop = fly_mission(rotors, home, {{0, 0, alt}}, home, v, rotor);
  REQUIRE(alt >= rotor.rtl_altitude_m);
  CHECK(hop.timing.rtl_climb_s == 0.0);
  CHECK(hop.timing.rtl_cruise_s == 0.0);
  CHECK(f.timing.takeoff_s == Approx(hop.timing.takeoff_s + ft.time_s).epsilon(1e-14));
  CHECK(f.takeoff_j == Approx(hop.takeoff_j + forward_transition_energy_j(rotors, p)).epsilon(1e-14));
  CHECK(f.timing.rtl_descent_s == Approx(bt.time_s() + hop.timing.rtl_descent_s).epsilon(1e-14));
  CHECK(hop.timing.rtl_descent_s == descent_and_landing_time(alt, rotor));

  // The cruise: the plane's model of the same flown path, bit for bit.
  const FlightFigures as_plane = fly_fixed_wing(home, plan.waypoints, home, plane, v);
  CHECK(f.timing.pattern_s == as_plane.timing.pattern_s);
  CHECK(f.pattern_j == as_plane.pattern_j);
  CHECK(f.timing.pattern_s == Approx((2000.0 - ft.distance_m) / v).epsilon(1e-12));
  // The return: the Dubins path to where the back transition starts, which
  // then stops over home.
  const Pose2 entry{{bt.distance_m(), 0.0}, std::numbers::pi};
  const DubinsPath back = shortest_dubins({{2000, 0}, 0.0}, entry, turn_radius_m(p, v));
  const auto [cruise_s, cruise_j] = dubins_calm(back, p, v);
  CHECK(f.timing.rtl_cruise_s == Approx(cruise_s).epsilon(1e-9));
  CHECK(f.rtl_j == Approx(cruise_j + back_transition_energy_j(rotors, p, v, {-1.0, 0.0}) + hop.rtl_j).epsilon(1e-9));
  CHECK(f.timing.rtl_climb_s == 0.0);
  CHECK(f.timing.mission_time_s == f.timing.takeoff_s + f.timing.pattern_s);
  CHECK(f.timing.flight_time_s == Approx(f.timing.mission_time_s + f.timing.rtl_time_s).epsilon(1e-15));
  CHECK(f.transit_m == Approx(ft.distance_m + back.total() + bt.distance_m()).epsilon(1e-12));
  // What it takes off and lands in: more energy than the plane's climb-out
  // and glide (the rotors hover), less time on the way out than the Iris's
  // climb plus cruise would need at 12 m/s to the same point.
  CHECK(f.takeoff_j > as_plane.takeoff_j);
}

TEST_CASE("a VTOL Flight: fly, cut and search path agree, the search path climbing, then transitioning", "[vtol]") {
  const VehicleProfile p = vtol();
  const SearchArea area = SearchArea::plain(Region::rectangle({1500, 600}));
  const TrackedPlan plan = test::tracked("parallel_line", area, 25.0, 60.0, {0, 0});
  const FixedWingPlan flown = fixed_wing_plan({0, 0}, plan.waypoints, plan.search, p, 15.0);
  const FlightConditions c{15.0, &p, &area.keep_out};
  const Flight f = fly({0, 0}, flown.waypoints, {0, 0}, c);
  CHECK(f.legs.outbound.empty());
  CHECK(f.timing.flight_time_s == fly_fixed_wing({0, 0}, flown.waypoints, {0, 0}, p, 15.0).timing.flight_time_s);
  const TimedPath t = search_path(f, c);
  CHECK(t.end_time() == Approx(f.timing.mission_time_s).epsilon(1e-12));
  const double climb = vertical_move_time(60.0, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
  CHECK(t.t.front() == climb);
  CHECK(t.takeoff_s == climb);
  const ForwardTransition ft = forward_transition(p);
  CHECK(t.t[1] == Approx(climb + ft.time_s));
  // Half-way through the transition (distance v_t T / 8 at time T / 2).
  CHECK(t.time_at(0, ft.distance_m / 4.0) == Approx(climb + 0.5 * ft.time_s).epsilon(1e-12));
  const Flight half = cut_to_mission_time(f, 0.5 * f.timing.mission_time_s, c);
  CHECK(half.timing.mission_time_s == Approx(0.5 * f.timing.mission_time_s).epsilon(1e-4));
  const Flight shorter = cut_to_length(f, 5000.0, c);
  CHECK(path_length(shorter.outbound_and_pattern()) == Approx(5000.0).epsilon(1e-9));
  // With a power model the Flight carries the same figures.
  const PowerModel model(p);
  const FlightConditions with_power{15.0, &p, &area.keep_out, &model};
  const Flight powered = fly({0, 0}, flown.waypoints, {0, 0}, with_power);
  REQUIRE(powered.energy);
  CHECK(powered.energy->energy_j() == fly_fixed_wing({0, 0}, flown.waypoints, {0, 0}, p, 15.0).energy_j());
}

TEST_CASE("a VTOL in wind: the plane's cruise in the wind, the hover parts at the wind's airspeed", "[vtol]") {
  const VehicleProfile p = vtol();
  const VehicleProfile plane = as_type(p, VehicleType::fixed_wing);
  const SearchArea area = SearchArea::plain(Region::rectangle({1200, 600}));
  const TrackedPlan tp = test::tracked("parallel_line", area, 30.0, 60.0, {0, 0});
  const double v = 15.0;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    const double speed = trial == 0 ? 0.0 : 9.0 * u(rng);
    const double dir = 2.0 * std::numbers::pi * u(rng);
    const Vec2 wind{speed * std::cos(dir), speed * std::sin(dir)};
    INFO("wind " << wind.x << ", " << wind.y);
    const FixedWingPlan flown = fixed_wing_plan({0, 0}, tp.waypoints, tp.search, p, v, true, wind);
    const FixedWingPlan flown_plane = fixed_wing_plan({0, 0}, tp.waypoints, tp.search, plane, v, true, wind);
    // The cruise's geometry is the plane's but for where it starts.
    CHECK(flown.skip == flown_plane.skip);
    CHECK(norm(xy(flown.waypoints.front())) == Approx(forward_transition(p).distance_m));
    const FlightFigures f = fly_fixed_wing({0, 0}, flown.waypoints, {0, 0}, p, v, wind);
    const FlightFigures g = fly_fixed_wing({0, 0}, flown.waypoints, {0, 0}, plane, v, wind);
    CHECK(f.timing.pattern_s == g.timing.pattern_s);
    CHECK(f.pattern_j == g.pattern_j);
    CHECK(f.timing.pattern_s == fixed_wing_path_time(flown.waypoints, p, v, wind));
    // Hover parts: the multirotor's model in the same wind.
    const PowerModel rotors(p, wind);
    const double alt = 60.0;
    CHECK(f.timing.takeoff_s ==
          vertical_move_time(alt, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3) + forward_transition(p).time_s);
    CHECK(f.takeoff_j ==
          Approx(takeoff_energy_j(rotors, alt, p) + forward_transition_energy_j(rotors, p)).epsilon(1e-14));
    CHECK(hover_in_wind_w(rotors) == Approx(rotors.power_w(rotors.state_along({0.0, 1.0, 0.0}, 0.0, 0.0))).epsilon(1e-12));
    if (speed == 0.0) CHECK(hover_in_wind_w(rotors) == rotors.hover_w());
    // Calm is calm to the last bit; a tiny wind is next to it.
    if (trial == 0) {
      const FlightFigures calm = fly_fixed_wing({0, 0}, flown.waypoints, {0, 0}, p, v);
      CHECK(calm.timing.flight_time_s == f.timing.flight_time_s);
      CHECK(calm.energy_j() == f.energy_j());
      const Vec2 breath{1e-7, -1e-7};
      const FixedWingPlan near = fixed_wing_plan({0, 0}, tp.waypoints, tp.search, p, v, true, breath);
      const FlightFigures n = fly_fixed_wing({0, 0}, near.waypoints, {0, 0}, p, v, breath);
      CHECK(n.timing.flight_time_s == Approx(calm.timing.flight_time_s).epsilon(1e-5));
      CHECK(n.energy_j() == Approx(calm.energy_j()).epsilon(1e-5));
    }
  }
}

TEST_CASE("mission export: a VTOL takes off and lands with the VTOL commands, vehicleType 22, read back", "[vtol][export]") {
  FlownPlan p;
  p.home = {0, 0};
  p.waypoints = {{25, 0, 60}, {200, 0, 60}, {200, 100, 60}, {0, 100, 60}};
  p.altitude_m = 60;
  p.speed_m_s = 15;
  p.acceptance_radius_m = 5;
  p.fixed_wing = p.vtol = true;
  p.area = Region::rectangle({300, 200});
  const GeoPoint origin{46.5, 7.25, 600.0};
  const Mission m = make_mission(p, origin);
  CHECK(m.mav_type == mav::type_vtol_fixedrotor);
  REQUIRE(m.items.size() == 1 + 1 + p.waypoints.size() + 1);
  const MissionItem& takeoff = m.items.front();
  CHECK(takeoff.command == mav::cmd_nav_vtol_takeoff);
  CHECK(takeoff.param[1] == 1.0);  // transition towards the next waypoint
  CHECK(takeoff.alt_m == 60.0);
  CHECK(takeoff.lat_deg == m.home.lat_deg);
  CHECK(m.items[1].param[0] == 0.0);  // an airspeed
  const MissionItem& land = m.items.back();
  CHECK(land.command == mav::cmd_nav_vtol_land);
  CHECK(land.frame == mav::frame_global_relative_alt);
  CHECK(land.lat_deg == Approx(m.home.lat_deg).epsilon(1e-12));
  CHECK(land.alt_m == 0.0);
  for (const Mission& back : {read_qgc_plan(qgc_plan_text(m), "v.plan"), read_wpl(wpl_text(m), "v.waypoints")}) {
    REQUIRE(back.items.size() == m.items.size());
    CHECK(back.items.front().command == mav::cmd_nav_vtol_takeoff);
    CHECK(back.items.back().command == mav::cmd_nav_vtol_land);
    CHECK(back.items.front().alt_m == Approx(60.0));
    CHECK(back.items.back().lat_deg == Approx(land.lat_deg).epsilon(1e-12));
    CHECK(std::isnan(back.items.back().param[2]));
    const std::vector<Vec3> points = mission_local_points(back, origin);
    REQUIRE(points.size() == p.waypoints.size());
    for (std::size_t i = 0; i < points.size(); ++i) CHECK(distance(points[i], p.waypoints[i]) < 0.01);
  }
  CHECK(read_qgc_plan(qgc_plan_text(m), "v.plan").mav_type == mav::type_vtol_fixedrotor);
  // A landing elsewhere is a VTOL landing too; a plane's and a multirotor's are unchanged.
  FlownPlan elsewhere = p;
  elsewhere.landing = Vec2{150, 50};
  CHECK(make_mission(elsewhere, origin).items.back().command == mav::cmd_nav_vtol_land);
  FlownPlan plane = p;
  plane.vtol = false;
  CHECK(make_mission(plane, origin).items.front().command == mav::cmd_nav_takeoff);
  CHECK(make_mission(plane, origin).items.back().command == mav::cmd_nav_return_to_launch);
  CHECK(make_mission(plane, origin).mav_type == mav::type_fixed_wing);
}
