#include "analysis/plot/plot_frame.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "analysis/number_format.hpp"

namespace sarbench {

namespace {
const std::string kAxis = R"(stroke="#333333" stroke-width="1")";
const std::string kGrid = R"(stroke="#e0e0e0" stroke-width="1")";
}  // namespace

double text_width(const std::string& s, double font_px) { return static_cast<double>(s.size()) * font_px * 0.58; }

void draw_title(SvgDocument& svg, const std::string& title) {
  svg.text(svg.width() / 2.0, 22, title, R"(text-anchor="middle" font-size="15" font-weight="bold")");
}

void draw_axes(SvgDocument& svg, const PlotArea& a, const AxisScale& x, const AxisScale& y, const std::string& x_label,
               const std::string& y_label) {
  for (double t : x.ticks()) {
    const double px = x(t);
    svg.line(px, a.top, px, a.bottom, kGrid);
    svg.line(px, a.bottom, px, a.bottom + 5, kAxis);
    svg.text(px, a.bottom + 19, x.label(t), R"(text-anchor="middle" font-size="12")");
  }
  for (double t : y.ticks()) {
    const double py = y(t);
    svg.line(a.left, py, a.right, py, kGrid);
    svg.line(a.left - 5, py, a.left, py, kAxis);
    svg.text(a.left - 8, py + 4, y.label(t), R"(text-anchor="end" font-size="12")");
  }
  svg.rect(a.left, a.top, a.width(), a.height(), R"(fill="none" stroke="#333333" stroke-width="1")");
  svg.text((a.left + a.right) / 2.0, a.bottom + 40, x_label, R"(text-anchor="middle" font-size="13")");
  const double cx = a.left - 48, cy = (a.top + a.bottom) / 2.0;
  svg.text(cx, cy, y_label,
           "text-anchor=\"middle\" font-size=\"13\" transform=\"rotate(-90 " + SvgDocument::num(cx) + " " +
               SvgDocument::num(cy) + ")\"");
}

double legend_width(const std::vector<LegendEntry>& entries) {
  double w = 0;
  for (const LegendEntry& e : entries) w = std::max(w, text_width(e.label, 12));
  return w + 44;
}

void draw_legend(SvgDocument& svg, double right, double top, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const double w = legend_width(entries);
  const double row = 18, h = row * static_cast<double>(entries.size()) + 8;
  const double left = right - w;
  svg.rect(left, top, w, h, R"(fill="#ffffff" fill-opacity="0.9" stroke="#999999" stroke-width="1")");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double y = top + 4 + row * static_cast<double>(i) + row / 2.0;
    const double sx = left + 8;
    const std::string c = e.color;
    switch (e.symbol) {
      case LegendEntry::Symbol::line:
        svg.line(sx, y, sx + 22, y, "stroke=\"" + c + "\" stroke-width=\"2.5\"");
        break;
      case LegendEntry::Symbol::dashed_line:
        svg.line(sx, y, sx + 22, y, "stroke=\"" + c + "\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\"");
        break;
      case LegendEntry::Symbol::dot:
        svg.circle(sx + 11, y, 5, "fill=\"" + c + "\" stroke=\"#333333\"");
        break;
      case LegendEntry::Symbol::box:
        svg.rect(sx + 3, y - 6, 16, 12, "fill=\"" + c + "\" fill-opacity=\"0.5\" stroke=\"#333333\"");
        break;
      case LegendEntry::Symbol::arrow:
        svg.polygon({{sx + 4, y - 5}, {sx + 18, y}, {sx + 4, y + 5}}, "fill=\"" + c + "\"");
        break;
    }
    svg.text(sx + 30, y + 4, e.label, R"(font-size="12")");
  }
}

const std::string& palette_color(std::size_t i) {
  static const std::array<std::string, 8> colors = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                    "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  return colors[i % colors.size()];
}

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
