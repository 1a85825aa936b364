#pragma once
// A rectangular region of interest in a local frame: x = east, y = north,
// corner A at the origin, `length_m` along x and `breadth_m` along y
// (thesis Appendix B, getRectFromStart). Either side may be the longer one.
#include "core/geometry/vec.hpp"

namespace sarbench {

struct Rectangle {
  double length_m = 0.0;   // extent along x (east)
  double breadth_m = 0.0;  // extent along y (north)

  double long_side() const { return length_m >= breadth_m ? length_m : breadth_m; }
  double short_side() const { return length_m >= breadth_m ? breadth_m : length_m; }
  double area() const { return length_m * breadth_m; }
  Vec2 centre() const { return {length_m / 2.0, breadth_m / 2.0}; }
  bool contains(Vec2 p, double tol = 1e-9) const {
    return p.x >= -tol && p.y >= -tol && p.x <= length_m + tol && p.y <= breadth_m + tol;
  }
};

}  // namespace sarbench
