#pragma once
// The target prior drawn under a coverage figure: its density (mass per
// km^2) in nine steps of one sequential ramp, on the prior's own cells
// (rasters) or its evaluation grid (continuous priors), merged into blocks
// of a few pixels when the cells are smaller, and a colour bar with its
// scale.
#include "analysis/plot/plot_frame.hpp"
#include "core/search/probability_grid.hpp"

namespace sarbench {

struct PriorLayer {
  double max_density_km2 = 0.0;  // the darkest step's upper end
  double block_m = 0.0;          // the drawn cell: the prior's, or blocks of them
  bool drawn = false;            // some mass lies in the window
};

// The cells of `grid` within the scales' window, drawn as rectangles.
// `opacity`: lower over a hillshade, so that the relief shows through.
PriorLayer draw_prior(SvgDocument& svg, const ProbabilityGrid& grid, const AxisScale& xs, const AxisScale& ys,
                      double opacity = 0.85);

// The ramp's nine steps left to right from (x, y), `width` px long, with
// its scale under it (0 and the maximum density, per km^2).
void draw_prior_scale(SvgDocument& svg, double x, double y, double width, const PriorLayer& layer);

}  // namespace sarbench
