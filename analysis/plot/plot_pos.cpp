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
  const bool by_distance = x == "distance";
  for (const LabelledGroup& g : label_groups(sections)) {
    Series s{g.label, {}};
    for (const RowRef& r : g.group->rows) {
      auto curve = read_trial_curve(*r.set, std::stoull(r.cell("trial")));
      // The x column: time_s or distance_m.
      if (by_distance)
        for (auto& c : curve) c[0] = c[1];
      for (const auto& c : curve) t_max = std::max(t_max, c[0]), pos_max = std::max(pos_max, c[2]);
      s.curves.push_back(std::move(curve));
    }
    series.push_back(std::move(s));
  }
  if (!(t_max > 0.0)) t_max = 1.0;

  const std::string title =
      by_distance ? "Probability of success against distance flown" : "Probability of success against time";
  // Kilometres on the axis once the flights are long.
  const double unit = by_distance && t_max >= 5000.0 ? 1000.0 : 1.0;
  SvgDocument svg(size.width, size.height, title);
  draw_title(svg, title);
  double legend_w = 0;
  for (const Series& s : series) legend_w = std::max(legend_w, text_width(s.label + " (100.0 %)", 12) + 44);
  const PlotArea area{75, 40, static_cast<double>(size.width) - 20 - legend_w - 10,
                      static_cast<double>(size.height) - 60};
  const AxisScale xs = AxisScale(0, t_max / unit, area.left, area.right).nice();
  const AxisScale ys = AxisScale(0, 100.0 * std::max(pos_max, 1e-9), area.bottom, area.top).nice();
  draw_axes(svg, area, xs, ys,
            !by_distance ? "time since takeoff (s)" : unit > 1.0 ? "distance flown (km)" : "distance flown (m)", "POS (%)");
  constexpr int kSteps = 400;
  std::vector<LegendEntry> legend;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    const std::string color = palette_color(i);
    std::vector<Point2> pts;
    std::vector<std::size_t> at(s.curves.size(), 0);
    double last = 0.0;
    for (int k = 0; k <= kSteps; ++k) {
      const double t = (xs.lo() + (xs.hi() - xs.lo()) * k / kSteps) * unit;
      double sum = 0.0;
      for (std::size_t c = 0; c < s.curves.size(); ++c) {
        const auto& curve = s.curves[c];
        while (at[c] + 1 < curve.size() && curve[at[c] + 1][0] <= t) ++at[c];
        if (!curve.empty() && curve[at[c]][0] <= t) sum += curve[at[c]][2];
      }
      last = sum / static_cast<double>(s.curves.size());
      pts.push_back({xs(t / unit), ys(100.0 * last)});
    }
    svg.polyline(pts, "fill=\"none\" stroke=\"" + color + R"(" stroke-width="2")");
    legend.push_back({LegendEntry::Symbol::line, s.label + " (" + fixed_number(100.0 * last, 1) + " %)", color});
  }
  draw_legend(svg, size.width - 10, area.top, legend);
  return svg.str();
}

}  // namespace sarbench
