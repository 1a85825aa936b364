#pragma once
// Mission experiments (kind "mission", issue 12): missions made elsewhere
// (QGroundControl .plan, QGC WPL 110) flown over a coverage experiment's
// regions, timed by the kinematic model and scored like a pattern (the
// same columns; `algorithm` = the file name), beside any sarbench
// `patterns` the experiment also lists.
#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/mission/mission.hpp"

namespace sarbench {

// The part of a mission sarbench flies, in a local frame: its home, its
// navigation points (z above home) and its speed (the first
// DO_CHANGE_SPEED, 0 when it has none), and the items left out.
struct MissionRoute {
  Vec2 home;
  std::vector<Vec3> waypoints;
  double speed_m_s = 0.0;
  std::vector<std::pair<std::size_t, int>> skipped;  // (item index, command) of non-navigation items
  // The height a takeoff right above home climbs to (NaN: none, the first
  // point's): the flight then climbs on to its first point.
  double takeoff_z = mission_unset;
};

// Keeps NAV_WAYPOINT, the LOITERs, LAND and a takeoff away from home as
// points (a takeoff above home is the model's vertical climb), stops at
// RETURN_TO_LAUNCH (the model times the return), takes the first
// DO_CHANGE_SPEED's speed, skips the rest. Frame 3 heights are above home,
// frame 0 altitudes AMSL less the home's (plannedHomePosition, WPL row
// 0). Throws std::invalid_argument naming `name` and the item index: no
// navigation point, or one at or below home; over a model (`terrain`, its
// ground at home the flight's z = 0) one at or below the ground under it.
MissionRoute mission_route(const Mission& mission, const GeoPoint& origin, const std::string& name,
                           const TerrainGrid* terrain = nullptr);

}  // namespace sarbench
