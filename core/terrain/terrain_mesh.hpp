#pragma once
// A window of an elevation model as a triangle surface, the ground of a
// reach world: one vertex at each cell centre (at the cell's height), two
// triangles per square of four neighbouring centres, split along the
// diagonal from (col, row) to (col + 1, row + 1). At the cell centres it
// equals TerrainGrid's bilinear surface; inside a square the two differ by
// at most |z00 - z01 - z10 + z11| / 4 (the square's twist, at its middle),
// which max_bilinear_deviation() reports over the window. Plain data: the
// collision checker builds the FCL mesh from it (core/world/fcl_world.cpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/terrain/cell_window.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

// A block of a grid's cells: rows [row0, row0 + rows), columns [col0, col0 + cols).

// The smallest block of cells whose centres' mesh covers the local box
// [lo, hi]; nullopt when the box leaves the area between the grid's outer
// cell centres (with `clip`, the block is cut at the grid's edges instead).
std::optional<CellWindow> window_covering(const TerrainGrid& grid, Vec2 lo, Vec2 hi, bool clip = false);

class TerrainMesh {
 public:
  // Throws std::invalid_argument for a window outside the grid, one of
  // fewer than 2 x 2 cells, or a no-data cell in it.
  TerrainMesh(const TerrainGrid& grid, CellWindow window);

  std::size_t rows() const { return rows_; }  // vertex rows (cell rows of the window)
  std::size_t cols() const { return cols_; }
  const CellWindow& window() const { return window_; }
  // Row-major, rows() x cols(): vertex (r, c) is the centre of the grid's
  // cell (window.row0 + r, window.col0 + c), in local metres, z its height.
  const std::vector<Vec3>& vertices() const { return vertices_; }
  const Vec3& vertex(std::size_t r, std::size_t c) const { return vertices_[r * cols_ + c]; }
  // 2 (rows - 1) (cols - 1) triangles, indices into vertices().
  std::vector<std::array<std::uint32_t, 3>> triangles() const;

  // Inside the area between the window's outer cell centres.
  bool covers(Vec2 p) const;
  // The mesh's height above p (piecewise linear), NaN where it does not cover p.
  double height(Vec2 p) const;
  // The four corners of the covered area, local metres (a parallelogram).
  std::array<Vec2, 4> outline() const;

  double min_height() const { return min_z_; }
  double max_height() const { return max_z_; }
  // Largest vertical distance between the mesh and the bilinear surface.
  double max_bilinear_deviation() const { return max_deviation_; }

 private:
  std::size_t rows_ = 0, cols_ = 0;
  CellWindow window_;
  GridPlacement place_;  // local metres -> fractional grid (col, row)
  std::vector<Vec3> vertices_;
  double min_z_ = 0.0, max_z_ = 0.0, max_deviation_ = 0.0;
};

}  // namespace sarbench
