#pragma once
// A flyable mission built from a coverage trial's plan (issue 12): the
// MAVLink mission items a ground station uploads, in geodetic coordinates,
// and the fences. No file formats here: the .plan and WPL writers in
// analysis/mission/ turn a Mission into text.
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "core/geo/local_frame.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/region/region.hpp"
#include "core/terrain/terrain_grid.hpp"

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

// QGroundControl's altitude modes (.plan `AltitudeMode` per item and
// `globalPlanAltitudeMode`): relative to home (frame 3), absolute AMSL
// (frame 0), and "calculated above terrain": AMSL altitudes (frame 0)
// computed from a terrain model, `Altitude` the height above it.
namespace qgc {
inline constexpr int altitude_relative = 1;
inline constexpr int altitude_absolute = 2;
inline constexpr int altitude_above_terrain = 3;
}  // namespace qgc

inline constexpr double mission_unset = std::numeric_limits<double>::quiet_NaN();

// One MAVLink mission item. params 1-4 as MAVLink defines them per
// command (NaN = unset, written as null / 0); lat/lon in degrees and alt in
// metres relative to home for frame 3, above sea level for frame 0. Items
// without a coordinate (frame 2) have lat = lon = alt = 0.
struct MissionItem {
  int command = 0;
  int frame = mav::frame_mission;
  std::array<double, 4> param{};
  double lat_deg = 0.0, lon_deg = 0.0, alt_m = 0.0;
  bool autocontinue = true;
  // QGroundControl's AltitudeMode (qgc::altitude_*; 0: not stated, the
  // frame's: 1 for frame 3, 2 for frame 0), and in mode 3 the terrain's
  // height above sea level under the item (`Altitude` = alt_m - it).
  int altitude_mode = 0;
  double ground_amsl_m = mission_unset;
};

// What a flown plan's heights are exported as: relative to home (frame 3,
// the flat world's), above sea level (frame 0, altitude_ref "amsl" over a
// model) or QGroundControl's "calculated above terrain" (frame 0 AMSL
// altitudes, altitude_ref "terrain").
enum class MissionAltitude { relative_to_home, amsl, above_terrain };

struct Mission {
  GeoPoint home;                                // plannedHomePosition; alt is AMSL (the ground's over a model, else the origin's)
  double altitude_m = 0.0;                      // the takeoff's height above home
  int altitude_mode = qgc::altitude_relative;   // globalPlanAltitudeMode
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
  // Over an elevation model: the model (the home's ground AMSL is its
  // height at `home`, the flight's z = 0), how the heights are written,
  // the height the takeoff climbs to (NaN: altitude_m) and each outbound
  // corner's (terrain following lifts them; empty: the first waypoint's).
  std::shared_ptr<const TerrainGrid> terrain;
  MissionAltitude altitude_frame = MissionAltitude::relative_to_home;
  // The AMSL height of the z = 0 of the waypoints' heights when it is not
  // the ground at `home` (a battery sortie from another base keeps the
  // trial's heights, above the trial's takeoff point); NaN: that ground.
  double z0_amsl_m = mission_unset;
  double takeoff_z = mission_unset;
  std::vector<double> outbound_z;
  // The inbound corners' height (NaN: the last waypoint's). Over a model
  // the return's, as the kinematic model flies it: rtl_altitude_m above
  // home unless the last waypoint is higher.
  double inbound_z = mission_unset;
};

// PX4 SITL's default home: the origin used for scenarios in plain local metres.
inline constexpr GeoPoint px4_sitl_default_home{47.397742, 8.545594, 488.0};

// Items: NAV_TAKEOFF (22) to the mission altitude above home, DO_CHANGE_SPEED
// (178, ground speed), NAV_WAYPOINT (16, frame 3, acceptance radius in
// param 2) for every outbound corner, waypoint and inbound corner, then
// RETURN_TO_LAUNCH (20), or with a landing elsewhere than home NAV_LAND
// (21) there. A VTOL's: NAV_VTOL_TAKEOFF (84, transitioning towards the
// next waypoint) in place of the takeoff and NAV_VTOL_LAND (85) at the
// landing point (home or elsewhere) in place of the RTL. Local points go
// through LocalFrame(origin) at their height above home; the origin's
// altitude is taken as the home's AMSL altitude (flat ground). Over a
// model (plan.terrain) the home's altitude is the model's ground there
// and, unless relative_to_home, every item with a coordinate is in frame 0
// at the home's ground + its z (mode 3: with the model's ground under it).
// Throws std::invalid_argument for an empty plan, non-finite numbers or no
// model data under an item.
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
