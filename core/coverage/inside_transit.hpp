#pragma once
// Transits between points of an area that stay inside its parts' outer
// rings (holes may be overflown) and out of the keep-out zones: the
// shortest such path over the visibility graph of the outer rings' reflex
// corners (nudged inward) and the zones' corners (nudged outward). Where
// no such path exists (points in different parts), the straight line.
#include <vector>

#include "core/region/search_area.hpp"

namespace sarbench {

class InsideTransits {
 public:
  explicit InsideTransits(const SearchArea& area);
  // True when every straight line is such a transit (convex parts, no zones).
  bool trivial() const { return trivial_; }
  // Whether a-b stays inside an outer ring and out of the zones.
  bool clear(Vec2 a, Vec2 b) const;
  // The corners to fly through from a to b (empty when a-b is clear or
  // there is no way inside).
  std::vector<Vec2> corners(Vec2 a, Vec2 b) const;
  // The length of that path.
  double length(Vec2 a, Vec2 b) const;

 private:
  std::vector<Ring> outers_;
  std::vector<Ring> zones_;
  std::vector<Vec2> nodes_;
  std::vector<std::vector<std::pair<std::size_t, double>>> edges_;
  bool trivial_ = true;
};

}  // namespace sarbench
