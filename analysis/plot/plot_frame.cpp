#include "analysis/plot/plot_frame.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "analysis/number_format.hpp"

namespace sarbench {

namespace {
const std::string kAxis = R"(stroke="#333333" stroke-width="1")";
const std::string kGrid = R"(stroke="#e0e0e0" stroke-width="1")";
}  // namespace

namespace {
constexpr double kLegendRow = 16.0;  // one line of a legend label
constexpr double kLegendGap = 4.0;   // between entries

std::vector<std::string> legend_lines(const LegendEntry& e) { return wrap_text(e.label, kLegendLabelMax, 12, false, 3); }
}  // namespace

double draw_title(SvgDocument& svg, const std::string& title, const std::string& subtitle) {
  const double max_w = static_cast<double>(svg.width()) - 20.0;
  const double cx = svg.width() / 2.0;
  double y = 20;
  for (const std::string& line : wrap_text(title, max_w, 15, true, 2)) {
    svg.text(cx, y, line, R"(text-anchor="middle" font-size="15" font-weight="bold")");
    y += 18;
  }
  if (!subtitle.empty()) {
    y -= 2;
    for (const std::string& line : wrap_text(subtitle, max_w, 12, false, 3)) {
      svg.text(cx, y, line, R"(text-anchor="middle" font-size="12" fill="#444444")");
      y += 15;
    }
  }
  return y + 2;
}

double tick_label_width(const AxisScale& s) {
  double w = 0;
  for (double t : s.ticks()) w = std::max(w, text_width(s.label(t), 12));
  return w;
}

double y_axis_margin(const AxisScale& y) { return 8 + tick_label_width(y) + 8 + 16 + 6; }

void draw_axes(SvgDocument& svg, const PlotArea& a, const AxisScale& x, const AxisScale& y, const std::string& x_label,
               const std::string& y_label) {
  // Tick labels centred on their ticks: show every k-th so neighbours keep 8 px apart.
  const std::vector<double> xt = x.ticks();
  std::size_t stride = 1;
  for (; stride < xt.size(); ++stride) {
    bool fits = true;
    for (std::size_t i = stride; i < xt.size(); i += stride) {
      const double gap = std::abs(x(xt[i]) - x(xt[i - stride]));
      if (gap < (text_width(x.label(xt[i]), 12) + text_width(x.label(xt[i - stride]), 12)) / 2 + 8) fits = false;
    }
    if (fits) break;
  }
  for (std::size_t i = 0; i < xt.size(); ++i) {
    const double t = xt[i];
    const double px = x(t);
    svg.line(px, a.top, px, a.bottom, kGrid);
    svg.line(px, a.bottom, px, a.bottom + 5, kAxis);
    if (i % stride == 0) svg.text(px, a.bottom + 19, x.label(t), R"(text-anchor="middle" font-size="12")");
  }
  const std::vector<double> yt = y.ticks();
  std::size_t ystride = 1;
  while (ystride < yt.size() && yt.size() > 1 && std::abs(y(yt[ystride]) - y(yt[0])) < 16) ++ystride;
  for (std::size_t i = 0; i < yt.size(); ++i) {
    const double py = y(yt[i]);
    svg.line(a.left, py, a.right, py, kGrid);
    svg.line(a.left - 5, py, a.left, py, kAxis);
    if (i % ystride == 0) svg.text(a.left - 8, py + 4, y.label(yt[i]), R"(text-anchor="end" font-size="12")");
  }
  svg.rect(a.left, a.top, a.width(), a.height(), R"(fill="none" stroke="#333333" stroke-width="1")");
  svg.text((a.left + a.right) / 2.0, a.bottom + 40, x_label, R"(text-anchor="middle" font-size="13")");
  // The rotated label's glyphs lie left of its baseline; 4 px of descent to its right.
  const double cx = a.left - 8 - tick_label_width(y) - 8, cy = (a.top + a.bottom) / 2.0;
  svg.text(cx, cy, shorten_text(y_label, a.height(), 13),
           "text-anchor=\"middle\" font-size=\"13\" transform=\"rotate(-90 " + SvgDocument::num(cx) + " " +
               SvgDocument::num(cy) + ")\"");
}

double legend_width(const std::vector<LegendEntry>& entries) {
  double w = 0;
  for (const LegendEntry& e : entries)
    for (const std::string& line : legend_lines(e)) w = std::max(w, text_width(line, 12));
  return w + 44;
}

double legend_height(const std::vector<LegendEntry>& entries) {
  double h = 6;
  for (const LegendEntry& e : entries) h += kLegendRow * static_cast<double>(legend_lines(e).size()) + kLegendGap;
  return h + 4;
}

namespace {
// One entry: the swatch from x = sx, the label 30 px right of it; the
// entry's first line centred on row_top + kLegendRow / 2.
void draw_legend_entry(SvgDocument& svg, double sx, double row_top, const LegendEntry& e) {
  const std::vector<std::string> lines = legend_lines(e);
  const double y = row_top + kLegendRow / 2.0;
  const std::string c = e.color;
  const std::string outline = e.outline == "none" ? "" : " stroke=\"" + e.outline + "\"";
  switch (e.symbol) {
    case LegendEntry::Symbol::line:
      svg.line(sx, y, sx + 22, y, "stroke=\"" + c + "\" stroke-width=\"2.5\"" + dash_attribute(e.dash));
      break;
    case LegendEntry::Symbol::dashed_line:
      svg.line(sx, y, sx + 22, y, "stroke=\"" + c + "\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\"");
      break;
    case LegendEntry::Symbol::dot:
      svg.circle(sx + 11, y, 5, "fill=\"" + c + "\"" + outline);
      break;
    case LegendEntry::Symbol::ring:
      svg.circle(sx + 11, y, 3.5, "fill=\"#ffffff\" stroke=\"" + c + "\" stroke-width=\"2\"");
      break;
    case LegendEntry::Symbol::box:
      svg.rect(sx + 3, y - 6, 16, 12, "fill=\"" + c + "\" fill-opacity=\"0.5\" stroke=\"#333333\"");
      break;
    case LegendEntry::Symbol::hatch:
      svg.rect(sx + 3, y - 6, 16, 12, "fill=\"" + c + "\" fill-opacity=\"0.6\"" + outline + " stroke-width=\"1.5\"");
      break;
    case LegendEntry::Symbol::square:
      svg.rect(sx + 5, y - 6, 12, 12, "fill=\"" + c + "\"" + outline + (outline.empty() ? "" : " stroke-width=\"2\""));
      break;
    case LegendEntry::Symbol::diamond:
      svg.polygon({{sx + 11, y - 7}, {sx + 18, y}, {sx + 11, y + 7}, {sx + 4, y}},
                  "fill=\"" + c + "\"" + outline + (outline.empty() ? "" : " stroke-width=\"1.5\""));
      break;
    case LegendEntry::Symbol::arrow:
      svg.polygon({{sx + 4, y - 5}, {sx + 18, y}, {sx + 4, y + 5}}, "fill=\"" + c + "\"");
      break;
  }
  for (std::size_t k = 0; k < lines.size(); ++k)
    svg.text(sx + 30, y + 4 + kLegendRow * static_cast<double>(k), lines[k], R"(font-size="12")");
}

double entry_height(const LegendEntry& e) { return kLegendRow * static_cast<double>(legend_lines(e).size()) + kLegendGap; }

std::size_t grid_columns(const std::vector<LegendEntry>& entries, double width) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(width / (legend_width(entries) + 6)));
}
}  // namespace

double draw_legend(SvgDocument& svg, double right, double top, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return top;
  const double w = legend_width(entries);
  const double h = legend_height(entries);
  const double left = right - w;
  svg.rect(left, top, w, h, R"(fill="#ffffff" fill-opacity="0.9" stroke="#999999" stroke-width="1")");
  double row_top = top + 6;
  for (const LegendEntry& e : entries) {
    draw_legend_entry(svg, left + 8, row_top, e);
    row_top += entry_height(e);
  }
  return top + h;
}

double legend_grid_height(const std::vector<LegendEntry>& entries, double width) {
  const std::size_t cols = grid_columns(entries, width);
  double h = 0;
  for (std::size_t r = 0; r * cols < entries.size(); ++r) {
    double row = 0;
    for (std::size_t k = r * cols; k < std::min(entries.size(), (r + 1) * cols); ++k) row = std::max(row, entry_height(entries[k]));
    h += row;
  }
  return h;
}

double draw_legend_grid(SvgDocument& svg, double left, double top, double width, const std::vector<LegendEntry>& entries) {
  const std::size_t cols = grid_columns(entries, width);
  const double col_w = legend_width(entries) + 6;
  double row_top = top;
  for (std::size_t r = 0; r * cols < entries.size(); ++r) {
    double row = 0;
    for (std::size_t k = r * cols; k < std::min(entries.size(), (r + 1) * cols); ++k) {
      draw_legend_entry(svg, left + col_w * static_cast<double>(k - r * cols), row_top, entries[k]);
      row = std::max(row, entry_height(entries[k]));
    }
    row_top += row;
  }
  return row_top;
}

LineLegend place_line_legend(const std::vector<LegendEntry>& entries, const PlotSize& size, double plot_top) {
  LineLegend out;
  out.height = size.height;
  // Beside the plot when the frame fits under the title with room for a
  // plot 160 px high, else in rows under the x axis label.
  const double beside_room = static_cast<double>(size.height) - 50 - plot_top;
  if (legend_height(entries) <= beside_room && legend_width(entries) <= 0.45 * size.width) {
    out.right = static_cast<double>(size.width) - 20 - legend_width(entries);
    out.plot_bottom = static_cast<double>(size.height) - 50;
    return out;
  }
  out.below = true;
  out.right = static_cast<double>(size.width) - 20;
  const double grid_h = legend_grid_height(entries, static_cast<double>(size.width) - 20);
  // The plot keeps at least 200 px; the canvas grows when it must.
  const double plot_h = std::max(200.0, static_cast<double>(size.height) - 50 - plot_top - grid_h - 10);
  out.plot_bottom = plot_top + plot_h;
  out.legend_top = out.plot_bottom + 50;
  out.height = static_cast<int>(std::ceil(out.legend_top + grid_h + 6));
  out.height = std::max(out.height, size.height);
  return out;
}

LinePlotCanvas line_plot_canvas(const std::string& title, const std::string& subtitle,
                                const std::vector<LegendEntry>& legend, const PlotSize& size) {
  SvgDocument scratch(size.width, size.height, title);
  const double plot_top = draw_title(scratch, title, subtitle) + 8;
  const LineLegend place = place_line_legend(legend, size, plot_top);
  LinePlotCanvas out{SvgDocument(size.width, place.height, title), plot_top, place};
  draw_title(out.svg, title, subtitle);
  return out;
}

std::string shade_color(const std::string& color, double t) {
  if (color.size() != 7 || color[0] != '#') return color;
  std::string out = "#";
  for (int k = 0; k < 3; ++k) {
    const double v = std::stoi(color.substr(1 + 2 * k, 2), nullptr, 16);
    const double m = t >= 0 ? v + (255.0 - v) * t : v * (1.0 + t);
    static const char* hex = "0123456789ABCDEF";
    const int iv = std::clamp(static_cast<int>(std::lround(m)), 0, 255);
    out += hex[iv / 16];
    out += hex[iv % 16];
  }
  return out;
}

const std::string& palette_color(std::size_t i) {
  static const std::array<std::string, 8> colors = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                    "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  return colors[i % colors.size()];
}

std::string palette_dash(std::size_t i) {
  static const std::array<std::string, 3> dashes = {"", "7 3", "2 2"};
  return dashes[(i / 8) % dashes.size()];
}

std::string dash_attribute(const std::string& dash) { return dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\""; }

std::pair<AxisScale, AxisScale> equal_aspect_scales(double x0, double x1, double y0, double y1, const PlotArea& a) {
  const double dx = std::max(x1 - x0, 1e-9), dy = std::max(y1 - y0, 1e-9);
  const double k = std::min(a.width() / dx, a.height() / dy);
  const double padx = (a.width() / k - dx) / 2.0, pady = (a.height() / k - dy) / 2.0;
  return {AxisScale(x0 - padx, x1 + padx, a.left, a.right), AxisScale(y0 - pady, y1 + pady, a.bottom, a.top)};
}

void draw_scale_bar(SvgDocument& svg, double x, double y, const AxisScale& xs, double max_px) {
  const double px_per_m = std::abs(xs(1.0) - xs(0.0));
  if (!(px_per_m > 0)) return;
  // The longest 1, 2 or 5 x 10^k metres that fits.
  const double fit = max_px / px_per_m;
  const double p = std::pow(10.0, std::floor(std::log10(fit)));
  double len = p;
  for (double m : {2.0, 5.0})
    if (m * p <= fit) len = m * p;
  const double w = len * px_per_m;
  svg.rect(x, y - 4, w / 2.0, 4, R"(fill="#333333")");
  svg.rect(x + w / 2.0, y - 4, w / 2.0, 4, R"(fill="#ffffff" stroke="#333333" stroke-width="1")");
  svg.rect(x, y - 4, w, 4, R"(fill="none" stroke="#333333" stroke-width="1")");
  svg.text(x + w / 2.0, y - 8, exact_number(len) + " m", R"(text-anchor="middle" font-size="12")");
}

}  // namespace sarbench
