#pragma once
// Seeded world generators. A generated world depends only on its parameters
// and the seed: the same pair gives the same world on every platform.
#include <cstdint>

#include "core/geometry/vec.hpp"
#include "core/world/world.hpp"

namespace sarbench {

// Vertical cylinders standing on the floor of the bounds (z = bounds_min.z).
struct ForestParams {
  Vec3 bounds_min{0.0, 0.0, 0.0};
  Vec3 bounds_max{100.0, 100.0, 100.0};
  int count = 100;
  double radius_min = 1.0;
  double radius_max = 3.0;
  double height_min = 10.0;
  double height_max = 30.0;
  Vec3 start{};
  Vec3 goal{};
  // Horizontal gap kept between any trunk surface and the start and goal
  // (measured in xy, so it holds whatever their heights).
  double clearance_margin = 3.0;
  // When false, trunks keep at least min_gap between their surfaces.
  bool allow_overlap = true;
  double min_gap = 0.0;
  // Candidate positions tried per requested cylinder before giving up.
  int attempts_per_cylinder = 200;
};

// Throws std::invalid_argument on bad ranges, and with "forest too dense to
// place: placed k of n cylinders after N attempts" when the attempts run out.
// Trunks lie wholly inside the bounds' xy footprint.
WorldSpec make_forest(const ForestParams& params, std::uint64_t seed);

// A rows x cols grid of city blocks (boxes standing on the floor), centred
// in the bounds' xy, separated by streets.
struct UrbanParams {
  Vec3 bounds_min{0.0, 0.0, 0.0};
  Vec3 bounds_max{100.0, 100.0, 100.0};
  int rows = 5;
  int cols = 5;
  double footprint_x = 12.0;
  double footprint_y = 12.0;
  double street_width = 6.0;
  double height_min = 10.0;
  double height_max = 40.0;
  // Each block's yaw is drawn uniformly in [-yaw_max_deg, yaw_max_deg];
  // 0 gives an axis-aligned grid.
  double yaw_max_deg = 0.0;
  Vec3 start{};
  Vec3 goal{};
  // A block whose footprint (its circumscribed circle when yawed) comes
  // within this xy distance of the start or goal is left out.
  double clearance_margin = 2.0;
};

// Throws std::invalid_argument on bad parameters or a grid wider than the bounds.
WorldSpec make_urban(const UrbanParams& params, std::uint64_t seed);

}  // namespace sarbench
