#pragma once
// The furniture every plot shares: title, axes with ticks and labels, a
// legend, a colour palette, equal-aspect map scales and a scale bar.
#include <string>
#include <utility>
#include <vector>

#include "analysis/svg/axis_scale.hpp"
#include "analysis/svg/svg_document.hpp"
#include "analysis/svg/text_metrics.hpp"
#include "analysis/plot/plots.hpp"

namespace sarbench {

struct PlotArea {
  double left, top, right, bottom;
  double width() const { return right - left; }
  double height() const { return bottom - top; }
};

// The title (bold, wrapped to two lines and shortened to fit the width)
// and under it a smaller subtitle (the figure's full identity, wrapped to
// three lines); returns the y below them where the plot may start.
double draw_title(SvgDocument& svg, const std::string& title, const std::string& subtitle = "");
// Axes with grid, ticks (every other label dropped while neighbours would
// touch) and labels; the y label clears the widest tick label.
void draw_axes(SvgDocument& svg, const PlotArea& area, const AxisScale& x, const AxisScale& y,
               const std::string& x_label, const std::string& y_label);

// The widest tick label of an axis (12 px).
double tick_label_width(const AxisScale& axis);
// Room left of a plot area for the y tick labels and the y axis label.
double y_axis_margin(const AxisScale& y);

// A legend row: its swatch draws the mark it stands for (same colour, shape
// and outline).
struct LegendEntry {
  // hatch: `color` is the fill reference (url(#id)) of the zones it stands for.
  enum class Symbol { line, dashed_line, dot, ring, box, hatch, square, diamond, arrow } symbol;
  std::string label;
  std::string color;
  std::string outline = "#333333";  // dot, square, diamond: the mark's stroke ("none": none)
  std::string dash = "";            // line: its stroke-dasharray (empty: solid)
};
// Labels wider than this wrap onto more lines.
constexpr double kLegendLabelMax = 230.0;
// Size of the legend box for these entries.
double legend_width(const std::vector<LegendEntry>& entries);
double legend_height(const std::vector<LegendEntry>& entries);
// A framed legend with its top-right corner at (right, top); returns its bottom.
double draw_legend(SvgDocument& svg, double right, double top, const std::vector<LegendEntry>& entries);

// Colour-blind-safe palette (Okabe-Ito), cycled.
const std::string& palette_color(std::size_t i);
// The dash pattern of the i-th curve: solid for the first 8 (one palette
// round), then dashed, then dotted, so that no two curves look alike up to 24.
std::string palette_dash(std::size_t i);
// ` stroke-dasharray="..."` for a dash pattern ("" when solid).
std::string dash_attribute(const std::string& dash);

// Scales for a map: the same pixels per metre on both axes, the data box
// centred in the area; y grows upwards.
std::pair<AxisScale, AxisScale> equal_aspect_scales(double x0, double x1, double y0, double y1, const PlotArea& area);
// A bar of a round length (1, 2, 5 x 10^k m) at most `max_px` long, left end at (x, y).
void draw_scale_bar(SvgDocument& svg, double x, double y, const AxisScale& x_scale, double max_px);

// A legend in rows across `width` (no frame), as many columns as fit;
// returns its bottom.
double legend_grid_height(const std::vector<LegendEntry>& entries, double width);
double draw_legend_grid(SvgDocument& svg, double left, double top, double width, const std::vector<LegendEntry>& entries);

// Where a line plot's legend goes: framed beside the plot when it fits,
// else in rows under the x axis label, the canvas made taller when the
// plot would get less than 200 px.
struct LineLegend {
  bool below = false;
  double right = 0;        // the plot area's right edge
  double plot_bottom = 0;  // the plot area's bottom
  double legend_top = 0;   // below: the rows' top
  int height = 0;          // the canvas height
};
LineLegend place_line_legend(const std::vector<LegendEntry>& entries, const PlotSize& size, double plot_top);

// A line plot's canvas: its title and subtitle drawn, the plot's top under
// them and its legend placed (place_line_legend; the canvas as tall as that
// needs).
struct LinePlotCanvas {
  SvgDocument svg;
  double plot_top;
  LineLegend place;
};
LinePlotCanvas line_plot_canvas(const std::string& title, const std::string& subtitle,
                                const std::vector<LegendEntry>& legend, const PlotSize& size);

// A lighter (t > 0, towards white) or darker (t < 0, towards black) shade of "#RRGGBB".
std::string shade_color(const std::string& color, double t);

}  // namespace sarbench
