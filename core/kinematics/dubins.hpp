#pragma once
// Shortest Dubins paths: the shortest curve of bounded curvature (turn
// radius r) from one pose to another, in the plane, flown forward only.
// Dubins (1957) showed it is one of six words of three pieces, each a left
// arc (L), a straight (S) or a right arc (R): LSL, RSR, LSR, RSL, RLR, LRL.
// Each word's piece lengths have closed forms (Shkel & Lumelsky 2001); the
// shortest valid one is the path. Headings are counter-clockwise from east
// (x), in radians, as OMPL's SE2 yaw (tests check the lengths against
// OMPL's DubinsStateSpace).
#include <array>
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

struct Pose2 {
  Vec2 p;
  double heading = 0.0;  // radians, counter-clockwise from east
};

enum class DubinsPiece : unsigned char { left, straight, right };

struct DubinsPath {
  std::array<DubinsPiece, 3> word{DubinsPiece::left, DubinsPiece::straight, DubinsPiece::left};
  std::array<double, 3> length{};  // metres along each piece (arcs: radius x angle)
  double radius = 0.0;
  double total() const { return length[0] + length[1] + length[2]; }
};

// The shortest of the six words from `from` to `to` at turn radius `radius` (> 0).
DubinsPath shortest_dubins(Pose2 from, Pose2 to, double radius);

// The pose `along` metres into `path` flown from `from` (clamped to the path).
Pose2 dubins_pose_at(Pose2 from, const DubinsPath& path, double along);

// Appends the points of `path` flown from `from` (not `from` itself): each
// arc in equal steps of at most `max_step` metres of arc, each straight as
// its end point; the last point is the path's end. Points within 1e-9 m of
// the one before are left out.
void sample_dubins(Pose2 from, const DubinsPath& path, double max_step, std::vector<Vec2>& out);

// Heading of a direction vector, radians counter-clockwise from east.
inline double heading_of(Vec2 d) { return std::atan2(d.y, d.x); }

}  // namespace sarbench
