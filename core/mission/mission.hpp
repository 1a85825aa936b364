#pragma once
// A flyable mission built from a coverage trial's plan (issue 12): the
// MAVLink mission items a ground station uploads, in geodetic coordinates,
// and the fences. No file formats here: the .plan and WPL writers in
// analysis/mission/ turn a Mission into text.
#include <array>
#include <limits>
#include <optional>
#include <vector>

#include "core/geo/local_frame.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/region/region.hpp"

namespace sarbench {

// MAVLink numbers the exporter writes.
namespace mav {
inline constexpr int cmd_nav_waypoint = 16;
inline constexpr int cmd_nav_return_to_launch = 20;
inline constexpr int cmd_nav_land = 21;
inline constexpr int cmd_nav_takeoff = 22;
inline constexpr int cmd_nav_vtol_takeoff = 84;
inline constexpr int cmd_nav_vtol_land = 85;
inline constexpr int cmd_do_change_speed = 178;
// MAV_TYPE (the .plan's vehicleType).
inline constexpr int type_fixed_wing = 1;
inline constexpr int type_quadrotor = 2;
inline constexpr int type_vtol_fixedrotor = 22;  // separate hover and cruise rotors: PX4's standard VTOL
inline constexpr int frame_global = 0;               // altitude AMSL
inline constexpr int frame_mission = 2;              // no coordinate
inline constexpr int frame_global_relative_alt = 3;  // altitude above home
}  // namespace mav

// One MAVLink mission item. params 1-4 as MAVLink defines them per
// command (NaN = unset, written as null / 0); lat/lon in degrees and alt in
// metres relative to home for frame 3. Items without a coordinate (frame 2)
// have lat = lon = alt = 0.
struct MissionItem {
  int command = 0;
  int frame = mav::frame_mission;
  std::array<double, 4> param{};
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;
  bool autocontinue = true;
};

inline constexpr double mission_unset = std::numeric_limits<double>::quiet_NaN();

struct Mission {
  GeoPoint home;                                // plannedHomePosition; alt is AMSL (the origin's altitude)
  double altitude_m = 0.0;                      // mission altitude above home
  double cruise_speed_m_s = 0.0, hover_speed_m_s = 0.0;
  int mav_type = 2;                             // MAV_TYPE: 2 quadrotor, 1 fixed wing, 22 VTOL (.plan vehicleType)
  std::vector<MissionItem> items;               // takeoff, speed, waypoints, RTL
  std::vector<GeoPoint> fence_inclusion;        // the area's outer ring
  std::vector<std::vector<GeoPoint>> area_holes;       // kept for GIS exports; not fenced (holes may be overflown)
  // The other parts of a multi-part area, each its outer ring then its
  // holes: their outer rings are inclusion fences too.
  std::vector<std::vector<std::vector<GeoPoint>>> more_parts;
  std::vector<std::vector<GeoPoint>> fence_exclusion;  // the no-fly zones as given (no margin)
};

// What a coverage trial flew, in the scenario's local frame.
struct FlownPlan {
  Vec2 home;                     // on the ground (z = 0)
  std::vector<Vec3> waypoints;   // at mission altitude (their z), as planned
  std::vector<Vec2> outbound;    // detour corners home -> first waypoint (home_legs), flown at altitude
  std::vector<Vec2> inbound;     // detour corners last waypoint -> landing, before the RTL or the landing
  // Where it lands when not at home (a battery sortie ending at another
  // base): the mission flies there and lands (NAV_LAND) instead of an RTL.
  std::optional<Vec2> landing;
  double altitude_m = 0.0;
  double speed_m_s = 0.0;
  double acceptance_radius_m = 0.0;  // the vehicle profile's
  // A fixed-wing's plan: its waypoints are its flown path (Dubins turns
  // sampled), its speed an airspeed (DO_CHANGE_SPEED type 0).
  bool fixed_wing = false;
  // A VTOL's plan (fixed_wing too: it cruises as a plane): it takes off
  // and lands vertically (VTOL_TAKEOFF, VTOL_LAND).
  bool vtol = false;
  Region area;                   // outer ring and holes
  std::vector<Region> more_parts;  // the other parts of a multi-part area
  std::vector<Ring> no_fly;      // as given in the scenario
};

// PX4 SITL's default home: the origin used for scenarios in plain local metres.
inline constexpr GeoPoint px4_sitl_default_home{47.397742, 8.545594, 488.0};

// Items: NAV_TAKEOFF (22) to the mission altitude above home, DO_CHANGE_SPEED
// (178, ground speed), NAV_WAYPOINT (16, frame 3, acceptance radius in
// param 2) for every outbound corner, waypoint and inbound corner, then
// RETURN_TO_LAUNCH (20), or with a landing elsewhere than home NAV_LAND
// (21) there. A VTOL's: NAV_VTOL_TAKEOFF (84, transitioning towards the
// next waypoint) in place of the takeoff and NAV_VTOL_LAND (85) at the
// landing point (home or elsewhere) in place of the RTL. Local points go through LocalFrame(origin); the
// origin's altitude is taken as the home's AMSL altitude (flat ground).
// Throws std::invalid_argument for an empty plan or non-finite numbers.
Mission make_mission(const FlownPlan& plan, const GeoPoint& origin);

// The navigation points of a mission back in the local frame: every item
// with a coordinate (frame 3: z = relative altitude; frame 0: z = alt - home
// altitude), in order. Used by the round-trip tests and the importer.
std::vector<Vec3> mission_local_points(const Mission& mission, const GeoPoint& origin);

// Planned arrival time at each NAV_WAYPOINT of make_mission(plan), in
// order (outbound corners, waypoints, inbound corners), in seconds since
// takeoff on the ground: the takeoff, then the kinematic model flying them
// at the plan's speed from above home (the inbound corners too: the
// exported mission flies them before its RTL). The GIS exports carry them.
std::vector<double> waypoint_arrival_times(const FlownPlan& plan, const VehicleProfile& profile);

}  // namespace sarbench
