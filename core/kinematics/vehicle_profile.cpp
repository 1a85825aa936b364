#include "core/kinematics/vehicle_profile.hpp"

#include <array>

namespace sarbench {

namespace {

// px4_iris_sitl: PX4 v1.11 multicopter defaults (the thesis flew PX4 SITL
// with the Iris model and default parameters) plus the thesis's RTL altitude.
// Only landing_time_s is calibrated: it is the one figure PX4's parameters do
// not give, set so the return overhead matches the ~43 s of Table 6.4.
const std::array<ProfileParameter, 16> kParameters = {{
    {"max_speed_xy_m_s", "m/s", "MPC_XY_VEL_MAX (12)", &VehicleProfile::max_speed_xy_m_s},
    {"accel_xy_m_s2", "m/s^2", "MPC_ACC_HOR (3)", &VehicleProfile::accel_xy_m_s2},
    {"jerk_m_s3", "m/s^3", "MPC_JERK_AUTO (4)", &VehicleProfile::jerk_m_s3},
    {"corner_accel_m_s2", "m/s^2", "MPC_XY_TRAJ_P x MPC_ACC_HOR (0.5 x 3); acceptance_radius model",
     &VehicleProfile::corner_accel_m_s2},
    {"acceptance_radius_m", "m", "NAV_ACC_RAD (2); acceptance_radius model", &VehicleProfile::acceptance_radius_m},
    {"takeoff_speed_m_s", "m/s", "MPC_TKO_SPEED (1.5)", &VehicleProfile::takeoff_speed_m_s},
    {"climb_speed_m_s", "m/s", "MPC_Z_VEL_MAX_UP (3)", &VehicleProfile::climb_speed_m_s},
    {"descent_speed_m_s", "m/s", "MPC_Z_VEL_MAX_DN (1)", &VehicleProfile::descent_speed_m_s},
    {"accel_up_m_s2", "m/s^2", "MPC_ACC_UP_MAX (4)", &VehicleProfile::accel_up_m_s2},
    {"accel_down_m_s2", "m/s^2", "MPC_ACC_DOWN_MAX (3)", &VehicleProfile::accel_down_m_s2},
    {"land_speed_m_s", "m/s", "MPC_LAND_SPEED (0.7)", &VehicleProfile::land_speed_m_s},
    {"land_slowdown_alt_high_m", "m", "MPC_LAND_ALT1 (10)", &VehicleProfile::land_slowdown_alt_high_m},
    {"land_slowdown_alt_low_m", "m", "MPC_LAND_ALT2 (5)", &VehicleProfile::land_slowdown_alt_low_m},
    {"landing_time_s", "s",
     "land detector (LNDMC_TRIG_TIME) and auto-disarm (COM_DISARM_LAND); calibrated to 5 s from Table 6.4",
     &VehicleProfile::landing_time_s},
    {"rtl_speed_m_s", "m/s", "MPC_XY_CRUISE (5): PX4 returns at cruise speed", &VehicleProfile::rtl_speed_m_s},
    {"rtl_altitude_m", "m", "RTL_RETURN_ALT (30 in the thesis's runs)", &VehicleProfile::rtl_altitude_m},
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

}  // namespace

std::span<const ProfileParameter> profile_parameters() { return kParameters; }

const ProfileParameter* find_profile_parameter(std::string_view name) {
  for (const ProfileParameter& p : profile_parameters())
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> profile_names() {
  return {"px4_iris_sitl", "px4_iris_rounded_corners", "ideal_point_mass"};
}

std::optional<VehicleProfile> find_profile(std::string_view name) {
  if (name == "px4_iris_sitl") return px4_iris_sitl();
  if (name == "px4_iris_rounded_corners") return px4_iris_rounded_corners();
  if (name == "ideal_point_mass") return ideal_point_mass();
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
