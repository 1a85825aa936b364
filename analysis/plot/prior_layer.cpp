#include "analysis/plot/prior_layer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/number_format.hpp"

namespace sarbench {

namespace {

// ColorBrewer's 9-class YlOrRd, light to dark: a single-hue-order ramp that
// reads in grey and for colour-blind readers, under a blue path.
const std::array<const char*, 9> kRamp = {"#ffffcc", "#ffeda0", "#fed976", "#feb24c", "#fd8d3c",
                                          "#fc4e2a", "#e31a1c", "#bd0026", "#800026"};

// The window's drawn blocks: at least about 3 px each, at most 250 across.
constexpr double kMinBlockPx = 3.0;

}  // namespace

PriorLayer draw_prior(SvgDocument& svg, const ProbabilityGrid& grid, const AxisScale& xs, const AxisScale& ys,
                      double opacity) {
  PriorLayer layer;
  if (grid.cols == 0 || grid.rows == 0 || !(grid.cell_m > 0.0)) return layer;
  const double x0 = std::min(xs.lo(), xs.hi()), x1 = std::max(xs.lo(), xs.hi());
  const double y0 = std::min(ys.lo(), ys.hi()), y1 = std::max(ys.lo(), ys.hi());
  const double px_per_m = std::abs(xs(x1) - xs(x0)) / std::max(x1 - x0, 1e-9);
  // Cells per block side: enough that a block spans kMinBlockPx pixels.
  const std::size_t k =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(kMinBlockPx / (grid.cell_m * px_per_m))));
  const double block = static_cast<double>(k) * grid.cell_m;
  layer.block_m = block;
  // The blocks that meet the window.
  auto first = [&](double lo, double o, std::size_t n) {
    const double i = std::floor((lo - o) / block);
    return static_cast<std::size_t>(std::clamp(i, 0.0, static_cast<double>(n)));
  };
  auto last = [&](double hi, double o, std::size_t n) {
    const double i = std::ceil((hi - o) / block);
    return static_cast<std::size_t>(std::clamp(i, 0.0, static_cast<double>(n)));
  };
  const std::size_t bc = (grid.cols + k - 1) / k, br = (grid.rows + k - 1) / k;
  const std::size_t c0 = first(x0, grid.origin.x, bc), c1 = last(x1, grid.origin.x, bc);
  const std::size_t r0 = first(y0, grid.origin.y, br), r1 = last(y1, grid.origin.y, br);
  if (c0 >= c1 || r0 >= r1) return layer;
  const std::size_t w = c1 - c0, h = r1 - r0;
  std::vector<double> density(w * h, 0.0);  // per km^2
  for (std::size_t r = r0; r < r1; ++r)
    for (std::size_t c = c0; c < c1; ++c) {
      double sum = 0.0;
      std::size_t cells = 0;
      for (std::size_t i = r * k; i < std::min(grid.rows, (r + 1) * k); ++i)
        for (std::size_t j = c * k; j < std::min(grid.cols, (c + 1) * k); ++j) sum += grid.at(i, j), ++cells;
      if (cells > 0) density[(r - r0) * w + (c - c0)] = sum / (static_cast<double>(cells) * grid.cell_m * grid.cell_m) * 1e6;
    }
  const double top = *std::max_element(density.begin(), density.end());
  if (!(top > 0.0)) return layer;
  layer.max_density_km2 = top, layer.drawn = true;
  auto step = [&](double d) -> int {
    if (!(d > 0.0)) return -1;  // no mass: not drawn
    return std::min(8, static_cast<int>(d / top * 9.0));
  };
  // Each row's runs of one step as one rectangle.
  svg.begin_group("fill-opacity=\"" + SvgDocument::num(opacity) + R"(" shape-rendering="crispEdges")");
  for (std::size_t r = 0; r < h; ++r) {
    const double ya = grid.origin.y + static_cast<double>(r0 + r) * block, yb = ya + block;
    for (std::size_t c = 0; c < w;) {
      const int s = step(density[r * w + c]);
      std::size_t e = c + 1;
      while (e < w && step(density[r * w + e]) == s) ++e;
      if (s >= 0) {
        const double xa = grid.origin.x + static_cast<double>(c0 + c) * block;
        const double xb = grid.origin.x + static_cast<double>(c0 + e) * block;
        svg.rect(xs(xa), ys(yb), xs(xb) - xs(xa), ys(ya) - ys(yb), std::string("fill=\"") + kRamp[static_cast<std::size_t>(s)] + "\"");
      }
      c = e;
    }
  }
  svg.end_group();
  return layer;
}

void draw_prior_scale(SvgDocument& svg, double x, double y, double width, const PriorLayer& layer) {
  if (!layer.drawn) return;
  const double sw = width / static_cast<double>(kRamp.size());
  svg.text(x, y - 4, "prior, per km\u00b2 (cells of " + fixed_number(layer.block_m, 0) + " m)", R"(font-size="12")");
  for (std::size_t i = 0; i < kRamp.size(); ++i)
    svg.rect(x + sw * static_cast<double>(i), y, sw, 10, std::string("fill=\"") + kRamp[i] + "\" stroke=\"#999999\" stroke-width=\"0.5\"");
  svg.text(x, y + 23, "0", R"(font-size="11")");
  char top[32];
  std::snprintf(top, sizeof top, "%.3g", layer.max_density_km2);
  svg.text(x + width, y + 23, top, R"(text-anchor="end" font-size="11")");
}

}  // namespace sarbench
