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
  // More boxes than a figure can show, each with its number and key line.
  constexpr std::size_t kMaxBoxes = 100;
  if (groups.size() > kMaxBoxes)
    throw AnalysisInputError("plot box: " + std::to_string(groups.size()) + " groups are more boxes than one figure shows (at most " +
                             std::to_string(kMaxBoxes) + "); group coarser with --by (e.g. --by algorithm)");

  std::vector<std::vector<double>> values;
  double lo = INFINITY, hi = -INFINITY;
  for (const LabelledGroup& g : groups) {
    values.push_back(ok_values(g.group->rows, metric));
    for (double v : values.back()) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) throw AnalysisInputError("--metric " + metric + ": no successful trial has a value");

  // Long durations in minutes or hours (past 10 min, past 2 h).
  std::string axis_label = column_label(metric);
  if (column_unit(metric) == "s" && (hi > 600.0)) {
    const bool hours = hi > 7200.0;
    const double unit = hours ? 3600.0 : 60.0;
    for (auto& v : values)
      for (double& x : v) x /= unit;
    lo /= unit, hi /= unit;
    axis_label = axis_label.substr(0, axis_label.size() - 3) + (hours ? "(h)" : "(min)");
  }
  const std::string title = axis_label + " by group";
  std::string experiments;
  for (const Section& s : sections)
    if (!s.experiment.empty()) experiments += (experiments.empty() ? "" : ", ") + s.experiment;
  // One n=ok/total shared by every group is said once, in the subtitle.
  std::vector<std::string> n_labels;
  for (std::size_t i = 0; i < groups.size(); ++i)
    n_labels.push_back("n=" + std::to_string(values[i].size()) + "/" + std::to_string(groups[i].group->rows.size()));
  const bool same_n = std::all_of(n_labels.begin(), n_labels.end(), [&](const std::string& n) { return n == n_labels.front(); });
  const std::string subtitle = "successful trials" + (experiments.empty() ? std::string() : ", experiment " + experiments) +
                               (same_n && groups.size() > 1 ? ", " + n_labels.front() + " in every group" : "");
  SvgDocument probe(size.width, size.height, title);
  const double title_bottom = draw_title(probe, title, subtitle);
  const double w = static_cast<double>(size.width);
  // The y ticks do not depend on the pixels: the margin from a provisional scale.
  const AxisScale y_domain = AxisScale(lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo), 1, 0).nice();
  const double left = std::max(60.0, y_axis_margin(y_domain));
  const double right = w - 20;
  const double slot = (right - left) / static_cast<double>(groups.size());
  // X labels: one line under each box, two when that fits, else numbers
  // with a key of the full labels under the axis.
  enum class Mode { one_line, two_lines, numbered } mode = Mode::one_line;
  std::vector<std::vector<std::string>> label_lines;
  for (const LabelledGroup& g : groups) {
    if (text_width(g.label, 12) > slot - 8) mode = Mode::two_lines;
    label_lines.push_back(wrap_text(g.label, slot - 8, 12, false, 2));
  }
  if (mode == Mode::two_lines)
    for (std::size_t i = 0; i < groups.size(); ++i) {
      std::string joined;
      for (const std::string& l : label_lines[i]) joined += (joined.empty() ? "" : " ") + l;
      if (joined != groups[i].label) mode = Mode::numbered;
    }
  std::vector<std::string> key;
  double key_col_w = 0;
  if (mode == Mode::numbered)
    for (std::size_t i = 0; i < groups.size(); ++i) {
      key.push_back(shorten_text(std::to_string(i + 1) + ": " + groups[i].label, w - 20, 11));
      key_col_w = std::max(key_col_w, text_width(key.back(), 11) + 18);
    }
  const std::size_t key_cols = key.empty() ? 1 : std::max<std::size_t>(1, static_cast<std::size_t>((w - 20) / key_col_w));
  const std::size_t key_rows = (key.size() + key_cols - 1) / key_cols;
  const double label_h = mode == Mode::two_lines ? 34 : 20;
  const double key_h = 14.0 * static_cast<double>(key_rows) + (key_rows ? 6 : 0);
  // Box numbers every `number_step` boxes when every one does not fit.
  std::size_t number_step = 1;
  if (mode == Mode::numbered) {
    const double number_w = text_width(std::to_string(groups.size()), 12) + 6;
    for (const std::size_t step : {1, 2, 5, 10, 20, 50})
      if (number_step = step; number_w <= slot * static_cast<double>(step)) break;
  }
  // n=ok/total above each box: on one row, on two staggered rows, or
  // upright; none when the subtitle says it.
  double n_width = 0;
  for (const std::string& n : n_labels) n_width = std::max(n_width, text_width(n, 11));
  enum class NRow { none, one, staggered, upright } n_row = NRow::one;
  if (same_n && groups.size() > 1) n_row = NRow::none;
  else if (n_width + 4 > 2 * slot) n_row = NRow::upright;
  else if (n_width + 4 > slot) n_row = NRow::staggered;
  const double n_h = n_row == NRow::none ? -8 : n_row == NRow::upright ? n_width : n_row == NRow::staggered ? 12 : 0;
  // The canvas grows when the key leaves the plot less than 200 px.
  const double top = title_bottom + 16 + n_h;
  const double below = 16 + key_h + label_h + 4 + 8;
  const double h = std::max(static_cast<double>(size.height), std::ceil(top + 200 + below));
  SvgDocument svg(size.width, static_cast<int>(h), title);
  draw_title(svg, title, subtitle);
  const double footer_y = h - 8;
  const PlotArea area{left, top, right, footer_y - 16 - key_h - label_h - 4};
  const AxisScale ys = AxisScale(y_domain.lo(), y_domain.hi(), area.bottom, area.top);

  for (double t : ys.ticks()) {
    svg.line(area.left, ys(t), area.right, ys(t), R"(stroke="#e0e0e0" stroke-width="1")");
    svg.line(area.left - 5, ys(t), area.left, ys(t), R"(stroke="#333333" stroke-width="1")");
    svg.text(area.left - 8, ys(t) + 4, ys.label(t), R"(text-anchor="end" font-size="12")");
  }
  svg.rect(area.left, area.top, area.width(), area.height(), R"(fill="none" stroke="#333333" stroke-width="1")");
  const double cy = (area.top + area.bottom) / 2;
  const double label_x = area.left - 8 - tick_label_width(ys) - 8;
  svg.text(label_x, cy, shorten_text(axis_label, area.height(), 13),
           "text-anchor=\"middle\" font-size=\"13\" transform=\"rotate(-90 " + SvgDocument::num(label_x) + " " +
               SvgDocument::num(cy) + ")\"");

  const double bw = std::min(60.0, slot * 0.5);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const double cx = area.left + slot * (static_cast<double>(i) + 0.5);
    const std::string color = palette_color(i);
    std::vector<double> v = values[i];
    std::sort(v.begin(), v.end());
    if (mode == Mode::numbered) {
      if ((i + 1) % number_step == 0 || number_step == 1)
        svg.text(cx, area.bottom + 18, std::to_string(i + 1), R"(text-anchor="middle" font-size="12")");
    }
    else
      for (std::size_t k = 0; k < label_lines[i].size(); ++k)
        svg.text(cx, area.bottom + 18 + 14.0 * static_cast<double>(k), label_lines[i][k],
                 R"(text-anchor="middle" font-size="12")");
    // Above the frame: never on a box or its median.
    if (n_row == NRow::upright)
      svg.text(cx + 4, area.top - 4, n_labels[i],
               "font-size=\"11\" fill=\"#555555\" transform=\"rotate(-90 " + SvgDocument::num(cx + 4) + " " +
                   SvgDocument::num(area.top - 4) + ")\"");
    else if (n_row != NRow::none)
      svg.text(cx, area.top - 5 - (n_row == NRow::staggered && i % 2 ? 12.0 : 0.0), n_labels[i],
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
  for (std::size_t i = 0; i < key.size(); ++i)
    svg.text(10 + key_col_w * static_cast<double>(i / key_rows), area.bottom + label_h + 14 + 14.0 * static_cast<double>(i % key_rows),
             key[i], R"(font-size="11")");
  svg.text(area.right, footer_y, shorten_text("box: Q1-Q3, bar: median, whiskers: 1.5 IQR, circles: outliers", w - 20, 11),
           R"(text-anchor="end" font-size="11" fill="#555555")");
  return svg.str();
}

}  // namespace sarbench
