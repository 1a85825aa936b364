#pragma once
// The furniture every plot shares: title, axes with ticks and labels, a
// legend, a colour palette, equal-aspect map scales and a scale bar.
#include <string>
#include <utility>
#include <vector>

#include "analysis/svg/axis_scale.hpp"
#include "analysis/svg/svg_document.hpp"

namespace sarbench {

struct PlotArea {
  double left, top, right, bottom;
  double width() const { return right - left; }
  double height() const { return bottom - top; }
};

void draw_title(SvgDocument& svg, const std::string& title);
void draw_axes(SvgDocument& svg, const PlotArea& area, const AxisScale& x, const AxisScale& y,
               const std::string& x_label, const std::string& y_label);

struct LegendEntry {
  enum class Symbol { line, dashed_line, dot, box, arrow } symbol;
  std::string label;
  std::string color;
};
// Width of the legend box for these entries.
double legend_width(const std::vector<LegendEntry>& entries);
// A framed legend with its top-right corner at (right, top).
void draw_legend(SvgDocument& svg, double right, double top, const std::vector<LegendEntry>& entries);

// Colour-blind-safe palette (Okabe-Ito), cycled.
const std::string& palette_color(std::size_t i);

// Scales for a map: the same pixels per metre on both axes, the data box
// centred in the area; y grows upwards.
std::pair<AxisScale, AxisScale> equal_aspect_scales(double x0, double x1, double y0, double y1, const PlotArea& area);
// A bar of a round length (1, 2, 5 x 10^k m) at most `max_px` long, left end at (x, y).
void draw_scale_bar(SvgDocument& svg, double x, double y, const AxisScale& x_scale, double max_px);

// Rough width of a label at 13 px, for sizing boxes.
double text_width(const std::string& s, double font_px = 13.0);

}  // namespace sarbench
