// POS against time (or distance flown): for each algorithm the mean, over its trials, of the
// probability of success reached by each moment of the flight (a trial's
// curve holds after its last point: the search is over).
#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/analysis_error.hpp"
#include "analysis/number_format.hpp"
#include "analysis/plot/group_labels.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/plot/trial_artifacts.hpp"

namespace sarbench {

std::string plot_pos_svg(const std::vector<ResultsSet>& sets, PlotSize size, const std::string& x,
                         const std::optional<std::vector<std::string>>& by) {
  struct Series {
    std::string label;
    std::vector<std::vector<std::array<double, 3>>> curves;
    double poa = NAN;  // mean over the trials: the POS a search of the whole area reaches
  };
  // The groups every figure uses (analysis/report/grouping.hpp): one per
  // experiment, algorithm and every parameter that varies, or `by`; two
  // runs of different experiments are never one curve.
  if (by)
    for (const ResultsSet& set : sets) require_columns(set, *by, "--by");
  std::vector<RowRef> rows;
  for (const RowRef& r : all_rows(sets))
    if (r.cell("status") == "ok" && !r.cell("pos").empty()) rows.push_back(r);
  if (rows.empty()) throw AnalysisInputError("plot pos: no successful trial has a pos (run with a target)");
  const std::vector<Section> sections = make_sections(rows, by);
  std::vector<Series> series;
  double t_max = 0.0, pos_max = 0.0;
  double t_last_gain = 0.0;  // the last moment any curve still rises
  const bool by_distance = x == "distance";
  for (const LabelledGroup& g : label_groups(sections)) {
    Series s{g.label, {}, NAN};
    double poa_sum = 0.0;
    std::size_t poa_n = 0;
    for (const RowRef& r : g.group->rows) {
      if (const auto p = r.number("poa")) poa_sum += *p, ++poa_n;
      auto curve = read_trial_curve(*r.set, std::stoull(r.cell("trial")));
      // The x column: time_s or distance_m.
      if (by_distance)
        for (auto& c : curve) c[0] = c[1];
      for (std::size_t k = 0; k < curve.size(); ++k) {
        t_max = std::max(t_max, curve[k][0]), pos_max = std::max(pos_max, curve[k][2]);
        if (k == 0 || curve[k][2] > curve[k - 1][2]) t_last_gain = std::max(t_last_gain, curve[k][0]);
      }
      s.curves.push_back(std::move(curve));
    }
    if (poa_n) s.poa = poa_sum / static_cast<double>(poa_n), pos_max = std::max(pos_max, s.poa);
    series.push_back(std::move(s));
  }
  // The axis ends where the data stops rising (a little after), not at
  // the end of the longest flight or budget: the curves are flat beyond.
  const double x_end = t_last_gain > 0.0 ? std::min(t_max, t_last_gain * 1.05) : t_max;
  const double x_max = x_end > 0.0 ? x_end : 1.0;

  const std::string title =
      by_distance ? "Probability of success against distance flown" : "Probability of success against time";
  // Kilometres on the axis once the flights are long; minutes past 10 min, hours past 2 h.
  const double unit = by_distance ? (x_max >= 5000.0 ? 1000.0 : 1.0) : x_max > 7200.0 ? 3600.0 : x_max > 600.0 ? 60.0 : 1.0;
  const std::string x_label = by_distance ? (unit > 1.0 ? "distance flown (km)" : "distance flown (m)")
                              : unit == 3600.0 ? "time since takeoff (h)"
                              : unit == 60.0   ? "time since takeoff (min)"
                                               : "time since takeoff (s)";
  std::string experiments;
  for (const Section& s : sections)
    if (!s.experiment.empty()) experiments += (experiments.empty() ? "" : ", ") + s.experiment;
  const std::string subtitle = "mean over each group's successful trials" +
                               (experiments.empty() ? std::string() : ", experiment " + experiments) +
                               "; dashed: POA, the ceiling";
  // The x domain first (ticks do not depend on pixels); the legend's
  // final POS is each group's mean at the axis end.
  const AxisScale x_domain(0, x_max / unit, 0, 1);
  auto mean_at = [](const Series& s, double t, std::vector<std::size_t>& at) {
    double sum = 0.0;
    for (std::size_t c = 0; c < s.curves.size(); ++c) {
      const auto& curve = s.curves[c];
      while (at[c] + 1 < curve.size() && curve[at[c] + 1][0] <= t) ++at[c];
      if (!curve.empty() && curve[at[c]][0] <= t) sum += curve[at[c]][2];
    }
    return sum / static_cast<double>(s.curves.size());
  };
  bool shared_poa = true;
  for (const Series& s : series)
    if (!(std::abs(s.poa - series.front().poa) <= 1e-9)) shared_poa = false;
  // Each group's final POS, in percent at the precision that tells them apart.
  std::vector<double> finals;
  for (const Series& s : series) {
    std::vector<std::size_t> at(s.curves.size(), 0);
    finals.push_back(100.0 * mean_at(s, x_domain.hi() * unit, at));
  }
  const int final_decimals = column_decimals(finals, "pos");
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < series.size(); ++i)
    legend.push_back({LegendEntry::Symbol::line, series[i].label + " (" + fixed_number(finals[i], final_decimals) + " %)",
                      palette_color(i), "#333333", palette_dash(i)});
  if (!shared_poa) legend.push_back({LegendEntry::Symbol::dashed_line, "POA (ceiling)", "#555555"});

  auto [svg, plot_top, place] = line_plot_canvas(title, subtitle, legend, size);
  const AxisScale ys = AxisScale(0, 100.0 * std::max(pos_max, 1e-9), 1, 0).nice();
  const PlotArea area{std::max(60.0, y_axis_margin(ys)), plot_top, place.right, place.plot_bottom};
  const AxisScale xs(x_domain.lo(), x_domain.hi(), area.left, area.right);
  const AxisScale yp(ys.lo(), ys.hi(), area.bottom, area.top);
  draw_axes(svg, area, xs, yp, x_label, "POS (%)");
  // The POA ceilings: one grey line, labelled, when every group shares it;
  // else each group's in its colour.
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double poa = series[i].poa;
    if (!std::isfinite(poa) || (shared_poa && i > 0)) continue;
    const std::string color = shared_poa ? "#555555" : palette_color(i);
    svg.line(area.left, yp(100.0 * poa), area.right, yp(100.0 * poa),
             "stroke=\"" + color + R"(" stroke-width="1.5" stroke-dasharray="6 4")");
    if (shared_poa)
      svg.text(area.left + 6, yp(100.0 * poa) - 5,
               "POA " + fixed_number(100.0 * poa, column_decimals({100.0 * poa}, "poa")) + " % (ceiling)",
               R"(font-size="12" fill="#555555")");
  }
  constexpr int kSteps = 400;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    std::vector<Point2> pts;
    std::vector<std::size_t> at(s.curves.size(), 0);
    for (int k = 0; k <= kSteps; ++k) {
      const double t = (xs.lo() + (xs.hi() - xs.lo()) * k / kSteps) * unit;
      pts.push_back({xs(t / unit), yp(100.0 * mean_at(s, t, at))});
    }
    svg.polyline(pts, "fill=\"none\" stroke=\"" + palette_color(i) + "\" stroke-width=\"2\"" + dash_attribute(palette_dash(i)));
  }
  if (place.below)
    draw_legend_grid(svg, 10, place.legend_top, static_cast<double>(size.width) - 20, legend);
  else
    draw_legend(svg, size.width - 10, area.top, legend);
  return svg.str();
}

}  // namespace sarbench
