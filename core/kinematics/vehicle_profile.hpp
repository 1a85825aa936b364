#pragma once
// Kinematic profiles: the limits the flight-time model obeys. Presets are
// named; a scenario picks one and may override any parameter by name.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sarbench {

// How fast the vehicle may pass a waypoint where its heading changes by theta.
enum class CornerModel {
  // Keeps the velocity component along the new leg: v_max * max(0, cos theta).
  // Stops at 90 degrees or more, as PX4 v1.11 did in the thesis's SITL logs.
  projection,
  // PX4 >= 1.12 style: sqrt(corner_accel * acceptance_radius * tan(alpha / 2)),
  // alpha = pi - theta the interior angle.
  acceptance_radius,
  // Always stops at a waypoint where the heading changes.
  stop,
};

// What flies: a multirotor (the kinematic model of speed_profile.hpp and the
// rotor power model), a fixed-wing aircraft (constant airspeed, Dubins
// turns at the bank-limited radius, the drag-polar power model:
// docs/fixed_wing.md) or a VTOL (a multirotor's vertical takeoff and
// landing, transitions, a fixed-wing's cruise between them: docs/vtol.md).
enum class VehicleType { multirotor, fixed_wing, vtol };

struct VehicleProfile {
  std::string name;
  VehicleType type = VehicleType::multirotor;
  // Horizontal motion.
  double max_speed_xy_m_s = 12.0;     // cap for the mission speed
  double accel_xy_m_s2 = 3.0;
  double jerk_m_s3 = 4.0;             // 0 disables the jerk limit (trapezoidal profile)
  CornerModel corner_model = CornerModel::projection;
  double corner_accel_m_s2 = 1.5;     // acceptance_radius model only
  double acceptance_radius_m = 2.0;   // acceptance_radius model only
  // Vertical motion.
  double takeoff_speed_m_s = 1.5;
  double climb_speed_m_s = 3.0;
  double descent_speed_m_s = 1.0;
  double accel_up_m_s2 = 4.0;
  double accel_down_m_s2 = 3.0;
  double land_speed_m_s = 0.7;
  double land_slowdown_alt_high_m = 10.0;  // above: descent speed
  double land_slowdown_alt_low_m = 5.0;    // below: land speed; blended between
  double landing_time_s = 5.0;             // touchdown until landed and disarmed
  // Return to launch.
  double rtl_speed_m_s = 5.0;
  double rtl_altitude_m = 30.0;            // climbs to this if lower
  // Power (core/energy/power_model.hpp): momentum theory for the rotors plus
  // blade-profile and parasitic drag terms.
  double mass_kg = 1.5;
  double rotor_disc_area_m2 = 0.2027;  // all rotors together
  double air_density_kg_m3 = 1.225;
  double figure_of_merit = 0.6;        // ideal hover power / rotor shaft power
  double motor_esc_efficiency = 0.603; // electrical -> shaft power
  double blade_tip_speed_m_s = 80.0;   // profile power grows by 3 v^2 / tip speed^2
  double drag_area_m2 = 0.05;          // fuselage drag coefficient x frontal area
  // Battery and sorties (core/energy/sorties.hpp).
  double battery_wh = 56.6;
  double reserve_pct = 15.0;           // kept in the battery at every landing
  double swap_time_s = 120.0;          // landed until airborne again with a fresh battery
  // Over terrain: a flight lower than this above the ground fails (status `terrain`).
  double min_clearance_m = 10.0;
  // Fixed-wing only (type fixed_wing; core/kinematics/fixed_wing_limits.hpp,
  // core/energy/fixed_wing_power.hpp). A plane flies at its airspeed: the
  // mission speed clamped to [min, max].
  double airspeed_min_m_s = 10.0;
  double airspeed_trim_m_s = 15.0;
  double airspeed_max_m_s = 20.0;
  double max_bank_deg = 50.0;          // turn radius v^2 / (g tan(bank))
  double fw_climb_rate_m_s = 8.0;      // the climb-out's rate of climb
  double fw_sink_rate_max_m_s = 2.7;   // the steepest sink the approach may fly
  double glide_slope_deg = 8.0;        // the landing approach's glide slope
  double wing_area_m2 = 0.24;
  double wing_span_m = 1.2;
  double cd0 = 0.03;                   // zero-lift drag coefficient (on wing area)
  double oswald_efficiency = 0.8;
  double propulsion_efficiency = 0.5;  // electrical -> thrust power (propeller x motor x ESC)
  // VTOL only (type vtol; core/kinematics/vtol_transitions.hpp): the
  // forward transition accelerates from hover to the transition airspeed
  // in max(duration, minimum time); the back transition decelerates at
  // its rate until the multicopter cruise speed or its duration, the
  // multicopter then braking to a stop.
  double transition_time_s = 5.0;               // VT_F_TRANS_DUR
  double transition_min_time_s = 2.0;           // VT_TRANS_MIN_TM
  double transition_airspeed_m_s = 10.0;        // VT_ARSP_TRANS
  double back_transition_time_s = 4.0;          // VT_B_TRANS_DUR
  double back_transition_decel_m_s2 = 2.0;      // VT_B_DEC_MSS
  double back_transition_end_speed_m_s = 5.0;   // MPC_XY_CRUISE
};

// The values a profile parameter accepts.
struct ParameterRange {
  double min = 0.0;
  bool min_inclusive = false;
  double max = 1e300;
  bool max_inclusive = true;
};

// One documented, overridable parameter of a profile.
struct ProfileParameter {
  std::string_view name;
  std::string_view unit;
  std::string_view source;  // the PX4 parameter it mirrors, or how it was set
  double VehicleProfile::*field;
  ParameterRange range = {};  // default: greater than 0
  // Which vehicle types read it (`sarbench profiles` lists only those;
  // parameter_applies also knows the multirotor's own among `all`).
  // fixed_wing: a plane's, and a VTOL's cruise (but for the plane's climb-out
  // and glide); vtol: a VTOL's transitions.
  enum class Applies { all, multirotor, fixed_wing, vtol } applies = Applies::all;
  // The likely slip, appended to an out-of-range message (empty: none).
  std::string_view slip = {};
};

// Whether a profile of type `t` reads the parameter, and the source of its value there.
bool parameter_applies(const ProfileParameter& p, VehicleType t);
std::string_view parameter_source(const ProfileParameter& p, VehicleType t);

// Empty when `value` is in the parameter's range, else what is wrong
// ("must be greater than 0, got -1").
std::string profile_parameter_problem(const ProfileParameter& p, double value);

std::span<const ProfileParameter> profile_parameters();
const ProfileParameter* find_profile_parameter(std::string_view name);

std::vector<std::string> profile_names();
std::optional<VehicleProfile> find_profile(std::string_view name);
inline constexpr std::string_view kDefaultProfile = "px4_iris_sitl";

std::string_view corner_model_name(CornerModel m);
std::optional<CornerModel> parse_corner_model(std::string_view name);

std::string_view vehicle_type_name(VehicleType t);

// Whether the vehicle cruises as a fixed-wing aircraft: a plane, or a VTOL
// between its transitions (its pattern flown with Dubins turns at its
// airspeed, docs/fixed_wing.md).
inline bool cruises_as_plane(const VehicleProfile& p) { return p.type != VehicleType::multirotor; }

// The horizontal speed the vehicle flies when asked for `asked`: capped at
// its max_speed_xy_m_s (the model, the CSV's flown_speed_m_s and exported
// missions all use this); a fixed-wing's airspeed is `asked` clamped to
// [airspeed_min_m_s, airspeed_max_m_s] (a VTOL's too).
inline double flown_speed(const VehicleProfile& p, double asked) {
  if (cruises_as_plane(p))
    return asked < p.airspeed_min_m_s ? p.airspeed_min_m_s : (asked > p.airspeed_max_m_s ? p.airspeed_max_m_s : asked);
  return asked < p.max_speed_xy_m_s ? asked : p.max_speed_xy_m_s;
}

}  // namespace sarbench
