#pragma once
// Shaded relief of an elevation model, the standard hillshade (Horn's
// slope and aspect from each cell's 3 x 3 neighbourhood, lit by a sun at
// an azimuth and an altitude), as gdaldem and GIS tools draw it. The
// slope is taken in the local east-north frame, so a model turned against
// north is lit from the same side of the map as any other.
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

struct Sun {
  double azimuth_deg = 315.0;  // clockwise from north: 315 is the north-west
  double altitude_deg = 45.0;  // above the horizon
};

// The brightness of ground whose height grows by `gradient` (dz/dx east,
// dz/dy north, metres per metre): the cosine of the angle between its
// normal and the sun, 0 where the sun does not reach it (0 to 1).
double hillshade(Vec2 gradient, const Sun& sun = {});

// The local gradient at cell (row, col): Horn's weighted differences in
// cell-index space, turned into east-north metres through the grid's
// placement; edge cells repeat their neighbour, no-data neighbours are
// replaced by the cell itself. NaN gradient at a no-data cell.
Vec2 cell_gradient(const TerrainGrid& grid, std::size_t row, std::size_t col);

// Every cell's hillshade, row-major as the grid's heights; NaN at no-data cells.
std::vector<double> hillshade_cells(const TerrainGrid& grid, const Sun& sun = {});

}  // namespace sarbench
