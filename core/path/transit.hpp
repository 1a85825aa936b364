#pragma once
// Transits that keep out of no-fly zones: the shortest path between two
// points that enters no keep-out ring, over the visibility graph of the
// rings' corners (pushed a hair outward so that running along a boundary
// is not entering it).
#include <vector>

#include "core/kinematics/mission_timing.hpp"
#include "core/path/waypoints.hpp"
#include "core/region/search_area.hpp"

namespace sarbench {

// The corners to fly through from a to b (empty when a-b is clear).
// Throws std::invalid_argument when no such path exists (a or b inside a zone).
std::vector<Vec2> detour(Vec2 a, Vec2 b, const std::vector<Ring>& keep_out);

// The parts of segment a-b outside every zone, in order from a.
std::vector<std::pair<Vec2, Vec2>> outside_zones(const std::vector<Ring>& zones, Vec2 a, Vec2 b);

// The path with every segment that would enter a zone replaced by its
// detour (at the altitude of the segment's start).
Waypoints route_around(const Waypoints& path, const std::vector<Ring>& keep_out);

// The corners the takeoff transit (home to the first waypoint) and the
// return (last waypoint to home) fly through to keep out of the zones;
// both empty without zones or when the straight legs are clear. One
// function for every reader: a Flight's legs (core/flight), and the legs
// the plots and mission exports draw from a saved path are the same.
HomeLegs home_legs(Vec2 home, const Waypoints& path, const std::vector<Ring>& keep_out);
// The same, landing at `landing`.
HomeLegs home_legs(Vec2 takeoff, const Waypoints& path, Vec2 landing, const std::vector<Ring>& keep_out);

}  // namespace sarbench
