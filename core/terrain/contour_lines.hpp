#pragma once
// Contour lines of an elevation model: marching squares over the squares
// between cell centres (the bilinear surface's corners), each crossing on
// a square's side linear between its two centres, the pieces joined into
// polylines in local metres.
#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/terrain/cell_window.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

// The whole grid.
CellWindow whole_grid(const TerrainGrid& grid);
// The cells whose centres lie within `margin` cells of the local box.
CellWindow cells_within(const TerrainGrid& grid, Vec2 lo, Vec2 hi, std::size_t margin = 1);

// The contour at `level` m over the window: open polylines end at the
// window's edge or at no-data cells, closed ones repeat their first point.
// A corner exactly at the level counts as above it.
std::vector<std::vector<Vec2>> contour_lines(const TerrainGrid& grid, double level, const CellWindow& window);

// A round contour interval (1, 2, 2.5 or 5 x 10^k m) giving about `target`
// lines over [lo, hi].
double contour_interval(double lo, double hi, int target = 8);

}  // namespace sarbench
