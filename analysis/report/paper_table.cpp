#include "analysis/report/paper_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>

#include "analysis/columns.hpp"
#include "analysis/number_format.hpp"
#include "analysis/report/report_tables.hpp"

namespace sarbench {

namespace {

constexpr std::size_t kFewestMetrics = 3;

// The metrics a paper reports per experiment kind, most important first.
const std::map<std::string, std::vector<std::string>>& kind_metrics() {
  static const std::map<std::string, std::vector<std::string>> m = {
      {"coverage",
       {"coverage_ratio", "pos", "t_pos50_s", "makespan_s", "flight_time_s", "total_time_s", "path_length_m",
        "energy_wh", "sorties", "overlap_ratio", "turns", "found_pct", "mean_time_to_find_s"}},
      {"reach",
       {"path_length_m", "plan_time_ms", "iterations", "tree_nodes", "flight_time_s", "min_clearance_m", "turns",
        "collision_checks"}},
      {"mission", {"path_length_m", "flight_time_s", "mission_time_s", "energy_wh", "waypoints", "turns"}},
  };
  return m;
}

// A whole cell as a finite number (locale-independent), else nothing.
std::optional<double> parse_number(const std::string& s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// "name=value;name=value" in order; an entry without "=" is its own name and value.
std::vector<std::pair<std::string, std::string>> parse_params(const std::string& s) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = 0;
  while (start < s.size()) {
    std::size_t end = s.find(';', start);
    if (end == std::string::npos) end = s.size();
    const std::string entry = s.substr(start, end - start);
    const std::size_t eq = entry.find('=');
    if (!entry.empty())
      out.push_back(eq == std::string::npos ? std::pair{entry, entry}
                                            : std::pair{entry.substr(0, eq), entry.substr(eq + 1)});
    start = end + 1;
  }
  return out;
}

bool all_equal(const std::vector<std::string>& v) {
  return std::all_of(v.begin(), v.end(), [&](const std::string& x) { return x == v.front(); });
}

// "sweep width" and "m" from "sweep_width_m", "energy" and "Wh" from
// "energy_wh": the name without the unit's suffix (the unit lower-case,
// "/" as "_", "^" left out, "%" as "pct"), underscores as spaces, a
// leading "t" as a trailing "time"; POS, POA, ETD and RTL in capitals.
std::pair<std::string, std::string> label_and_unit(const std::string& column) {
  const std::string unit = column_unit(column);
  std::string suffix = "_";
  for (char c : unit) {
    if (c == '/')
      suffix += '_';
    else if (c == '%')
      suffix += "pct";
    else if (c != '^')
      suffix += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  std::string label = column;
  if (!unit.empty() && label.size() > suffix.size() &&
      label.compare(label.size() - suffix.size(), suffix.size(), suffix) == 0)
    label.resize(label.size() - suffix.size());
  std::replace(label.begin(), label.end(), '_', ' ');
  if (label.rfind("t ", 0) == 0) label = label.substr(2) + " time";  // t_pos50_s: "POS50 time"
  std::string out, word;
  auto flush = [&] {
    for (const char* caps : {"pos", "poa", "etd", "rtl"})
      if (word.rfind(caps, 0) == 0)
        for (std::size_t i = 0; i < 3; ++i) word[i] = static_cast<char>(word[i] - 'a' + 'A');
    out += word;
    word.clear();
  };
  for (char c : label) {
    if (c == ' ') {
      flush();
      out += ' ';
    } else {
      word += c;
    }
  }
  flush();
  return {out, unit};
}

// A home given as a point, "(x,y)" in metres, to the decimetre: "(1.74239e-10,-4.49143e-10)" is "(0.0,0.0)".
std::string rounded_point(const std::string& value) {
  const std::size_t comma = value.find(',');
  if (value.size() < 5 || value.front() != '(' || value.back() != ')' || comma == std::string::npos) return value;
  const auto x = parse_number(value.substr(1, comma - 1));
  const auto y = parse_number(value.substr(comma + 1, value.size() - comma - 2));
  if (!x || !y) return value;
  std::string out = "(";
  return out.append(fixed_number(*x, 1)).append(1, ',').append(fixed_number(*y, 1)).append(1, ')');
}

// A value as a reader wants it: numbers of a known column at the column's precision, with the unit.
std::string fixed_text(const std::string& column, const std::string& value, bool known_column) {
  const auto [label, unit] = label_and_unit(column);
  std::string v = column == "home" ? rounded_point(value) : value;
  if (known_column)
    if (const auto x = parse_number(value)) v = fixed_number(*x, column_decimals({*x}, column));
  return label + " " + v + (unit.empty() ? "" : " " + unit);
}

// The group columns of a section: one per grouping column or `params`
// entry whose value differs among the groups (cells by group index), and
// the values that are the same everywhere, as "label value unit".
struct GroupColumns {
  std::vector<LatexColumn> columns;
  std::vector<std::string> fixed;
  std::string regions;  // "Regions (length x breadth, m): a 300 x 100; b 200 x 200." when the region is a column
};

GroupColumns group_columns(const ReportSection& rs) {
  const Section& s = rs.section;
  GroupColumns out;
  const std::size_t ng = s.groups.size();
  std::set<std::string> shown;  // column names with a column or a fixed entry
  auto add = [&](const std::string& name, const std::vector<std::string>& values, bool known_column) {
    if (shown.count(name)) return;
    shown.insert(name);
    if (ng > 1 && !all_equal(values)) {
      LatexColumn c;
      std::tie(c.label, c.unit) = label_and_unit(name);
      c.numeric =
          std::all_of(values.begin(), values.end(), [](const std::string& v) { return v.empty() || parse_number(v); });
      if (c.numeric && known_column) {
        std::vector<double> x;
        for (const std::string& v : values)
          if (const auto d = parse_number(v)) x.push_back(*d);
        const int decimals = column_decimals(x, name);
        for (const std::string& v : values)
          c.cells.push_back(v.empty() ? "" : fixed_number(*parse_number(v), decimals));
      } else {
        for (const std::string& v : values) c.cells.push_back(name == "home" ? rounded_point(v) : v);
      }
      out.columns.push_back(c);
    } else if (!values.empty() && !values.front().empty()) {
      out.fixed.push_back(fixed_text(name, values.front(), known_column));
    }
  };
  auto add_params = [&](const std::vector<std::string>& params_per_group) {
    std::vector<std::string> names;
    std::vector<std::map<std::string, std::string>> parsed;
    for (const std::string& p : params_per_group) {
      parsed.emplace_back();
      for (const auto& [k, v] : parse_params(p)) {
        if (std::find(names.begin(), names.end(), k) == names.end()) names.push_back(k);
        parsed.back()[k] = v;
      }
    }
    for (const std::string& k : names) {
      std::vector<std::string> values;
      for (const auto& m : parsed) values.push_back(m.count(k) ? m.at(k) : "");
      add(k, values, false);
    }
  };
  // A region's extent (length_m, breadth_m) belongs to the region, not a
  // parameter of its own: with the region a column, the caption gives each
  // region's instead of a column.
  const auto index_of = [&](const std::string& c) {
    return static_cast<std::size_t>(std::find(s.by.begin(), s.by.end(), c) - s.by.begin());
  };
  const std::size_t rb = index_of("region");
  const auto region_extent = [&](std::size_t b) {
    if (rb == s.by.size() || (s.by[b] != "length_m" && s.by[b] != "breadth_m")) return false;
    std::map<std::string, std::string> value;
    for (const Group& g : s.groups) {
      const auto [it, inserted] = value.emplace(g.key[rb], g.key[b]);
      if (!inserted && it->second != g.key[b]) return false;
    }
    return true;
  };
  std::vector<std::size_t> extents;
  for (std::size_t b = 0; b < s.by.size(); ++b) {
    std::vector<std::string> values;
    for (const Group& g : s.groups) values.push_back(g.key[b]);
    if (region_extent(b)) {
      extents.push_back(b);
      shown.insert(s.by[b]);
    } else if (s.by[b] == "params") {
      add_params(values);
    } else {
      add(s.by[b], values, true);
    }
  }
  if (!extents.empty()) {
    std::vector<int> decimals;
    for (std::size_t b : extents) {
      std::vector<double> all;
      for (const Group& g : s.groups)
        if (const auto x = parse_number(g.key[b])) all.push_back(*x);
      decimals.push_back(column_decimals(all, s.by[b]));
    }
    std::string text = "Regions (";
    for (std::size_t k = 0; k < extents.size(); ++k) text += (k ? " x " : "") + label_and_unit(s.by[extents[k]]).first;
    text += ", m):";
    std::set<std::string> named;
    for (const Group& g : s.groups) {
      if (!named.insert(g.key[rb]).second) continue;
      text += (named.size() > 1 ? "; " : " ") + g.key[rb] + " ";
      for (std::size_t k = 0; k < extents.size(); ++k) {
        const std::string& v = g.key[extents[k]];
        text += (k ? " x " : "") + (parse_number(v) ? fixed_number(*parse_number(v), decimals[k]) : v);
      }
    }
    out.regions = text + ".";
  }
  if (out.columns.empty()) {  // one group, or no grouping: a column still names the row
    LatexColumn c;
    c.label = "group";
    c.cells.assign(ng, "all");
    out.columns.push_back(c);
  }
  // Parameters that are not grouping columns: named when the same in every row.
  std::vector<RowRef> rows;
  for (const Group& g : s.groups) rows.insert(rows.end(), g.rows.begin(), g.rows.end());
  for (const std::string& c : identity_columns()) {
    if (c == "experiment" || c == "kind" || shown.count(c) || rows.empty()) continue;
    if (std::find(s.by.begin(), s.by.end(), c) != s.by.end()) continue;
    const std::string& first = rows.front().cell(c);
    if (first.empty() || !std::all_of(rows.begin(), rows.end(), [&](const RowRef& r) { return r.cell(c) == first; }))
      continue;
    if (c == "params")
      add_params({first});
    else
      add(c, {first}, true);
  }
  return out;
}

// Group order for the table: by each group column's values in the order
// they first appear, the first column outermost, so its blocks stay together.
std::vector<std::size_t> row_order(const std::vector<LatexColumn>& key, std::size_t ng) {
  std::vector<std::map<std::string, std::size_t>> rank(key.size());
  for (std::size_t c = 0; c < key.size(); ++c)
    for (std::size_t g = 0; g < ng; ++g) rank[c].emplace(key[c].cells[g], rank[c].size());
  std::vector<std::size_t> order(ng);
  for (std::size_t g = 0; g < ng; ++g) order[g] = g;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    for (std::size_t c = 0; c < key.size(); ++c) {
      const std::size_t ra = rank[c].at(key[c].cells[a]), rb = rank[c].at(key[c].cells[b]);
      if (ra != rb) return ra < rb;
    }
    return false;
  });
  return order;
}

const MetricSummary* find_summary(const GroupSummary& g, const std::string& metric) {
  for (const MetricSummary& m : g.metrics)
    if (m.metric == metric) return &m;
  return nullptr;
}

// Every group's median of the metric (NaN where it has none).
std::vector<double> medians(const ReportSection& rs, const std::string& metric) {
  std::vector<double> v;
  for (const GroupSummary& g : rs.summaries) {
    const MetricSummary* m = find_summary(g, metric);
    v.push_back(m && m->n ? m->median : std::nan(""));
  }
  return v;
}

bool same_figures(double a, double b) { return a == b || std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b)); }

bool has_spread(const ReportSection& rs, const std::string& metric) {
  for (const GroupSummary& g : rs.summaries)
    if (const MetricSummary* m = find_summary(g, metric); m && m->n > 1 && m->q3 > m->q1) return true;
  return false;
}

// The same median, to a millionth, in every group (of at least two), none without one, no spread.
bool constant_metric(const ReportSection& rs, const std::string& metric) {
  const std::vector<double> v = medians(rs, metric);
  if (v.size() < 2 || has_spread(rs, metric)) return false;
  return std::all_of(v.begin(), v.end(), [&](double x) { return std::isfinite(x) && same_figures(x, v.front()); });
}

std::string counts_sentence(const ReportSection& rs, bool* need_success, bool* need_trials) {
  std::size_t lo = SIZE_MAX, hi = 0;
  bool all_ok = true;
  for (const GroupSummary& g : rs.summaries) {
    lo = std::min(lo, g.counts.total);
    hi = std::max(hi, g.counts.total);
    all_ok = all_ok && g.counts.ok == g.counts.total;
  }
  *need_success = !all_ok;
  *need_trials = lo != hi;
  std::string s;
  if (lo == hi) s = (lo == 1 ? "1 trial" : std::to_string(lo) + " trials") + " per group";
  if (all_ok) s += std::string(s.empty() ? "" : ", ") + "all successful";
  return s;
}

// The experiment's name as a \label key: letters, digits, "_", "-" and
// "." as they are, anything else (LaTeX's specials) as "-".
std::string label_key(const ReportSection& rs) {
  std::string key = rs.section.experiment.empty() ? "all" : rs.section.experiment;
  for (char& c : key)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') c = '-';
  return key;
}

}  // namespace

std::vector<std::string> essential_metrics(const ReportSection& rs) {
  std::vector<std::string> kinds;
  bool fleet = false;
  for (const Group& g : rs.section.groups)
    for (const RowRef& r : g.rows) {
      if (std::find(kinds.begin(), kinds.end(), r.cell("kind")) == kinds.end()) kinds.push_back(r.cell("kind"));
      fleet = fleet || !r.cell("vehicles").empty();
    }
  std::vector<std::string> candidates;
  for (const std::string& k : kinds) {
    const auto it = kind_metrics().find(k);
    const std::vector<std::string>& list = it != kind_metrics().end() ? it->second : metric_columns();
    for (const std::string& m : list)
      if (std::find(candidates.begin(), candidates.end(), m) == candidates.end()) candidates.push_back(m);
  }
  std::vector<std::string> out;
  for (const std::string& m : candidates) {
    if (std::find(rs.metrics.begin(), rs.metrics.end(), m) == rs.metrics.end()) continue;
    if (!fleet && (m == "makespan_s" || m == "sum_flight_time_s")) continue;
    const std::vector<double> v = medians(rs, m);
    if (std::none_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) continue;
    const bool repeats = std::any_of(out.begin(), out.end(), [&](const std::string& earlier) {
      const std::vector<double> e = medians(rs, earlier);
      for (std::size_t i = 0; i < v.size(); ++i)
        if (std::isfinite(v[i]) != std::isfinite(e[i]) || (std::isfinite(v[i]) && !same_figures(v[i], e[i])))
          return false;
      return true;
    });
    if (!repeats) out.push_back(m);
  }
  return out;
}

LatexTable paper_table(const ReportSection& rs, const std::vector<std::string>& metrics, bool with_spread) {
  const std::size_t ng = rs.section.groups.size();
  GroupColumns keys = group_columns(rs);
  bool need_success = false, need_trials = false;
  const std::string counts = counts_sentence(rs, &need_success, &need_trials);

  std::vector<LatexColumn> columns = keys.columns;
  const std::size_t key_count = columns.size();
  if (need_trials) {
    LatexColumn c{"trials", "", true, {}};
    for (const GroupSummary& g : rs.summaries) c.cells.push_back(std::to_string(g.counts.total));
    columns.push_back(c);
  }
  if (need_success) {
    LatexColumn c{"success", "%", true, {}};
    for (const GroupSummary& g : rs.summaries) c.cells.push_back(fixed_number(g.counts.success_rate() * 100.0, 0));
    columns.push_back(c);
  }
  std::vector<std::string> equal_everywhere;
  bool any_spread = false;
  for (const std::string& metric : metrics) {
    const std::vector<double> med = medians(rs, metric);
    const auto [label, unit] = label_and_unit(metric);
    if (constant_metric(rs, metric)) {
      equal_everywhere.push_back(label + " " + fixed_number(med.front(), column_decimals(med, metric)) +
                                 (unit.empty() ? "" : " " + unit));
      continue;
    }
    const bool spread = with_spread && has_spread(rs, metric);
    any_spread = any_spread || spread;
    std::vector<double> iqr;
    for (const GroupSummary& g : rs.summaries) {
      const MetricSummary* m = find_summary(g, metric);
      iqr.push_back(m && m->n ? m->q3 - m->q1 : std::nan(""));
    }
    // The spread follows the medians' precision and does not set it.
    const int d = column_decimals(med, metric);
    LatexColumn c{label, unit, true, {}};
    LatexColumn q{"IQR", unit, true, {}};
    for (std::size_t g = 0; g < ng; ++g) {
      c.cells.push_back(fixed_number(med[g], d));
      q.cells.push_back(fixed_number(iqr[g], d));
    }
    columns.push_back(c);
    if (spread) columns.push_back(q);
  }

  // Rows in block order.
  const std::vector<std::size_t> order = row_order(keys.columns, ng);
  for (LatexColumn& c : columns) {
    std::vector<std::string> sorted;
    for (std::size_t g : order) sorted.push_back(c.cells[g]);
    c.cells = sorted;
  }

  LatexTable t;
  t.columns = columns;
  t.key_columns = key_count;
  t.label = "tab:sarbench-" + label_key(rs);
  std::string caption = section_title(rs) + ": median" +
                        std::string(any_spread ? " (and interquartile range, IQR)" : "") +
                        " over the successful trials of each group";
  if (!counts.empty()) caption += " (" + counts + ")";
  caption += ".";
  auto sentence = [&](const std::string& lead, const std::vector<std::string>& items) {
    if (items.empty()) return;
    caption += " " + lead;
    for (std::size_t i = 0; i < items.size(); ++i) caption += (i ? ", " : " ") + items[i];
    caption += ".";
  };
  if (!keys.regions.empty()) caption += " " + keys.regions;
  sentence("Fixed:", keys.fixed);
  sentence("In every group:", equal_everywhere);
  t.caption = caption;
  return t;
}

LatexTable fitted_paper_table(const ReportSection& rs, bool metrics_given) {
  if (metrics_given) return paper_table(rs, rs.metrics);
  // Those equal in every group cost no width (the caption names them).
  std::vector<std::string> columns, constant;
  for (const std::string& m : essential_metrics(rs)) (constant_metric(rs, m) ? constant : columns).push_back(m);
  const auto with_constant = [&] {
    std::vector<std::string> all = columns;
    all.insert(all.end(), constant.begin(), constant.end());
    return all;
  };
  LatexTable t = paper_table(rs, with_constant());
  while (latex_layout(t).fit != PageFit::portrait && columns.size() > kFewestMetrics) {
    columns.pop_back();
    t = paper_table(rs, with_constant());
  }
  // Still too wide: the medians alone, if they fit.
  bool spread = true;
  if (latex_layout(t).fit != PageFit::portrait)
    if (LatexTable medians_only = paper_table(rs, with_constant(), false);
        latex_layout(medians_only).fit == PageFit::portrait && medians_only.columns.size() < t.columns.size()) {
      t = medians_only;
      spread = false;
    }
  if (!spread || columns.size() + constant.size() < rs.metrics.size())
    t.notes.push_back(
        "Further metrics and statistics (quartiles, 95 % CI, mean, sd, min, max): "
        "sarbench report --format md, csv or json.");
  return t;
}

LatexTable paper_reference_table(const ReportSection& rs) {
  GroupColumns keys = group_columns(rs);
  std::vector<LatexColumn> columns = keys.columns;
  for (LatexColumn& c : columns) {
    std::vector<std::string> cells;
    for (const ReferenceComparison& r : rs.references) cells.push_back(c.cells[r.group]);
    c.cells = cells;
  }
  const std::size_t key_count = columns.size();
  LatexColumn metric{"metric", "", false, {}}, reference{"reference", "", true, {}},
      measured{"sarbench median", "", true, {}}, n{"n", "", true, {}}, deviation{"deviation", "%", true, {}},
      note{"note", "", false, {}};
  // Per metric, the measured medians at one precision and the published values at theirs.
  std::map<std::string, std::vector<double>> values, published;
  for (const ReferenceComparison& r : rs.references) {
    if (r.n) values[r.metric].push_back(r.measured);
    published[r.metric].push_back(r.reference);
  }
  for (const ReferenceComparison& r : rs.references) {
    const auto [label, unit] = label_and_unit(r.metric);
    metric.cells.push_back(unit.empty() ? label : label + " (" + unit + ")");
    reference.cells.push_back(fixed_number(r.reference, column_decimals(published[r.metric], r.metric)));
    measured.cells.push_back(r.n ? fixed_number(r.measured, column_decimals(values[r.metric], r.metric)) : "");
    n.cells.push_back(std::to_string(r.n));
    std::string dev = r.n ? signed_percent(r.deviation_pct) : "";
    if (dev.size() > 2) dev.resize(dev.size() - 2);  // the " %" is in the header
    deviation.cells.push_back(dev);
    note.cells.push_back(r.note);
  }
  // The metric, n and note the same in every row (of several): said once in the caption.
  std::string same;
  const auto column_or_caption = [&](const LatexColumn& c, const std::string& caption_label) {
    if (c.cells.size() > 1 && all_equal(c.cells)) {
      if (!c.cells.front().empty())
        same += std::string(same.empty() ? "" : "; ") + caption_label + " " + c.cells.front();
      return false;
    }
    columns.push_back(c);
    return true;
  };
  const bool metric_column = column_or_caption(metric, "metric");
  columns.insert(columns.end(), {reference, measured});
  column_or_caption(n, "n");
  columns.push_back(deviation);
  if (std::any_of(note.cells.begin(), note.cells.end(), [](const std::string& s) { return !s.empty(); }))
    column_or_caption(note, "note:");
  LatexTable t;
  t.columns = columns;
  t.key_columns = key_count + (metric_column ? 1 : 0);  // with the metric: each group's name once
  t.label = "tab:sarbench-" + label_key(rs) + "-reference";
  t.caption = section_title(rs) + ": reference values (" + reference_sources(rs) + ") beside sarbench's. " +
              kReferenceNote + (same.empty() ? "" : " In every row: " + same + ".");
  return t;
}

}  // namespace sarbench
