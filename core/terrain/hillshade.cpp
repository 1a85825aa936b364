#include "core/terrain/hillshade.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sarbench {

double hillshade(Vec2 g, const Sun& sun) {
  const double az = sun.azimuth_deg * std::numbers::pi / 180.0, alt = sun.altitude_deg * std::numbers::pi / 180.0;
  // The unit vector towards the sun (east, north, up) against the ground's
  // normal (-dz/dx, -dz/dy, 1) / |.|.
  const Vec3 to_sun{std::sin(az) * std::cos(alt), std::cos(az) * std::cos(alt), std::sin(alt)};
  const double n = std::sqrt(1.0 + g.x * g.x + g.y * g.y);
  return std::max(0.0, (-g.x * to_sun.x - g.y * to_sun.y + to_sun.z) / n);
}

Vec2 cell_gradient(const TerrainGrid& grid, std::size_t row, std::size_t col) {
  const double centre = grid.at(row, col);
  if (std::isnan(centre)) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const auto z = [&](std::ptrdiff_t dr, std::ptrdiff_t dc) {
    const auto r = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(row) + dr, 0,
                                                                       static_cast<std::ptrdiff_t>(grid.rows()) - 1));
    const auto c = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(col) + dc, 0,
                                                                       static_cast<std::ptrdiff_t>(grid.cols()) - 1));
    const double v = grid.at(r, c);
    return std::isnan(v) ? centre : v;
  };
  // Per index step; an edge cell differences over one step, not two.
  const double span_c = (col > 0 && col + 1 < grid.cols()) ? 2.0 : (grid.cols() > 1 ? 1.0 : 0.0);
  const double span_r = (row > 0 && row + 1 < grid.rows()) ? 2.0 : (grid.rows() > 1 ? 1.0 : 0.0);
  const double dzdc = span_c > 0.0
                          ? ((z(-1, 1) + 2.0 * z(0, 1) + z(1, 1)) - (z(-1, -1) + 2.0 * z(0, -1) + z(1, -1))) / (4.0 * span_c)
                          : 0.0;
  const double dzdr = span_r > 0.0
                          ? ((z(1, -1) + 2.0 * z(1, 0) + z(1, 1)) - (z(-1, -1) + 2.0 * z(-1, 0) + z(-1, 1))) / (4.0 * span_r)
                          : 0.0;
  // col = c0 + cx x + cy y, row = r0 + rx x + ry y: the chain rule.
  const GridPlacement& p = grid.placement();
  return {dzdc * p.cx + dzdr * p.rx, dzdc * p.cy + dzdr * p.ry};
}

std::vector<double> hillshade_cells(const TerrainGrid& grid, const Sun& sun) {
  std::vector<double> out(grid.rows() * grid.cols());
  for (std::size_t r = 0; r < grid.rows(); ++r)
    for (std::size_t c = 0; c < grid.cols(); ++c) {
      const Vec2 g = cell_gradient(grid, r, c);
      out[r * grid.cols() + c] = std::isnan(g.x) ? std::numeric_limits<double>::quiet_NaN() : hillshade(g, sun);
    }
  return out;
}

}  // namespace sarbench
