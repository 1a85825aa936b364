#include "core/terrain/terrain_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sarbench {

namespace {

// The outer cell centres themselves, mapped to indices and back, land a
// rounding error off the edge: a billionth of a cell counts as on it.
constexpr double kEdgeSlack = 1e-9;

Vec2 grid_index(const GridPlacement& p, Vec2 q) {
  return {p.c0 + p.cx * q.x + p.cy * q.y, p.r0 + p.rx * q.x + p.ry * q.y};
}

}  // namespace

std::optional<CellWindow> window_covering(const TerrainGrid& grid, Vec2 lo, Vec2 hi, bool clip) {
  if (grid.rows() < 2 || grid.cols() < 2) return std::nullopt;
  double cmin = std::numeric_limits<double>::infinity(), cmax = -cmin, rmin = cmin, rmax = -cmin;
  for (const Vec2 q : {lo, Vec2{hi.x, lo.y}, hi, Vec2{lo.x, hi.y}}) {
    const Vec2 i = grid_index(grid.placement(), q);
    cmin = std::min(cmin, i.x), cmax = std::max(cmax, i.x);
    rmin = std::min(rmin, i.y), rmax = std::max(rmax, i.y);
  }
  // A rounding slack of a millionth of a cell: a box drawn on the centres
  // themselves stays inside.
  constexpr double slack = 1e-6;
  const double last_c = static_cast<double>(grid.cols() - 1), last_r = static_cast<double>(grid.rows() - 1);
  if (!(cmin >= -slack && rmin >= -slack && cmax <= last_c + slack && rmax <= last_r + slack)) {
    if (!clip || !(cmax >= 0.0 && rmax >= 0.0 && cmin <= last_c && rmin <= last_r)) return std::nullopt;
    cmin = std::max(cmin, 0.0), rmin = std::max(rmin, 0.0);
    cmax = std::min(cmax, last_c), rmax = std::min(rmax, last_r);
  }
  const auto c0 = static_cast<std::size_t>(std::max(0.0, std::floor(cmin + slack)));
  const auto r0 = static_cast<std::size_t>(std::max(0.0, std::floor(rmin + slack)));
  const auto c1 = static_cast<std::size_t>(std::min(last_c, std::ceil(cmax - slack)));
  const auto r1 = static_cast<std::size_t>(std::min(last_r, std::ceil(rmax - slack)));
  CellWindow w{r0, c0, r1 - r0 + 1, c1 - c0 + 1};
  // At least one square of four centres each way.
  if (w.cols < 2) {
    if (w.col0 + 1 >= grid.cols()) --w.col0;
    w.cols = 2;
  }
  if (w.rows < 2) {
    if (w.row0 + 1 >= grid.rows()) --w.row0;
    w.rows = 2;
  }
  return w;
}

TerrainMesh::TerrainMesh(const TerrainGrid& grid, CellWindow w)
    : rows_(w.rows), cols_(w.cols), window_(w), place_(grid.placement()) {
  if (w.rows < 2 || w.cols < 2) throw std::invalid_argument("terrain mesh: a window needs at least 2 x 2 cells");
  if (w.row0 + w.rows > grid.rows() || w.col0 + w.cols > grid.cols())
    throw std::invalid_argument("terrain mesh: the window leaves the grid");
  vertices_.reserve(rows_ * cols_);
  min_z_ = std::numeric_limits<double>::infinity();
  max_z_ = -min_z_;
  for (std::size_t r = 0; r < rows_; ++r)
    for (std::size_t c = 0; c < cols_; ++c) {
      const double z = grid.at(w.row0 + r, w.col0 + c);
      if (!std::isfinite(z))
        throw std::invalid_argument("terrain mesh: no-data cell at row " + std::to_string(w.row0 + r) + ", column " +
                                    std::to_string(w.col0 + c));
      const Vec2 p = place_.local(static_cast<double>(w.col0 + c), static_cast<double>(w.row0 + r));
      vertices_.push_back({p.x, p.y, z});
      min_z_ = std::min(min_z_, z);
      max_z_ = std::max(max_z_, z);
    }
  for (std::size_t r = 0; r + 1 < rows_; ++r)
    for (std::size_t c = 0; c + 1 < cols_; ++c) {
      const double twist = vertex(r, c).z - vertex(r, c + 1).z - vertex(r + 1, c).z + vertex(r + 1, c + 1).z;
      max_deviation_ = std::max(max_deviation_, 0.25 * std::abs(twist));
    }
}

std::vector<std::array<std::uint32_t, 3>> TerrainMesh::triangles() const {
  std::vector<std::array<std::uint32_t, 3>> out;
  out.reserve(2 * (rows_ - 1) * (cols_ - 1));
  const auto at = [this](std::size_t r, std::size_t c) { return static_cast<std::uint32_t>(r * cols_ + c); };
  for (std::size_t r = 0; r + 1 < rows_; ++r)
    for (std::size_t c = 0; c + 1 < cols_; ++c) {
      out.push_back({at(r, c), at(r, c + 1), at(r + 1, c + 1)});  // column fraction >= row fraction
      out.push_back({at(r, c), at(r + 1, c + 1), at(r + 1, c)});  // row fraction >= column fraction
    }
  return out;
}

bool TerrainMesh::covers(Vec2 p) const {
  const Vec2 i = grid_index(place_, p);
  const double c = i.x - static_cast<double>(window_.col0), r = i.y - static_cast<double>(window_.row0);
  return c >= -kEdgeSlack && r >= -kEdgeSlack && c <= static_cast<double>(cols_ - 1) + kEdgeSlack &&
         r <= static_cast<double>(rows_ - 1) + kEdgeSlack;
}

double TerrainMesh::height(Vec2 p) const {
  const Vec2 i = grid_index(place_, p);
  const double last_c = static_cast<double>(cols_ - 1), last_r = static_cast<double>(rows_ - 1);
  double c = i.x - static_cast<double>(window_.col0), r = i.y - static_cast<double>(window_.row0);
  if (!(c >= -kEdgeSlack && r >= -kEdgeSlack && c <= last_c + kEdgeSlack && r <= last_r + kEdgeSlack))
    return std::numeric_limits<double>::quiet_NaN();
  c = std::clamp(c, 0.0, last_c);
  r = std::clamp(r, 0.0, last_r);
  const std::size_t c0 = std::min(static_cast<std::size_t>(c), cols_ - 2);
  const std::size_t r0 = std::min(static_cast<std::size_t>(r), rows_ - 2);
  const double fc = c - static_cast<double>(c0), fr = r - static_cast<double>(r0);
  const double z00 = vertex(r0, c0).z, z01 = vertex(r0, c0 + 1).z, z10 = vertex(r0 + 1, c0).z,
               z11 = vertex(r0 + 1, c0 + 1).z;
  // The plane of the triangle the point is in (the placement is affine, so
  // linear in the indices is linear in metres).
  if (fc >= fr) return z00 + fc * (z01 - z00) + fr * (z11 - z01);
  return z00 + fr * (z10 - z00) + fc * (z11 - z10);
}

std::array<Vec2, 4> TerrainMesh::outline() const {
  const double c0 = static_cast<double>(window_.col0), r0 = static_cast<double>(window_.row0);
  const double c1 = c0 + static_cast<double>(cols_ - 1), r1 = r0 + static_cast<double>(rows_ - 1);
  return {place_.local(c0, r0), place_.local(c1, r0), place_.local(c1, r1), place_.local(c0, r1)};
}

}  // namespace sarbench
