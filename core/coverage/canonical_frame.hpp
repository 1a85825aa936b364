#pragma once
// The thesis's rectangle patterns (inward spirals, expanding square) are
// written once for a region whose long side runs along x; a region with the
// long side along y is handled by swapping the axes, which maps corner A
// onto itself.
#include "core/coverage/coverage_pattern.hpp"
#include "core/region/rectangle.hpp"

namespace sarbench::detail {

struct CanonicalFrame {
  bool swapped = false;
  double long_side = 0.0;
  double short_side = 0.0;

  explicit CanonicalFrame(const Rectangle& r)
      : swapped(r.breadth_m > r.length_m), long_side(r.long_side()), short_side(r.short_side()) {}

  Vec3 to_region(double u, double v, double altitude) const {
    return swapped ? Vec3{v, u, altitude} : Vec3{u, v, altitude};
  }
};

// The request's region as a rectangle, after checking the sweep width
// against its short side. Throws std::invalid_argument.
const Rectangle& rectangle_of(const CoverageRequest& request, const char* pattern);

// A positive, finite sweep width, no wider than a Region::rectangle's short
// side. Over a polygon a wider one is allowed: a fleet's part can be
// narrower than a sweep (the scenario reader checks the whole region).
void check_sweep_width(const CoverageRequest& request);

}  // namespace sarbench::detail
