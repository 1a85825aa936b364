#include "analysis/report/report_html.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "analysis/columns.hpp"
#include "analysis/plot/trial_artifacts.hpp"

namespace sarbench::embedded {
extern const char* const page_html;
extern const char* const page_css;
extern const char* const page_js;
}  // namespace sarbench::embedded

namespace sarbench {

namespace {

using Json = nlohmann::ordered_json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(); }

// Coordinates to the centimetre: the page draws them, nothing reads them back.
Json coordinate(double v) { return Json(std::round(v * 100.0) / 100.0); }

Json point(Vec2 p) { return Json::array({coordinate(p.x), coordinate(p.y)}); }

Json ring(const Ring& r) {
  Json out = Json::array();
  for (const Vec2& p : r) out.push_back(point(p));
  return out;
}

Json region(const Region& r) {
  Json out = Json::array({ring(r.outer())});
  for (const Ring& h : r.holes()) out.push_back(ring(h));
  return out;
}

// The prior over the area's bounding box (the cells that meet it) as
// density blocks of k x k cells, k chosen so that neither side exceeds
// kHtmlPriorBlocks, each the block's mass per km^2 scaled to 0..1000 of the
// largest.
Json prior_blocks(const ProbabilityGrid& grid, Vec2 lo, Vec2 hi) {
  if (grid.cols == 0 || grid.rows == 0 || !(grid.cell_m > 0.0)) return Json();
  const auto first = [&](double v, double o, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(std::floor((v - o) / grid.cell_m), 0.0, static_cast<double>(n)));
  };
  const auto last = [&](double v, double o, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(std::ceil((v - o) / grid.cell_m), 0.0, static_cast<double>(n)));
  };
  const std::size_t c0 = first(lo.x, grid.origin.x, grid.cols), c1 = last(hi.x, grid.origin.x, grid.cols);
  const std::size_t r0 = first(lo.y, grid.origin.y, grid.rows), r1 = last(hi.y, grid.origin.y, grid.rows);
  if (c0 >= c1 || r0 >= r1) return Json();
  const std::size_t w = c1 - c0, h = r1 - r0;
  const std::size_t k = std::max<std::size_t>(1, (std::max(w, h) + kHtmlPriorBlocks - 1) / kHtmlPriorBlocks);
  const std::size_t bc = (w + k - 1) / k, br = (h + k - 1) / k;
  std::vector<double> density(bc * br, 0.0);
  for (std::size_t r = 0; r < br; ++r)
    for (std::size_t c = 0; c < bc; ++c) {
      double sum = 0.0;
      std::size_t cells = 0;
      for (std::size_t i = r0 + r * k; i < std::min(r1, r0 + (r + 1) * k); ++i)
        for (std::size_t j = c0 + c * k; j < std::min(c1, c0 + (c + 1) * k); ++j) sum += grid.at(i, j), ++cells;
      density[r * bc + c] = sum / (static_cast<double>(cells) * grid.cell_m * grid.cell_m) * 1e6;
    }
  const double top = *std::max_element(density.begin(), density.end());
  if (!(top > 0.0)) return Json();
  Json values = Json::array();
  for (double d : density) values.push_back(static_cast<int>(std::lround(d / top * 1000.0)));
  return {{"x0", coordinate(grid.origin.x + static_cast<double>(c0) * grid.cell_m)},
          {"y0", coordinate(grid.origin.y + static_cast<double>(r0) * grid.cell_m)},
          {"block_m", static_cast<double>(k) * grid.cell_m}, {"cols", bc}, {"rows", br},
          {"max_density_km2", top}, {"values", values}};
}

Json scene_json(const CoverageScene& s) {
  Json parts = Json::array({region(s.region)});
  for (const Region& r : s.more_parts) parts.push_back(region(r));
  Json no_fly = Json::array(), keep_out = Json::array(), bases = Json::array();
  for (const Ring& r : s.no_fly) no_fly.push_back(ring(r));
  for (const Ring& r : s.keep_out) keep_out.push_back(ring(r));
  for (const Vec2& b : s.vehicle_bases) bases.push_back(point(b));
  Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  const auto extend = [&](const Region& r) {
    for (const Vec2& p : r.outer()) lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  };
  extend(s.region);
  for (const Region& r : s.more_parts) extend(r);
  return {{"region", s.region_name}, {"parts", parts},     {"no_fly", no_fly},
          {"keep_out", keep_out},    {"home", point(s.home)}, {"bases", bases},
          {"sweep_width_m", number(s.sweep_width_m)},
          {"prior", s.prior ? prior_blocks(*s.prior, lo, hi) : Json()}};
}

Json section_groups(const Report& report) {
  Json groups = Json::array();
  for (std::size_t si = 0; si < report.sections.size(); ++si) {
    const ReportSection& rs = report.sections[si];
    for (std::size_t g = 0; g < rs.section.groups.size(); ++g) {
      const GroupSummary& s = rs.summaries[g];
      Json key = Json::object();
      for (std::size_t i = 0; i < rs.section.by.size(); ++i) key[rs.section.by[i]] = rs.section.groups[g].key[i];
      Json metrics = Json::object();
      for (const MetricSummary& m : s.metrics)
        metrics[m.metric] = {{"n", m.n},
                             {"median", number(m.median)},
                             {"q1", number(m.q1)},
                             {"q3", number(m.q3)},
                             {"mean", number(m.mean)},
                             {"ci95", {number(m.ci95.low), number(m.ci95.high)}},
                             {"min", number(m.min)},
                             {"max", number(m.max)}};
      groups.push_back({{"section", si},
                        {"experiment", rs.section.experiment},
                        {"label", group_label(rs.section, rs.section.groups[g])},
                        {"key", key},
                        {"n_total", s.counts.total},
                        {"n_ok", s.counts.ok},
                        {"success_rate", s.counts.success_rate()},
                        {"metrics", metrics}});
    }
  }
  return groups;
}

// "a=1;b=x" as its pairs; a piece without '=' is skipped.
std::vector<std::pair<std::string, std::string>> split_params(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    const std::string piece = text.substr(start, end - start);
    const std::size_t eq = piece.find('=');
    if (eq != std::string::npos && eq > 0) out.emplace_back(piece.substr(0, eq), piece.substr(eq + 1));
    start = end + 1;
  }
  return out;
}

// The trial's id in the page's hash: its number in the first set, SET:N in the others.
std::string trial_id(std::size_t set, const std::string& trial) {
  return set == 0 ? trial : std::to_string(set) + ":" + trial;
}

}  // namespace

std::string report_html_data(const Report& report, const std::vector<ResultsSet>& sets,
                             const std::vector<HtmlTrialMap>& maps) {
  // Metrics in the report's order, over every section.
  std::vector<std::string> metrics;
  for (const ReportSection& rs : report.sections)
    for (const std::string& m : rs.metrics)
      if (std::find(metrics.begin(), metrics.end(), m) == metrics.end()) metrics.push_back(m);
  // Columns a chart may group by: algorithm, then the identity columns that
  // vary among all rows, with `params` split into its keys (a key that is
  // also a column, as vehicles is, stays that column).
  const std::vector<RowRef> rows = all_rows(sets);
  std::vector<std::string> columns = {"algorithm"};
  for (const std::string& c : identity_columns()) {
    if (c == "algorithm" || c == "kind" || c == "params") continue;
    if (std::any_of(rows.begin(), rows.end(), [&](const RowRef& r) { return r.cell(c) != rows.front().cell(c); }))
      columns.push_back(c);
  }
  const std::vector<std::string>& all_identity = identity_columns();
  std::vector<std::string> param_keys;
  for (const RowRef& r : rows)
    for (const auto& [k, v] : split_params(r.cell("params")))
      if (std::find(all_identity.begin(), all_identity.end(), k) == all_identity.end() &&
          std::find(param_keys.begin(), param_keys.end(), k) == param_keys.end())
        param_keys.push_back(k);
  columns.insert(columns.end(), param_keys.begin(), param_keys.end());
  // The charts' default grouping: the report's, params as its keys.
  std::vector<std::string> default_by;
  const auto add_by = [&default_by, &columns](const std::string& c) {
    if (std::find(columns.begin(), columns.end(), c) != columns.end() &&
        std::find(default_by.begin(), default_by.end(), c) == default_by.end())
      default_by.push_back(c);
  };
  if (report.sections.size() > 1) add_by("experiment");
  for (const ReportSection& rs : report.sections)
    for (const std::string& c : rs.section.by) {
      if (c != "params") add_by(c);
      else
        for (const std::string& k : param_keys) add_by(k);
    }
  if (default_by.empty()) default_by.push_back("algorithm");

  std::map<std::pair<std::size_t, std::uint64_t>, const HtmlTrialMap*> map_of;
  for (const HtmlTrialMap& m : maps) map_of[{m.set, m.trial}] = &m;
  std::map<std::string, std::size_t> scene_index;
  Json scenes = Json::array(), curves = Json::array(), trials = Json::array();
  for (std::size_t si = 0; si < sets.size(); ++si) {
    const ResultsSet& set = sets[si];
    for (std::size_t row = 0; row < set.table.rows.size(); ++row) {
      const std::string& number_text = set.cell(row, "trial");
      Json t = {{"id", trial_id(si, number_text)}, {"set", si}, {"trial", number_text},
                {"status", set.cell(row, "status")}};
      Json params = Json::object();
      const std::vector<std::pair<std::string, std::string>> swept = split_params(set.cell(row, "params"));
      for (const std::string& c : columns) {
        if (std::find(param_keys.begin(), param_keys.end(), c) == param_keys.end()) {
          params[c] = set.cell(row, c);
          continue;
        }
        params[c] = "";
        for (const auto& [k, v] : swept)
          if (k == c) params[c] = v;
      }
      t["params"] = params;
      Json values = Json::object();
      for (const std::string& m : metrics)
        if (set.table.column(m) >= 0)
          values[m] = number(set.number(row, m).value_or(NAN));
      t["values"] = values;
      const std::uint64_t n = std::stoull(number_text);
      std::error_code ec;
      if (!set.directory.empty() &&
          std::filesystem::exists(std::filesystem::path(set.directory) / "curves" / (number_text + ".csv"), ec)) {
        Json time = Json::array(), distance = Json::array(), pos = Json::array();
        for (const auto& [ts, dm, p] : read_trial_curve(set, n)) {
          time.push_back(coordinate(ts));
          distance.push_back(coordinate(dm));
          pos.push_back(std::round(p * 1e6) / 1e6);
        }
        t["curve"] = curves.size();
        curves.push_back({{"time_s", time}, {"distance_m", distance}, {"pos", pos}});
      }
      if (auto it = map_of.find({si, n}); it != map_of.end()) {
        const Json scene = scene_json(it->second->scene);
        const std::string text = scene.dump();
        auto [at, inserted] = scene_index.emplace(text, scenes.size());
        if (inserted) scenes.push_back(scene);
        t["scene"] = at->second;
        Json paths = Json::array();
        for (const std::vector<Vec3>& path : it->second->paths) {
          Json p = Json::array();
          for (const Vec3& v : path) p.push_back(Json::array({coordinate(v.x), coordinate(v.y)}));
          paths.push_back(p);
        }
        t["paths"] = paths;
      }
      trials.push_back(t);
    }
  }
  Json labels = Json::object();
  for (const std::string& m : metrics) labels[m] = column_label(m);
  for (const std::string& c : columns) labels[c] = c;
  const Json data = {{"inputs", report.inputs}, {"metrics", metrics},   {"columns", columns},
                     {"default_by", default_by}, {"labels", labels},    {"groups", section_groups(report)},
                     {"trials", trials},         {"curves", curves},    {"scenes", scenes}};
  std::string text = data.dump();
  // Inside <script>: "</" as the equivalent JSON escape "<\/".
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) text.replace(at, 2, "<\\/");
  return text;
}

std::string render_report_html(const Report& report, const std::vector<ResultsSet>& sets,
                               const std::vector<HtmlTrialMap>& maps, const std::string& vega_script) {
  std::string page = embedded::page_html;
  const auto put = [&page](const std::string& slot, const std::string& text) {
    const std::size_t at = page.find(slot);
    if (at != std::string::npos) page.replace(at, slot.size(), text);
  };
  // Data last: no slot marker can appear inside the text put before it.
  put("/*SARBENCH_CSS*/", embedded::page_css);
  put("/*SARBENCH_VEGA*/", vega_script);
  put("/*SARBENCH_JS*/", embedded::page_js);
  put("/*SARBENCH_DATA*/", report_html_data(report, sets, maps));
  return page;
}

}  // namespace sarbench
