#pragma once
// The path a fixed-wing aircraft flies through a pattern's waypoints: every
// corner a Dubins turn at the bank-limited radius, the arcs sampled, and
// parallel tracks closer than two radii flown in a skip order.
//
// Headings: at each waypoint the aircraft already flies along the leg
// leaving it (so the turn is flown before the waypoint, on the leg that
// arrives there), except at the end of a search track, where it still flies
// along the track (the track is searched to its end; the turn to the next
// track follows it). The last waypoint keeps the heading of the leg arriving
// there. Between consecutive waypoints it flies the shortest Dubins path
// between those poses (core/kinematics/dubins.hpp).
#include <optional>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/kinematics/dubins.hpp"

namespace sarbench {

// One connection between consecutive poses and its shortest Dubins path.
struct FlownLeg {
  Pose2 from, to;
  DubinsPath path;
};

struct FixedWingPath {
  std::vector<Vec3> points;   // the flown path, arcs sampled, at the waypoints' heights
  std::vector<bool> search;   // per segment of points (empty when the plan marked none)
  std::vector<FlownLeg> legs; // one per pair of consecutive distinct waypoints
  int turns = 0;              // legs that turn (some arc longer than 1e-9 m)
};

// The headings the rule above gives each waypoint (distinct consecutive
// waypoints assumed; `search` per segment, may be empty).
std::vector<Pose2> waypoint_poses(const std::vector<Vec3>& waypoints, const std::vector<bool>& search);

// Flies `waypoints` (consecutive duplicates dropped) at turn radius
// `radius`, arcs sampled every arc_sample_step_m(radius) at most. A Dubins
// connection's points carry the search flag of the waypoint segment it flies.
// `first_heading`, when given, is the first waypoint's heading instead of the rule's.
FixedWingPath fly_turns(const std::vector<Vec3>& waypoints, const std::vector<bool>& search, double radius,
                        std::optional<double> first_heading = std::nullopt);

// Skip ordering. When the plan is a plain boustrophedon (search tracks and
// connections alternating, one segment each, the tracks parallel, at one
// height) and neighbouring tracks lie closer than 2 radius apart, the tracks
// are flown in passes: every k-th track on the first pass, then back for the
// next residue, and so on (k passes, each the other way), each track flown
// opposite to the one before it. k = 1 is the plain order; the k with the
// least total Dubins turning length is kept (ties: the smaller k), so the
// result is never longer than the plain order. Other plans come back as given.
struct TrackedWaypoints {
  std::vector<Vec3> waypoints;
  std::vector<bool> search;
  int skip = 1;  // the k flown (1: plain order or not reordered)
};
TrackedWaypoints skip_ordered(const std::vector<Vec3>& waypoints, const std::vector<bool>& search, double radius);

}  // namespace sarbench
