// The optimum-speed curve of a vehicle profile: energy per metre against
// speed, with the measured Iris polynomial it was fitted to, the minimum
// (best-range speed) marked.
#include <algorithm>

#include "analysis/number_format.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "core/energy/speed_curve.hpp"

namespace sarbench {

std::string plot_energy_curve_svg(const VehicleProfile& profile, double max_speed, PlotSize size) {
  const PowerModel model(profile);
  const std::vector<SpeedPoint> curve = energy_per_metre(model, max_speed, 0.1);
  const SpeedPoint best = best_range_speed(model, max_speed);
  const std::string title = "Energy per metre against speed";
  SvgDocument svg(size.width, size.height, title);
  const double title_bottom = draw_title(svg, title, "vehicle profile " + profile.name);
  // From 2 m/s: below it hover power over a small speed runs off the scale.
  const double v0 = 2.0;
  double y_max = 0.0;
  for (const SpeedPoint& p : curve)
    if (p.speed_m_s >= v0) y_max = std::max({y_max, p.j_per_m, di_franco_iris_power_w(p.speed_m_s) / p.speed_m_s});
  const AxisScale y_domain = AxisScale(0, y_max, 1, 0).nice();
  const PlotArea area{std::max(60.0, y_axis_margin(y_domain)), title_bottom + 8, static_cast<double>(size.width) - 20,
                      static_cast<double>(size.height) - 50};
  const AxisScale xs = AxisScale(0, max_speed, area.left, area.right).nice();
  const AxisScale ys(y_domain.lo(), y_domain.hi(), area.bottom, area.top);
  draw_axes(svg, area, xs, ys, "horizontal speed (m/s)", "energy per metre (J/m)");
  std::vector<Point2> model_pts, measured_pts;
  for (const SpeedPoint& p : curve) {
    if (p.speed_m_s < v0) continue;
    model_pts.push_back({xs(p.speed_m_s), ys(p.j_per_m)});
    measured_pts.push_back({xs(p.speed_m_s), ys(di_franco_iris_power_w(p.speed_m_s) / p.speed_m_s)});
  }
  const std::string c0 = palette_color(0), c1 = palette_color(1);
  svg.polyline(measured_pts, "fill=\"none\" stroke=\"" + c1 + R"(" stroke-width="2" stroke-dasharray="6 4")");
  svg.polyline(model_pts, "fill=\"none\" stroke=\"" + c0 + R"(" stroke-width="2.5")");
  const double bx = xs(best.speed_m_s), by = ys(best.j_per_m);
  svg.line(bx, by, bx, area.bottom, R"(stroke="#555" stroke-dasharray="2 3")");
  svg.circle(bx, by, 5, "fill=\"" + c0 + "\"");
  svg.text(bx + 8, by + 20,
           "minimum " + fixed_number(best.j_per_m, 1) + " J/m at " + fixed_number(best.speed_m_s, 1) + " m/s (" +
               fixed_number(best.power_w, 0) + " W)",
           R"(font-size="13")");
  draw_legend(svg, size.width - 20, area.top,
              {{LegendEntry::Symbol::line, "model: momentum theory + profile + parasitic", c0},
               {LegendEntry::Symbol::dashed_line, "Di Franco & Buttazzo, measured Iris", c1}});
  return svg.str();
}

}  // namespace sarbench
