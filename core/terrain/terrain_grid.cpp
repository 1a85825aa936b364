#include "core/terrain/terrain_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sarbench {

Vec2 GridPlacement::local(double col, double row) const {
  // Solve [cx cy; rx ry] (x, y) = (col - c0, row - r0).
  const double det = cx * ry - cy * rx;
  const double a = col - c0, b = row - r0;
  return {(ry * a - cy * b) / det, (cx * b - rx * a) / det};
}

TerrainGrid::TerrainGrid(std::size_t rows, std::size_t cols, std::vector<double> heights, GridPlacement placement)
    : rows_(rows), cols_(cols), heights_(std::move(heights)), place_(placement) {
  if (rows_ == 0 || cols_ == 0 || heights_.size() != rows_ * cols_)
    throw std::invalid_argument("terrain grid: rows x cols does not match the heights");
  const double det = place_.cx * place_.ry - place_.cy * place_.rx;
  if (!(std::isfinite(det) && det != 0.0)) throw std::invalid_argument("terrain grid: singular placement");
  // A cell's sides in local metres: the lengths of the inverse map's columns.
  const double col_m = std::hypot(place_.ry, place_.rx) / std::abs(det);
  const double row_m = std::hypot(place_.cy, place_.cx) / std::abs(det);
  resolution_ = std::min(col_m, row_m);
  const double first = heights_.front();
  flat_ = std::isfinite(first) && std::all_of(heights_.begin(), heights_.end(), [&](double h) { return h == first; });
}

TerrainGrid TerrainGrid::north_up(std::size_t rows, std::size_t cols, std::vector<double> heights, Vec2 first_centre,
                                  double cell_m) {
  GridPlacement p;
  p.cx = 1.0 / cell_m, p.cy = 0.0, p.c0 = -first_centre.x / cell_m;
  p.rx = 0.0, p.ry = 1.0 / cell_m, p.r0 = -first_centre.y / cell_m;
  return TerrainGrid(rows, cols, std::move(heights), p);
}

bool TerrainGrid::covers(Vec2 p) const {
  const double c = place_.c0 + place_.cx * p.x + place_.cy * p.y;
  const double r = place_.r0 + place_.rx * p.x + place_.ry * p.y;
  return c >= -0.5 && r >= -0.5 && c <= static_cast<double>(cols_) - 0.5 && r <= static_cast<double>(rows_) - 0.5;
}

double TerrainGrid::height_at_index(double c, double r) const {
  const double last_c = static_cast<double>(cols_ - 1), last_r = static_cast<double>(rows_ - 1);
  if (!(c >= -0.5 && r >= -0.5 && c <= last_c + 0.5 && r <= last_r + 0.5))
    return std::numeric_limits<double>::quiet_NaN();
  c = std::clamp(c, 0.0, last_c);
  r = std::clamp(r, 0.0, last_r);
  // The cell whose centres bracket the point; the last column and row pair
  // with the one before them.
  const std::size_t c0 = std::min(static_cast<std::size_t>(c), cols_ > 1 ? cols_ - 2 : 0);
  const std::size_t r0 = std::min(static_cast<std::size_t>(r), rows_ > 1 ? rows_ - 2 : 0);
  const std::size_t c1 = cols_ > 1 ? c0 + 1 : c0, r1 = rows_ > 1 ? r0 + 1 : r0;
  const double fc = c - static_cast<double>(c0), fr = r - static_cast<double>(r0);
  const double* row0 = &heights_[r0 * cols_];
  const double* row1 = &heights_[r1 * cols_];
  const double top = row0[c0] + fc * (row0[c1] - row0[c0]);
  const double bottom = row1[c0] + fc * (row1[c1] - row1[c0]);
  return top + fr * (bottom - top);
}

}  // namespace sarbench
