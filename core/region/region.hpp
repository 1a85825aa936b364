#pragma once
// A search region in the local frame (x east, y north, metres): a polygon
// with holes. Holes need no search. Either winding order is accepted; the
// constructor stores the outer ring counter-clockwise and holes clockwise.
// A rectangle is one constructor (corner A at the origin).
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/region/rectangle.hpp"

namespace sarbench {

using Ring = std::vector<Vec2>;  // vertices, not closed (last != first)

struct Box2 {
  Vec2 min{}, max{};
  double width() const { return max.x - min.x; }
  double height() const { return max.y - min.y; }
};

class Region {
 public:
  Region() = default;
  // Throws std::invalid_argument for fewer than three vertices or zero area.
  Region(Ring outer, std::vector<Ring> holes = {});
  static Region rectangle(const Rectangle& r);

  const Ring& outer() const { return outer_; }
  const std::vector<Ring>& holes() const { return holes_; }
  // The rectangle when the region is one with corner A at the origin
  // (the form the thesis patterns were written for).
  const std::optional<Rectangle>& as_rectangle() const { return rectangle_; }

  double area() const;  // outer minus holes
  Vec2 centroid() const;
  Box2 bounds() const;
  // Inside the outer ring and outside every hole, within `tol` of the boundary.
  bool contains(Vec2 p, double tol = 1e-9) const;
  // Distance from p to the nearest boundary edge (outer or hole).
  double boundary_distance(Vec2 p) const;

 private:
  Ring outer_;
  std::vector<Ring> holes_;
  std::optional<Rectangle> rectangle_;
};

double signed_area(const Ring& ring);  // > 0 counter-clockwise

// What is wrong with a ring as a polygon boundary (fewer than three
// distinct vertices, zero area, edges that cross or touch), or empty.
std::string ring_problem(const Ring& ring);
// The same for a polygon: each ring, and holes that are not inside the
// outer ring or that overlap one another ("hole 2 ..."), or empty.
std::string polygon_problem(const Ring& outer, const std::vector<Ring>& holes);
// Whether two rings' boundaries cross or touch.
bool rings_touch(const Ring& a, const Ring& b);
// Whether p lies strictly inside the ring (even-odd rule).
bool ring_contains(const Ring& ring, Vec2 p);
// Where the segment a-b meets the rings' edges (not those parallel to it),
// as fractions strictly between 0 and 1 of the way from a, appended to `ts`.
void add_edge_crossings(Vec2 a, Vec2 b, const std::vector<Ring>& rings, std::vector<double>& ts);

}  // namespace sarbench
