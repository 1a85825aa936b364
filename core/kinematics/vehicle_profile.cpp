#include "core/kinematics/vehicle_profile.hpp"

#include <array>
#include <sstream>
#include <utility>

namespace sarbench {

namespace {

// px4_iris_sitl: PX4 v1.11 multicopter defaults (the thesis flew PX4 SITL
// with the Iris model and default parameters) plus the thesis's RTL altitude.
// Only landing_time_s is calibrated: it is the one figure PX4's parameters do
// not give, set so the return overhead matches the ~43 s of Table 6.4.
//
// The energy figures are for an Iris-class quadrotor. The mass is the PX4
// SITL Iris's; hover power is Di Franco & Buttazzo's measured 221 W for the
// Iris, which fixes the motor/ESC efficiency given the figure of merit; the
// drag area is the least-squares fit of the model to their measured power
// polynomial over 0-15 m/s (the fit stays within 7 W of it; climb at
// 2.09 m/s then costs 249 W as they measured).
constexpr ParameterRange kAtLeastZero{0.0, true};
constexpr ParameterRange kFraction{0.0, false, 1.0, true};
constexpr ParameterRange kBank{0.0, false, 60.0, true};
constexpr ParameterRange kSlope{0.0, false, 20.0, true};
using A = ProfileParameter::Applies;
// The fixed-wing values (the last twelve): PX4's fixed-wing defaults (its
// parameter reference, src/modules/fw_pos_control and fw_att_control
// params) as the PX4 SITL plane (airframe 1030_gazebo-classic_plane)
// overrides them, and the Gazebo plane model (PX4-SITL_gazebo-classic
// models/plane/plane.sdf). The drag polar's coefficients and the battery
// are assumptions for a small electric airframe of that size, named as such.
// The VTOL's transition parameters (the last six) are PX4's VTOL defaults
// (vtol_att_control's parameters), which the standard VTOL airframe keeps.
const std::array<ProfileParameter, 45> kParameters = {{
    {"max_speed_xy_m_s", "m/s", "MPC_XY_VEL_MAX (12)", &VehicleProfile::max_speed_xy_m_s},
    {"accel_xy_m_s2", "m/s^2", "MPC_ACC_HOR (3)", &VehicleProfile::accel_xy_m_s2},
    {"jerk_m_s3", "m/s^3", "MPC_JERK_AUTO (4)", &VehicleProfile::jerk_m_s3, kAtLeastZero},
    {"corner_accel_m_s2", "m/s^2", "MPC_XY_TRAJ_P x MPC_ACC_HOR (0.5 x 3); acceptance_radius model",
     &VehicleProfile::corner_accel_m_s2},
    {"acceptance_radius_m", "m", "NAV_ACC_RAD (2); acceptance_radius model", &VehicleProfile::acceptance_radius_m},
    {"takeoff_speed_m_s", "m/s", "MPC_TKO_SPEED (1.5)", &VehicleProfile::takeoff_speed_m_s},
    {"climb_speed_m_s", "m/s", "MPC_Z_VEL_MAX_UP (3)", &VehicleProfile::climb_speed_m_s},
    {"descent_speed_m_s", "m/s", "MPC_Z_VEL_MAX_DN (1)", &VehicleProfile::descent_speed_m_s},
    {"accel_up_m_s2", "m/s^2", "MPC_ACC_UP_MAX (4)", &VehicleProfile::accel_up_m_s2},
    {"accel_down_m_s2", "m/s^2", "MPC_ACC_DOWN_MAX (3)", &VehicleProfile::accel_down_m_s2},
    {"land_speed_m_s", "m/s", "MPC_LAND_SPEED (0.7)", &VehicleProfile::land_speed_m_s},
    {"land_slowdown_alt_high_m", "m", "MPC_LAND_ALT1 (10)", &VehicleProfile::land_slowdown_alt_high_m, kAtLeastZero},
    {"land_slowdown_alt_low_m", "m", "MPC_LAND_ALT2 (5)", &VehicleProfile::land_slowdown_alt_low_m, kAtLeastZero},
    {"landing_time_s", "s",
     "land detector (LNDMC_TRIG_TIME) and auto-disarm (COM_DISARM_LAND); calibrated to 5 s from Table 6.4",
     &VehicleProfile::landing_time_s, kAtLeastZero},
    {"rtl_speed_m_s", "m/s", "MPC_XY_CRUISE (5): PX4 returns at cruise speed", &VehicleProfile::rtl_speed_m_s},
    {"rtl_altitude_m", "m", "RTL_RETURN_ALT (30 in the thesis's runs)", &VehicleProfile::rtl_altitude_m},
    {"mass_kg", "kg", "PX4 SITL Iris model (1.5 kg; a 3DR Iris+ with battery is about 1.28 kg)", &VehicleProfile::mass_kg},
    {"rotor_disc_area_m2", "m^2", "4 x 10-inch propellers: 4 x pi x 0.127^2 (about 0.051 m^2 each)",
     &VehicleProfile::rotor_disc_area_m2},
    {"air_density_kg_m3", "kg/m^3", "ISA sea level", &VehicleProfile::air_density_kg_m3},
    {"figure_of_merit", "", "assumed for small propellers (ideal / actual hover power, 0.5-0.7); splits hover power into induced and profile",
     &VehicleProfile::figure_of_merit, kFraction},
    {"motor_esc_efficiency", "", "calibrated: momentum-theory hover power / figure of merit = 221.3 W, Di Franco & Buttazzo's measured Iris hover",
     &VehicleProfile::motor_esc_efficiency, kFraction},
    {"blade_tip_speed_m_s", "m/s", "10-inch propeller at about 6000 rpm in hover", &VehicleProfile::blade_tip_speed_m_s},
    {"drag_area_m2", "m^2", "fitted to Di Franco & Buttazzo's Iris power polynomial, 0-15 m/s (least squares)",
     &VehicleProfile::drag_area_m2, kAtLeastZero},
    {"battery_wh", "Wh", "3S 5100 mAh LiPo x 11.1 V nominal (Iris+)", &VehicleProfile::battery_wh},
    {"reserve_pct", "%", "PX4 BAT_LOW_THR (0.15): land before the low-battery warning", &VehicleProfile::reserve_pct,
     {0.0, true, 100.0, false}},
    {"swap_time_s", "s", "assumed: land, change the battery, arm and take off again", &VehicleProfile::swap_time_s,
     kAtLeastZero},
    {"min_clearance_m", "m", "assumed: the least height above the terrain a flight may pass (status `terrain` below it)",
     &VehicleProfile::min_clearance_m, kAtLeastZero},
    {"airspeed_min_m_s", "m/s", "FW_AIRSPD_MIN (PX4 default 10; the SITL plane keeps it)",
     &VehicleProfile::airspeed_min_m_s, {}, A::fixed_wing},
    {"airspeed_trim_m_s", "m/s", "FW_AIRSPD_TRIM (PX4 default 15; the SITL plane keeps it)",
     &VehicleProfile::airspeed_trim_m_s, {}, A::fixed_wing},
    {"airspeed_max_m_s", "m/s", "FW_AIRSPD_MAX (PX4 default 20; the SITL plane keeps it)",
     &VehicleProfile::airspeed_max_m_s, {}, A::fixed_wing},
    {"max_bank_deg", "deg", "FW_R_LIM (PX4 default 50): the roll limit; turn radius v^2 / (g tan(bank))",
     &VehicleProfile::max_bank_deg, kBank, A::fixed_wing,
     "a bank angle in degrees, at most 60 (a 2 g turn); PX4's FW_R_LIM defaults to 50"},
    {"fw_climb_rate_m_s", "m/s", "FW_T_CLMB_MAX (8 in PX4's SITL plane airframe 1030; PX4 default 5)",
     &VehicleProfile::fw_climb_rate_m_s, {}, A::fixed_wing},
    {"fw_sink_rate_max_m_s", "m/s", "FW_T_SINK_MAX (2.7 in PX4's SITL plane airframe 1030; PX4 default 5)",
     &VehicleProfile::fw_sink_rate_max_m_s, {}, A::fixed_wing},
    {"glide_slope_deg", "deg", "FW_LND_ANG (8 in PX4's SITL plane airframe 1030): the landing approach's slope",
     &VehicleProfile::glide_slope_deg, kSlope, A::fixed_wing},
    {"wing_area_m2", "m^2", "PX4 SITL Gazebo plane model: two LiftDrag wings of 0.12 m^2 (plane.sdf)",
     &VehicleProfile::wing_area_m2, {}, A::fixed_wing},
    {"wing_span_m", "m", "assumed from plane.sdf: the wings' centres of pressure at +-0.3 m taken as mid-semispan (aspect ratio 6)",
     &VehicleProfile::wing_span_m, {}, A::fixed_wing},
    {"cd0", "", "assumed: zero-lift drag coefficient of a small UAV airframe (0.02-0.04)", &VehicleProfile::cd0, {}, A::fixed_wing},
    {"oswald_efficiency", "", "assumed: span efficiency of a straight wing (0.7-0.85)", &VehicleProfile::oswald_efficiency,
     kFraction, A::fixed_wing},
    {"propulsion_efficiency", "", "assumed: propeller (about 0.7) x motor and ESC (about 0.75)",
     &VehicleProfile::propulsion_efficiency, kFraction, A::fixed_wing},
    {"transition_time_s", "s", "VT_F_TRANS_DUR (PX4 default 5): the forward transition's duration, hover to transition airspeed",
     &VehicleProfile::transition_time_s, {}, A::vtol},
    {"transition_min_time_s", "s", "VT_TRANS_MIN_TM (PX4 default 2): PX4 ends no forward transition sooner",
     &VehicleProfile::transition_min_time_s, kAtLeastZero, A::vtol},
    {"transition_airspeed_m_s", "m/s", "VT_ARSP_TRANS (PX4 default 10): the airspeed at which the forward transition ends",
     &VehicleProfile::transition_airspeed_m_s, {}, A::vtol},
    {"back_transition_time_s", "s", "VT_B_TRANS_DUR (PX4 default 4): the longest back transition",
     &VehicleProfile::back_transition_time_s, {}, A::vtol},
    {"back_transition_decel_m_s2", "m/s^2", "VT_B_DEC_MSS (PX4 default 2): the back transition's deceleration",
     &VehicleProfile::back_transition_decel_m_s2, {}, A::vtol},
    {"back_transition_end_speed_m_s", "m/s",
     "MPC_XY_CRUISE (PX4 default 5): PX4 ends the back transition at the multicopter cruise speed",
     &VehicleProfile::back_transition_end_speed_m_s, kAtLeastZero, A::vtol},
}};

VehicleProfile px4_iris_sitl() {
  VehicleProfile p;
  p.name = "px4_iris_sitl";
  return p;  // the struct's defaults are this profile
}

// A point mass with the same speed and acceleration but no jerk limit and no
// corner slowdown: the lower bound QGroundControl-style estimates approach.
VehicleProfile ideal_point_mass() {
  VehicleProfile p;
  p.name = "ideal_point_mass";
  p.jerk_m_s3 = 0.0;
  p.corner_model = CornerModel::acceptance_radius;
  p.corner_accel_m_s2 = 1e9;  // effectively no corner limit
  p.landing_time_s = 0.0;
  return p;
}

// The same airframe flown by a PX4 that rounds corners within the
// acceptance radius (v1.12 and later) instead of stopping at them.
VehicleProfile px4_iris_rounded_corners() {
  VehicleProfile p = px4_iris_sitl();
  p.name = "px4_iris_rounded_corners";
  p.corner_model = CornerModel::acceptance_radius;
  return p;
}

// PX4's SITL plane (airframe 1030_gazebo-classic_plane, the Gazebo plane
// model) with PX4's fixed-wing defaults where the airframe keeps them; the
// drag polar and battery are assumptions (their sources say so).
VehicleProfile px4_plane_sitl() {
  VehicleProfile p;
  p.name = "px4_plane_sitl";
  p.type = VehicleType::fixed_wing;
  p.acceptance_radius_m = 15.0;
  p.mass_kg = 1.5;
  p.battery_wh = 55.5;
  return p;
}

// PX4's SITL standard VTOL (airframe 1040_gazebo-classic_standard_vtol,
// the Gazebo standard_vtol model: four lift rotors and a pusher on an X8
// wing): the multicopter part as the Iris's PX4 defaults where PX4's VTOL
// defaults keep them, the fixed-wing part as the airframe and the model
// give it; the battery and drag coefficients are assumptions.
VehicleProfile px4_standard_vtol_sitl() {
  VehicleProfile p;
  p.name = "px4_standard_vtol_sitl";
  p.type = VehicleType::vtol;
  p.accel_xy_m_s2 = 2.0;
  p.acceptance_radius_m = 5.0;
  p.mass_kg = 5.0;
  p.rotor_disc_area_m2 = 0.1257;
  p.drag_area_m2 = 0.04;
  p.battery_wh = 222.0;
  p.airspeed_max_m_s = 25.0;
  p.wing_area_m2 = 1.0;
  p.wing_span_m = 2.144;
  p.cd0 = 0.04;
  return p;
}

// The multirotor's own parameters (a plane reads none of them), and where
// a plane's value of a shared one comes from.
constexpr std::string_view kMultirotorOnly[] = {
    "max_speed_xy_m_s", "accel_xy_m_s2", "jerk_m_s3", "corner_accel_m_s2", "takeoff_speed_m_s", "climb_speed_m_s",
    "descent_speed_m_s", "accel_up_m_s2", "accel_down_m_s2", "land_speed_m_s", "land_slowdown_alt_high_m",
    "land_slowdown_alt_low_m", "rtl_speed_m_s", "rtl_altitude_m", "rotor_disc_area_m2", "figure_of_merit",
    "motor_esc_efficiency", "blade_tip_speed_m_s", "drag_area_m2"};
constexpr std::pair<std::string_view, std::string_view> kFixedWingSources[] = {
    {"acceptance_radius_m", "NAV_ACC_RAD (15 in PX4's SITL plane airframe 1030); written to exported missions only"},
    {"landing_time_s", "assumed: flare, roll-out and disarm after touchdown (5 s, as for the multirotor)"},
    {"mass_kg", "PX4 SITL Gazebo plane model, base_link mass (1.5 kg; plane.sdf)"},
    {"battery_wh", "assumed: 3S 5000 mAh LiPo x 11.1 V nominal (the SITL plane models no battery)"}};
// What a VTOL does not read (its climb-out and approach are vertical, its
// return the plane's Dubins path), and where its values come from.
constexpr std::string_view kVtolUnused[] = {"max_speed_xy_m_s",  "corner_accel_m_s2",    "climb_speed_m_s",
                                            "rtl_speed_m_s",     "rtl_altitude_m",       "fw_climb_rate_m_s",
                                            "fw_sink_rate_max_m_s", "glide_slope_deg"};
constexpr std::pair<std::string_view, std::string_view> kVtolSources[] = {
    {"accel_xy_m_s2", "MPC_ACC_HOR_MAX (2 in PX4's rc.vtol_defaults): the multicopter's braking after the back transition"},
    {"jerk_m_s3", "MPC_JERK_AUTO (4): the vertical moves and the braking after the back transition"},
    {"acceptance_radius_m", "NAV_ACC_RAD (5 in PX4's SITL standard VTOL airframe 1040); written to exported missions only"},
    {"landing_time_s", "land detector and auto-disarm after touchdown (5 s, as for the Iris)"},
    {"mass_kg", "PX4 SITL Gazebo standard_vtol model, base_link mass (5 kg; standard_vtol.sdf)"},
    {"rotor_disc_area_m2", "standard_vtol.sdf: 4 lift rotors of radius 0.1 m (4 x pi x 0.1^2)"},
    {"figure_of_merit", "assumed as the Iris's (small propellers, 0.5-0.7)"},
    {"motor_esc_efficiency", "assumed as the Iris's calibrated value (the SITL model gives no electrical figures)"},
    {"blade_tip_speed_m_s", "assumed as the Iris's (80 m/s)"},
    {"drag_area_m2", "assumed: the wing's parasitic drag, cd0 x wing area (1.0 x 0.04), for hovering in wind"},
    {"battery_wh", "assumed: 6S 10000 mAh LiPo x 22.2 V nominal (the SITL model has no battery)"},
    {"airspeed_min_m_s", "FW_AIRSPD_MIN (PX4 default 10; airframe 1040 keeps it)"},
    {"airspeed_trim_m_s", "FW_AIRSPD_TRIM (PX4 default 15; airframe 1040 keeps it)"},
    {"airspeed_max_m_s", "FW_AIRSPD_MAX (25 in PX4's SITL standard VTOL airframe 1040)"},
    {"max_bank_deg", "FW_R_LIM (PX4 default 50; airframe 1040 keeps it): turn radius v^2 / (g tan(bank))"},
    {"wing_area_m2", "standard_vtol.sdf: two LiftDrag wings of 0.50 m^2"},
    {"wing_span_m", "standard_vtol.sdf: the X8 wing's collision box, 2.144 m wide (aspect ratio 4.6)"},
    {"cd0", "assumed: the plane's 0.03 plus the lift rotors and their booms (0.04)"},
    {"propulsion_efficiency", "assumed: the pusher propeller (about 0.7) x motor and ESC (about 0.75), as the plane's"}};

}  // namespace

bool parameter_applies(const ProfileParameter& p, VehicleType t) {
  using A = ProfileParameter::Applies;
  if (p.applies == A::vtol) return t == VehicleType::vtol;
  if (t == VehicleType::vtol) {
    if (p.applies == A::multirotor) return false;
    for (std::string_view name : kVtolUnused)
      if (p.name == name) return false;
    return true;
  }
  if (p.applies != A::all) return (p.applies == A::multirotor) == (t == VehicleType::multirotor);
  for (std::string_view name : kMultirotorOnly)
    if (p.name == name) return t == VehicleType::multirotor;
  return true;
}

std::string_view parameter_source(const ProfileParameter& p, VehicleType t) {
  if (t == VehicleType::vtol)
    for (const auto& [name, source] : kVtolSources)
      if (p.name == name) return source;
  if (t == VehicleType::fixed_wing)
    for (const auto& [name, source] : kFixedWingSources)
      if (p.name == name) return source;
  return p.source;
}

std::string_view vehicle_type_name(VehicleType t) {
  switch (t) {
    case VehicleType::multirotor: return "multirotor";
    case VehicleType::fixed_wing: return "fixed_wing";
    case VehicleType::vtol: return "vtol";
  }
  return "unknown";
}

std::span<const ProfileParameter> profile_parameters() { return kParameters; }

std::string profile_parameter_problem(const ProfileParameter& p, double value) {
  const ParameterRange& r = p.range;
  const bool low = r.min_inclusive ? value >= r.min : value > r.min;
  const bool high = r.max_inclusive ? value <= r.max : value < r.max;
  if (low && high) return "";
  std::ostringstream s;
  if (r.max >= 1e300) s << "must be " << (r.min_inclusive ? "at least " : "greater than ") << r.min;
  else s << "must be in " << (r.min_inclusive ? "[" : "(") << r.min << ", " << r.max << (r.max_inclusive ? "]" : ")");
  s << ", got " << value;
  if (!p.slip.empty()) s << " (" << p.slip << ")";
  return s.str();
}

const ProfileParameter* find_profile_parameter(std::string_view name) {
  for (const ProfileParameter& p : profile_parameters())
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> profile_names() {
  return {"px4_iris_sitl", "px4_iris_rounded_corners", "ideal_point_mass", "px4_plane_sitl", "px4_standard_vtol_sitl"};
}

std::optional<VehicleProfile> find_profile(std::string_view name) {
  if (name == "px4_iris_sitl") return px4_iris_sitl();
  if (name == "px4_iris_rounded_corners") return px4_iris_rounded_corners();
  if (name == "ideal_point_mass") return ideal_point_mass();
  if (name == "px4_plane_sitl") return px4_plane_sitl();
  if (name == "px4_standard_vtol_sitl") return px4_standard_vtol_sitl();
  return std::nullopt;
}

std::string_view corner_model_name(CornerModel m) {
  switch (m) {
    case CornerModel::projection: return "projection";
    case CornerModel::acceptance_radius: return "acceptance_radius";
    case CornerModel::stop: return "stop";
  }
  return "unknown";
}

std::optional<CornerModel> parse_corner_model(std::string_view name) {
  for (CornerModel m : {CornerModel::projection, CornerModel::acceptance_radius, CornerModel::stop})
    if (corner_model_name(m) == name) return m;
  return std::nullopt;
}

}  // namespace sarbench
