#pragma once
// An elevation model held in memory: a grid of heights (metres above sea
// level) at cell centres, placed in the scenario's local frame by an affine
// map, heights bilinear between the cell centres. Reading a file and its
// CRS is the caller's (experiments/areas/terrain_file.cpp): core/ does no
// I/O. No-data cells are NaN.
#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

// Local metres -> fractional cell index: col = c0 + cx x + cy y,
// row = r0 + rx x + ry y, where (col, row) = (0, 0) is the centre of the
// first cell of the first row.
struct GridPlacement {
  double c0 = 0.0, cx = 1.0, cy = 0.0;
  double r0 = 0.0, rx = 0.0, ry = 1.0;
  // Cell (col, row) centre -> local metres, the inverse map.
  Vec2 local(double col, double row) const;
};

class TerrainGrid {
 public:
  TerrainGrid() = default;
  // `heights`: rows x cols, row-major.
  TerrainGrid(std::size_t rows, std::size_t cols, std::vector<double> heights, GridPlacement placement);
  // A north-up grid of square cells: cell (0, 0)'s centre at `first_centre`,
  // column index growing east, row index growing north.
  static TerrainGrid north_up(std::size_t rows, std::size_t cols, std::vector<double> heights, Vec2 first_centre,
                              double cell_m);

  std::size_t rows() const { return rows_; }
  std::size_t cols() const { return cols_; }
  double at(std::size_t row, std::size_t col) const { return heights_[row * cols_ + col]; }
  const GridPlacement& placement() const { return place_; }
  // The shorter side of a cell in local metres: the sampling step of
  // terrain following and of the height-above-ground figures.
  double resolution_m() const { return resolution_; }

  // Inside the raster's outline (cell edges).
  bool covers(Vec2 p) const;
  // Bilinear between the four nearest cell centres; within the outer half
  // cell the edge cells' values (clamped). NaN where a no-data cell is one
  // of the four, or outside the outline.
  double height(Vec2 p) const {
    const double c = place_.c0 + place_.cx * p.x + place_.cy * p.y;
    const double r = place_.r0 + place_.rx * p.x + place_.ry * p.y;
    return height_at_index(c, r);
  }
  double height_at_index(double col, double row) const;
  // True when every cell is the same finite height (a flat model).
  bool flat() const { return flat_; }

 private:
  std::size_t rows_ = 0, cols_ = 0;
  std::vector<double> heights_;
  GridPlacement place_;
  double resolution_ = 1.0;
  bool flat_ = false;
};

}  // namespace sarbench
