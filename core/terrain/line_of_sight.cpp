#include "core/terrain/line_of_sight.hpp"

#include <cmath>
#include <vector>

#include "core/terrain/terrain_following.hpp"

namespace sarbench {

bool line_of_sight(Vec3 eye, Vec2 target, const TerrainGrid& grid) {
  const double g = grid.height(target);
  if (std::isnan(g)) return false;
  thread_local std::vector<double> fractions;
  terrain_sample_fractions(target, xy(eye), grid, fractions);
  const double slack = 1e-3;
  for (double t : fractions) {
    const Vec2 p = target + t * (xy(eye) - target);
    const double ground = grid.height(p);
    if (std::isnan(ground)) continue;
    if (ground > g + t * (eye.z - g) + slack) return false;
  }
  return true;
}

}  // namespace sarbench
