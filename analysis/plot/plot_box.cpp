// Box plots of one metric, one box per group: Q1 to Q3, the median, Tukey
// whiskers (furthest value within 1.5 IQR) and the outliers beyond them.
#include <algorithm>
#include <cmath>

#include "analysis/analysis_error.hpp"
#include "analysis/columns.hpp"
#include "analysis/plot/group_labels.hpp"
#include "analysis/plot/plot_frame.hpp"
#include "analysis/plot/plots.hpp"
#include "analysis/report/group_summary.hpp"

namespace sarbench {

std::string plot_box_svg(const std::vector<ResultsSet>& sets, const std::string& metric,
                         const std::optional<std::vector<std::string>>& by, PlotSize size) {
  for (const ResultsSet& s : sets) {
    require_columns(s, {metric}, "--metric");
    if (by) require_columns(s, *by, "--by");
  }
  if (!is_metric_column(metric)) throw AnalysisInputError("--metric: \"" + metric + "\" is not a numeric metric");
  const std::vector<RowRef> rows = all_rows(sets);
  const std::vector<Section> sections = make_sections(rows, by);
  const std::vector<LabelledGroup> groups = label_groups(sections);

  std::vector<std::vector<double>> values;
  double lo = INFINITY, hi = -INFINITY;
  for (const LabelledGroup& g : groups) {
    values.push_back(ok_values(g.group->rows, metric));
    for (double v : values.back()) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) throw AnalysisInputError("--metric " + metric + ": no successful trial has a value");

  const std::string title = column_label(metric) + " by group (successful trials)";
  SvgDocument svg(size.width, size.height, title);
  draw_title(svg, title);
  std::size_t longest = 0;
  for (const LabelledGroup& g : groups) longest = std::max(longest, g.label.size());
  const bool rotate = groups.size() > 4 || longest > 14;
  const double label_room = rotate ? std::min(180.0, 10 + text_width(std::string(longest, 'x'), 12) * 0.72) : 30;
  const PlotArea area{80, 40, static_cast<double>(size.width) - 20, static_cast<double>(size.height) - 30 - label_room};
  const AxisScale ys = AxisScale(lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo), area.bottom, area.top).nice();

  for (double t : ys.ticks()) {
    svg.line(area.left, ys(t), area.right, ys(t), R"(stroke="#e0e0e0" stroke-width="1")");
    svg.line(area.left - 5, ys(t), area.left, ys(t), R"(stroke="#333333" stroke-width="1")");
    svg.text(area.left - 8, ys(t) + 4, ys.label(t), R"(text-anchor="end" font-size="12")");
  }
  svg.rect(area.left, area.top, area.width(), area.height(), R"(fill="none" stroke="#333333" stroke-width="1")");
  const double cy = (area.top + area.bottom) / 2;
  svg.text(area.left - 55, cy, column_label(metric),
           "text-anchor=\"middle\" font-size=\"13\" transform=\"rotate(-90 " + SvgDocument::num(area.left - 55) + " " +
               SvgDocument::num(cy) + ")\"");

  const double slot = area.width() / static_cast<double>(groups.size());
  const double bw = std::min(60.0, slot * 0.5);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const double cx = area.left + slot * (static_cast<double>(i) + 0.5);
    const std::string color = palette_color(i);
    std::vector<double> v = values[i];
    std::sort(v.begin(), v.end());
    if (rotate)
      svg.text(cx + 4, area.bottom + 14, groups[i].label,
               "text-anchor=\"end\" font-size=\"12\" transform=\"rotate(-35 " + SvgDocument::num(cx + 4) + " " +
                   SvgDocument::num(area.bottom + 14) + ")\"");
    else
      svg.text(cx, area.bottom + 18, groups[i].label, R"(text-anchor="middle" font-size="12")");
    const StatusCounts counts = count_statuses(groups[i].group->rows);
    svg.text(cx, area.top + 14, "n=" + std::to_string(v.size()) + "/" + std::to_string(counts.total),
             R"(text-anchor="middle" font-size="11" fill="#555555")");
    if (v.empty()) {
      svg.text(cx, cy, "no ok trial", R"(text-anchor="middle" font-size="11" fill="#555555")");
      continue;
    }
    const double q1 = quantile(v, 0.25), q3 = quantile(v, 0.75), med = quantile(v, 0.5);
    const double iqr = q3 - q1;
    double wlo = q3, whi = q1;
    for (double x : v) {
      if (x >= q1 - 1.5 * iqr) wlo = std::min(wlo, x);
      if (x <= q3 + 1.5 * iqr) whi = std::max(whi, x);
    }
    const std::string stroke = R"(stroke="#333333" stroke-width="1.2")";
    svg.line(cx, ys(wlo), cx, ys(q1), stroke);
    svg.line(cx, ys(q3), cx, ys(whi), stroke);
    svg.line(cx - bw / 4, ys(wlo), cx + bw / 4, ys(wlo), stroke);
    svg.line(cx - bw / 4, ys(whi), cx + bw / 4, ys(whi), stroke);
    svg.rect(cx - bw / 2, ys(q3), bw, std::max(1.0, ys(q1) - ys(q3)),
             "fill=\"" + color + R"(" fill-opacity="0.45" stroke="#333333" stroke-width="1.2")");
    svg.line(cx - bw / 2, ys(med), cx + bw / 2, ys(med), R"(stroke="#000000" stroke-width="2.5")");
    for (double x : v)
      if (x < wlo || x > whi) svg.circle(cx, ys(x), 2.5, R"(fill="none" stroke="#333333" stroke-width="1")");
  }
  svg.text(area.right, static_cast<double>(size.height) - 8,
           "box: Q1-Q3, bar: median, whiskers: 1.5 IQR, circles: outliers",
           R"(text-anchor="end" font-size="11" fill="#555555")");
  return svg.str();
}

}  // namespace sarbench
