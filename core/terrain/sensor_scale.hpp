#pragma once
// A nadir sensor over an elevation model: its size (the square
// footprint's side, a camera's across-track footprint and ground sampling
// distance, a detection disc's radius) is planned for a nominal height
// above the ground and scales with the true height above the ground under
// the vehicle, size(s) = size_nominal x agl(s) / nominal_agl. Along a
// segment the height above the ground is sampled where terrain following
// samples (every quarter cell and at every line through cell centres) and
// taken as linear between the samples, so the size is piecewise linear.
#include <cstddef>
#include <span>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

struct SensorScale {
  // Segment i's stations are [first[i], first[i + 1]): fractions `t` of the
  // segment (0 first, 1 last) and the scale `k` there (agl / nominal, never
  // below 0).
  std::vector<std::size_t> first;
  std::vector<double> t, k;
  double at_start = 1.0;  // at the path's first vertex (a path that never moves)
  std::size_t segments() const { return first.empty() ? 0 : first.size() - 1; }
  // Linear between the stations; `frac` in [0, 1].
  double at(std::size_t segment, double frac) const;
};

// Heights of `path` are above the ground at the takeoff point, whose height
// above sea level is `ground_ref_m`. Throws std::invalid_argument naming
// the point where the model has no data.
SensorScale sensor_scale(std::span<const Vec3> path, const TerrainGrid& grid, double ground_ref_m,
                         double nominal_agl_m);

// The scale's minimum, length-weighted mean and maximum over the segments
// marked in `on` (one flag per segment; empty: every segment). A path
// that never moves: its first vertex's scale. `any` false when no segment
// is marked.
struct ScaleStats {
  double min = 1.0, mean = 1.0, max = 1.0;
  double length_m = 0.0;  // of the marked segments (the mean's weight)
  bool any = false;
};
ScaleStats scale_stats(std::span<const Vec3> path, const SensorScale& scale, const std::vector<bool>& on);

}  // namespace sarbench
