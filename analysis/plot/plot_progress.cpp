// Anytime planners' progress: for each planner configuration, the median
// over its optimising trials of the best path's cost held at each moment of
// planning (DIR/progress/<trial>.csv), with the interquartile band, and
// under it the share of the trials holding a path by then. A run's curve
// holds after its last sample (it stopped, by an iteration or time limit).
#include <algorithm>
#include <cmath>

#include "analysis/analysis_error.hpp"
#include "analysis/number_format.hpp"
#include "analysis/plot/group_labels.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/plot/trial_artifacts.hpp"
#include "analysis/statistics.hpp"
#include "core/planners/plan_progress.hpp"

namespace sarbench {

namespace {

double cost_of(const ProgressSample& s, bool by_time) { return by_time ? s.best_flight_time_s : s.best_length_m; }

}  // namespace

std::string plot_progress_svg(const std::vector<ResultsSet>& sets, PlotSize size, const std::string& cost,
                              const std::optional<std::vector<std::string>>& by) {
  if (by)
    for (const ResultsSet& set : sets) require_columns(set, *by, "--by");
  std::vector<RowRef> rows;
  bool all_flight_time = true;
  for (const RowRef& r : all_rows(sets)) {
    if (r.cell("kind") != "reach" || r.cell("objective").empty()) continue;
    rows.push_back(r);
    all_flight_time = all_flight_time && r.cell("objective") == "flight_time";
  }
  if (rows.empty())
    throw AnalysisInputError("plot progress: no optimising reach trial (give a planner an \"objective\")");
  const bool by_time = cost == "flight_time" || (cost.empty() && all_flight_time);

  struct Series {
    std::string label;
    std::vector<std::vector<ProgressSample>> curves;
  };
  const std::vector<Section> sections = make_sections(rows, by);
  std::vector<Series> series;
  double t_max = 0.0, c_min = INFINITY, c_max = -INFINITY;
  for (const LabelledGroup& g : label_groups(sections)) {
    Series s{g.label, {}};
    for (const RowRef& r : g.group->rows) {
      const std::string& trial = r.cell("trial");
      auto curve = read_trial_progress(*r.set, std::stoull(trial));
      if (!curve)
        throw AnalysisInputError(r.set->name + ": progress/" + trial + ".csv: missing (an optimising trial writes it)");
      for (const ProgressSample& p : *curve) {
        t_max = std::max(t_max, p.time_s);
        const double c = cost_of(p, by_time);
        if (std::isfinite(c)) c_min = std::min(c_min, c), c_max = std::max(c_max, c);
      }
      s.curves.push_back(std::move(*curve));
    }
    series.push_back(std::move(s));
  }
  if (!std::isfinite(c_min)) throw AnalysisInputError("plot progress: no trial found a path");
  const double x_max = t_max > 0.0 ? t_max : 1.0;
  const double unit = x_max < 1.0 ? 1e-3 : 1.0;  // milliseconds for short runs
  const std::string x_label = unit < 1.0 ? "planning time (ms)" : "planning time (s)";
  const std::string y_label = by_time ? "flight time (s)" : "length (m)";
  const std::string title = by_time ? "Best flight time against planning time" : "Best path length against planning time";
  std::string experiments;
  for (const Section& s : sections)
    if (!s.experiment.empty()) experiments += (experiments.empty() ? "" : ", ") + s.experiment;
  const std::string subtitle = "median over each group's trials holding a path, band: interquartile range" +
                               (experiments.empty() ? std::string() : ", experiment " + experiments) +
                               "; below: share of the trials holding a path";

  // Each group at time t: the costs of the runs holding a path, and the share.
  constexpr int kSteps = 300;
  struct AtTime {
    double q1, median, q3, solved;
  };
  auto at_time = [&](const Series& s, double t) {
    std::vector<double> costs;
    for (const auto& curve : s.curves) {
      const ProgressSample* p = progress_at(curve, t);
      if (p && std::isfinite(cost_of(*p, by_time))) costs.push_back(cost_of(*p, by_time));
    }
    AtTime c{NAN, NAN, NAN, s.curves.empty() ? 0.0 : 100.0 * static_cast<double>(costs.size()) / s.curves.size()};
    if (!costs.empty()) {
      c.q1 = quantile(costs, 0.25);
      c.median = quantile(costs, 0.5);
      c.q3 = quantile(costs, 0.75);
    }
    return c;
  };
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const AtTime end = at_time(series[i], x_max);
    legend.push_back({LegendEntry::Symbol::line,
                      series[i].label + " (" + fixed_number(end.median, 1) + (by_time ? " s" : " m") + ", " +
                          fixed_number(end.solved, 0) + " % solved)",
                      palette_color(i), "#333333", palette_dash(i)});
  }

  auto [svg, plot_top, place] = line_plot_canvas(title, subtitle, legend, size);
  const double pad = 0.05 * std::max(c_max - c_min, 1e-9);
  const AxisScale ys = AxisScale(std::max(0.0, c_min - pad), c_max + pad, 1, 0).nice();
  const AxisScale ss = AxisScale(0, 100, 1, 0);
  const double left = std::max(60.0, std::max(y_axis_margin(ys), y_axis_margin(ss)));
  // Cost above (three quarters), share solved below.
  const double gap = 44;
  const double split = plot_top + 0.68 * (place.plot_bottom - plot_top - gap);
  const PlotArea top{left, plot_top, place.right, split};
  const PlotArea bottom{left, split + gap, place.right, place.plot_bottom};
  const AxisScale xs(0, x_max / unit, top.left, top.right);
  const AxisScale yp(ys.lo(), ys.hi(), top.bottom, top.top);
  const AxisScale sp(0, 100, bottom.bottom, bottom.top);
  draw_axes(svg, top, xs, yp, "", y_label);
  draw_axes(svg, bottom, xs, sp, x_label, "solved (%)");
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::vector<Point2> median, band_hi, band_lo, solved;
    for (int k = 0; k <= kSteps; ++k) {
      const double t = x_max * k / kSteps;
      const AtTime c = at_time(series[i], t);
      solved.push_back({xs(t / unit), sp(c.solved)});
      if (!std::isfinite(c.median)) continue;
      median.push_back({xs(t / unit), yp(c.median)});
      band_hi.push_back({xs(t / unit), yp(c.q3)});
      band_lo.push_back({xs(t / unit), yp(c.q1)});
    }
    if (median.empty()) continue;
    std::vector<Point2> band = band_hi;
    band.insert(band.end(), band_lo.rbegin(), band_lo.rend());
    svg.polygon(band, "fill=\"" + palette_color(i) + R"(" fill-opacity="0.18" stroke="none")");
    svg.polyline(median, "fill=\"none\" stroke=\"" + palette_color(i) + "\" stroke-width=\"2\"" +
                             dash_attribute(palette_dash(i)));
    svg.polyline(solved, "fill=\"none\" stroke=\"" + palette_color(i) + "\" stroke-width=\"1.5\"" +
                             dash_attribute(palette_dash(i)));
  }
  if (place.below)
    draw_legend_grid(svg, 10, place.legend_top, static_cast<double>(size.width) - 20, legend);
  else
    draw_legend(svg, size.width - 10, top.top, legend);
  return svg.str();
}

}  // namespace sarbench
