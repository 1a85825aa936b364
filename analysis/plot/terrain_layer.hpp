#pragma once
// An elevation model drawn under a coverage map: its hillshade (sun from
// the north-west at 45 degrees, core/terrain/hillshade.hpp) as one
// embedded grey PNG on the model's own cells (blocks of them when cells
// are smaller than a pixel), placed by the cells' affine map so that a
// model turned against north lies as it does; and contour lines at a round
// interval, labelled with their heights where a label has room.
#include "analysis/plot/plot_frame.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

struct TerrainLayer {
  bool drawn = false;     // the model meets the map
  double lo_m = 0.0, hi_m = 0.0;  // heights within the map (AMSL)
  double interval_m = 0.0;        // between contour lines
  std::size_t block_cells = 1;    // image pixel side in cells
  // The contour labels' markup, to be added last (over the paths, each
  // with a white halo) by draw_contour_labels.
  std::string labels;
};

// The hillshade over the plot area (clipped to it).
TerrainLayer draw_hillshade(SvgDocument& svg, const TerrainGrid& grid, const AxisScale& xs, const AxisScale& ys,
                            const PlotArea& area);
// The contour lines of the same window; `layer` from draw_hillshade
// receives their interval and labels.
void draw_contours(SvgDocument& svg, const TerrainGrid& grid, const AxisScale& xs, const AxisScale& ys,
                   const PlotArea& area, TerrainLayer& layer);
// The labels, over everything drawn so far.
void draw_contour_labels(SvgDocument& svg, const TerrainLayer& layer);

}  // namespace sarbench
