#pragma once
// Battery sorties and bases for a fixed-wing aircraft. Its flown path (the
// pattern with its Dubins turns sampled, from the climb-out's end) is cut
// where the next sortie could no longer land at its nearest base with the
// reserve left: each sortie takes off from a base (the first from home),
// climbs out towards where the last one stopped, turns onto the path there
// (a Dubins connection), flies its piece and returns to the base nearest to
// where it stops, by the plane's Dubins return and glide. Distances to
// bases are straight: a plane's climb-out and return are not routed round
// no-fly zones (core/flight/fixed_wing_flight.hpp).
#include <vector>

#include "core/energy/sorties.hpp"
#include "core/geometry/vec.hpp"
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

// The base nearest to `p` in a straight line (`home` when there are none).
Vec2 nearest_base_straight(Vec2 p, const std::vector<Vec2>& bases, Vec2 home);

// `flown`: the whole flight's flown path from `home` (fixed_wing_plan's
// waypoints). Each sortie's `waypoints` are its piece of that path;
// `legs.outbound` of sortie k > 0 holds its climb-out's end and the Dubins
// connection's samples up to the resume point (at the path's height).
SortiePlan plan_fixed_wing_sorties(Vec2 home, const std::vector<Vec3>& flown, const std::vector<Vec2>& bases,
                                   const VehicleProfile& profile, double mission_speed, Vec2 wind);

// A sortie's flown path: its outbound connection, then its piece.
std::vector<Vec3> fixed_wing_sortie_path(const Sortie& sortie);

}  // namespace sarbench
