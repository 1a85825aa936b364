// Cumulative success: for each planner the share of all its trials that
// reached the goal within x iterations (or milliseconds). Failed, timed-out
// and errored trials stay in the denominator, so curves end at the success
// rate.
#include <algorithm>
#include <cmath>

#include "analysis/analysis_error.hpp"
#include "analysis/columns.hpp"
#include "analysis/number_format.hpp"
#include "analysis/plot/group_labels.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/report/group_summary.hpp"

namespace sarbench {

std::string plot_success_svg(const std::vector<ResultsSet>& sets, const std::string& x_metric, bool log_x,
                             PlotSize size) {
  const std::vector<RowRef> rows = all_rows(sets);
  const std::vector<Section> sections = make_sections(rows, std::nullopt);
  struct Curve {
    std::string label;
    std::vector<double> x;  // sorted values of the successful trials
    std::size_t total;
  };
  std::vector<Curve> curves;
  double lo = INFINITY, hi = -INFINITY;
  for (const LabelledGroup& g : label_groups(sections)) {
    std::vector<double> x = ok_values(g.group->rows, x_metric);
    if (log_x) x.erase(std::remove_if(x.begin(), x.end(), [](double v) { return !(v > 0); }), x.end());
    const std::size_t total = g.group->rows.size();
    if (x.empty() && g.group->rows.front().cell(x_metric).empty() && g.group->rows.front().cell("kind") != "reach")
      continue;  // e.g. coverage trials have no iterations
    std::sort(x.begin(), x.end());
    for (double v : x) lo = std::min(lo, v), hi = std::max(hi, v);
    curves.push_back({g.label, x, total});
  }
  if (curves.empty() || !std::isfinite(lo))
    throw AnalysisInputError("plot success: no successful trial has a value of " + x_metric);

  const std::string title = "Cumulative success rate against " + column_label(x_metric);
  std::string experiments;
  for (const Section& s : sections)
    if (!s.experiment.empty()) experiments += (experiments.empty() ? "" : ", ") + s.experiment;
  const std::string subtitle = "failed, timed-out and errored trials count in the denominator" +
                               (experiments.empty() ? std::string() : "; experiment " + experiments);
  // Each planner's success rate, in percent at the precision that tells them apart.
  std::vector<double> rates;
  for (const Curve& c : curves) rates.push_back(100.0 * static_cast<double>(c.x.size()) / static_cast<double>(c.total));
  const int rate_decimals = column_decimals(rates, "success_rate");
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < curves.size(); ++i)
    legend.push_back({LegendEntry::Symbol::line, curves[i].label + " (" + fixed_number(rates[i], rate_decimals) + " %)",
                      palette_color(i), "#333333", palette_dash(i)});
  auto [svg, plot_top, place] = line_plot_canvas(title, subtitle, legend, size);
  const AxisScale ys0(0, 100, 1, 0);
  const PlotArea area{std::max(60.0, y_axis_margin(ys0)), plot_top, place.right, place.plot_bottom};
  const AxisScale xs =
      (log_x ? AxisScale(lo, hi, area.left, area.right, true) : AxisScale(0, hi, area.left, area.right)).nice();
  const AxisScale ys(0, 100, area.bottom, area.top);
  draw_axes(svg, area, xs, ys, column_label(x_metric) + (log_x ? ", log scale" : ""), "trials solved (%)");

  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Curve& c = curves[i];
    const std::string color = palette_color(i);
    const double n = static_cast<double>(c.total);
    std::vector<Point2> pts = {{xs(xs.lo()), ys(0)}};
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      const double px = xs(c.x[k]);
      pts.push_back({px, pts.back().second});
      pts.push_back({px, ys(100.0 * static_cast<double>(k + 1) / n)});
    }
    pts.push_back({xs(xs.hi()), pts.back().second});
    svg.polyline(pts, "fill=\"none\" stroke=\"" + color + "\" stroke-width=\"2\"" + dash_attribute(palette_dash(i)));
  }
  if (place.below)
    draw_legend_grid(svg, 10, place.legend_top, static_cast<double>(size.width) - 20, legend);
  else
    draw_legend(svg, size.width - 10, area.top, legend);
  return svg.str();
}

}  // namespace sarbench
