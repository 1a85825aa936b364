// Reports: grouping, counts, reference values beside the measured medians,
// and the four renderings (the CSV one reads back to the same numbers).
#include <catch2/catch.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "analysis/analysis_error.hpp"
#include "analysis/latex_escape.hpp"
#include "analysis/number_format.hpp"
#include "analysis/report/report.hpp"
#include "core/random/rng.hpp"
#include "synthetic_results.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {

double to_double(const std::string& s) {
  double v = NAN;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

// Two algorithms x two sweep widths x 25 seeds; every fifth "rrt" trial fails.
std::vector<Cells> sweep_rows() {
  std::vector<Cells> rows;
  Rng rng(3);
  int trial = 0;
  for (const char* algorithm : {"parallel_line", "rrt"})
    for (const char* sw : {"5", "10"})
      for (int s = 0; s < 25; ++s) {
        const bool failed = std::string(algorithm) == "rrt" && s % 5 == 0;
        Cells c{{"experiment", "sweep"},
                {"trial", std::to_string(trial)},
                {"seed", std::to_string(1000 + trial)},
                {"kind", "coverage"},
                {"algorithm", algorithm},
                {"region", "r"},
                {"altitude_m", "25"},
                {"sweep_width_m", sw},
                {"status", failed ? "failed" : "ok"},
                {"plan_time_ms", std::to_string(rng.uniform(1, 2))}};
        if (!failed) c["path_length_m"] = std::to_string(rng.uniform(100, 200));
        rows.push_back(c);
        ++trial;
      }
  return rows;
}

std::string run_scenario(const std::string& scenario, const std::string& name) {
  const auto dir = temp_dir(name);
  const std::string cmd = std::string(SARBENCH_BINARY) + " run " + SARBENCH_SOURCE_DIR + "/scenarios/" + scenario +
                          " --out " + (dir / "out").string() + " --force > /dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  return (dir / "out").string();
}

}  // namespace

TEST_CASE("default groups: algorithm and the parameters that vary within the experiment") {
  const std::vector<ResultsSet> sets = {load_results(write_results("report_groups", sweep_rows()))};
  const Report r = build_report(sets, {});
  REQUIRE(r.sections.size() == 1);
  const ReportSection& s = r.sections.front();
  CHECK(s.section.experiment == "sweep");
  CHECK(s.section.by == std::vector<std::string>{"algorithm", "sweep_width_m"});  // altitude is constant
  REQUIRE(s.section.groups.size() == 4);
  CHECK(s.metrics == std::vector<std::string>{"path_length_m", "plan_time_ms"});
  // Failed trials are counted, never dropped; metrics come from the ok ones.
  const GroupSummary& rrt5 = s.summaries[2];
  CHECK(s.section.groups[2].key == std::vector<std::string>{"rrt", "5"});
  CHECK(rrt5.counts.total == 25);
  CHECK(rrt5.counts.ok == 20);
  CHECK(rrt5.counts.failed == 5);
  CHECK(rrt5.counts.success_rate() == Approx(0.8));
  CHECK(rrt5.metrics[0].n == 20);
  CHECK(rrt5.metrics[1].n == 20);
}

TEST_CASE("the CSV rendering reads back to the same numbers") {
  const std::vector<ResultsSet> sets = {load_results(write_results("report_csv", sweep_rows()))};
  const Report r = build_report(sets, {});
  const ResultsTable t = parse_results_csv(render_report_csv(r), "report.csv");
  const ReportSection& s = r.sections.front();
  REQUIRE(t.rows.size() == s.section.groups.size() * s.metrics.size());
  std::size_t i = 0;
  for (std::size_t g = 0; g < s.section.groups.size(); ++g)
    for (const MetricSummary& m : s.summaries[g].metrics) {
      const auto& row = t.rows[i++];
      const auto col = [&](const char* name) { return row[static_cast<std::size_t>(t.column(name))]; };
      CHECK(col("metric") == m.metric);
      CHECK(col("algorithm") == s.section.groups[g].key[0]);
      CHECK(to_double(col("median")) == m.median);
      CHECK(to_double(col("q1")) == m.q1);
      CHECK(to_double(col("sd")) == m.sd);
      CHECK(to_double(col("ci95_low")) == m.ci95.low);
      CHECK(to_double(col("max")) == m.max);
      CHECK(col("n_failed") == std::to_string(s.summaries[g].counts.failed));
    }
}

TEST_CASE("reports are reproducible: the bootstrap is seeded by the group") {
  const std::vector<ResultsSet> sets = {load_results(write_results("report_repro", sweep_rows()))};
  CHECK(render_report_json(build_report(sets, {})) == render_report_json(build_report(sets, {})));
  const Report r = build_report(sets, {});
  CHECK(r.sections[0].summaries[0].metrics[0].ci95.low != r.sections[0].summaries[1].metrics[0].ci95.low);
}

TEST_CASE("unknown --by and --metrics columns are bad input") {
  const std::vector<ResultsSet> sets = {load_results(write_results("report_bad", sweep_rows()))};
  CHECK_THROWS_AS(build_report(sets, {std::vector<std::string>{"pattern"}, std::nullopt}), AnalysisInputError);
  CHECK_THROWS_AS(build_report(sets, {std::nullopt, std::vector<std::string>{"path_lenght_m"}}), AnalysisInputError);
  CHECK_THROWS_WITH(build_report(sets, {std::nullopt, std::vector<std::string>{"region"}}),
                    Catch::Contains("not a numeric metric"));
}

TEST_CASE("the thesis coverage report shows Table 6.4 beside sarbench's values") {
  const std::string dir = run_scenario("thesis_coverage.json", "report_thesis");
  const std::vector<ResultsSet> sets = {load_results(dir)};
  const Report r = build_report(sets, {});
  REQUIRE(r.sections.size() == 1);
  const ReportSection& s = r.sections.front();

  // Expected figures straight from the scenario file's reference groups.
  std::ifstream in(std::string(SARBENCH_SOURCE_DIR) + "/scenarios/thesis_coverage.json");
  const nlohmann::json scenario = nlohmann::json::parse(in);
  const nlohmann::json& groups = scenario["experiments"][0]["reference"]["groups"];
  std::size_t expected = 0;
  for (const auto& g : groups) expected += g["values"].size();
  REQUIRE(expected == 12);
  REQUIRE(s.references.size() == expected);

  const ResultsSet& set = sets.front();
  for (const ReferenceComparison& c : s.references) {
    const std::string algorithm = s.section.groups[c.group].key[0];
    const auto g = std::find_if(groups.begin(), groups.end(),
                                [&](const nlohmann::json& j) { return j["match"]["algorithm"] == algorithm; });
    REQUIRE(g != groups.end());
    CHECK(c.reference == (*g)["values"][c.metric].get<double>());
    // One trial per pattern: the median is that trial's value.
    std::optional<double> measured;
    for (std::size_t row = 0; row < set.table.rows.size(); ++row)
      if (set.cell(row, "algorithm") == algorithm) measured = set.number(row, c.metric);
    REQUIRE(measured.has_value());
    CHECK(c.n == 1);
    CHECK(c.measured == *measured);
    CHECK(c.deviation_pct == Approx((*measured - c.reference) / c.reference * 100.0));
  }
  const std::string md = render_report_markdown(r);
  CHECK_THAT(md, Catch::Contains("### Reference values"));
  CHECK_THAT(md, Catch::Contains("thesis Table 6.4"));
  CHECK_THAT(md, Catch::Contains("| parallel_line | mission time (s) | 394 |"));
}

TEST_CASE("LaTeX output uses booktabs and escapes the special characters") {
  CHECK(latex_escape("a_b%c&d#e$f{g}h~i^j\\k") ==
        "a\\_b\\%c\\&d\\#e\\$f\\{g\\}h\\textasciitilde{}i\\textasciicircum{}j\\textbackslash{}k");
  // OT1 would print these as other glyphs, and "--" as an en dash.
  CHECK(latex_escape("a<b>c|d --e") == "a\\textless{}b\\textgreater{}c\\textbar{}d -{}-e");
  std::vector<Cells> rows = sweep_rows();
  for (Cells& c : rows) {
    c["algorithm"] += "_50%";
    c["experiment"] = "sweep #1 {a}";
  }
  const std::vector<ResultsSet> sets = {load_results(write_results("report_latex", rows))};
  const std::string tex = render_report_latex(build_report(sets, {}));
  for (const char* rule : {"\\toprule", "\\midrule", "\\bottomrule"}) CHECK_THAT(tex, Catch::Contains(rule));
  CHECK_THAT(tex, Catch::Contains("parallel\\_line\\_50\\%"));
  CHECK_THAT(tex, !Catch::Contains("parallel_line"));
  // The experiment's name escaped in the caption, made a plain key in the label.
  CHECK_THAT(tex, Catch::Contains("experiment sweep \\#1 \\{a\\}") && Catch::Contains("\\label{tab:sarbench-sweep--1--a-}"));
}

TEST_CASE("a table column prints its values at one precision that tells them apart", "[analysis][format]") {
  auto printed = [](const std::vector<double>& v, const std::string& column) {
    const int d = column_decimals(v, column);
    std::vector<std::string> out;
    for (double x : v) out.push_back(fixed_number(x, d));
    return out;
  };
  // The rounding cases of issue 28: ratios keep three significant digits.
  CHECK(printed({0.06, 0.193, 0.36}, "overlap_ratio") == std::vector<std::string>{"0.0600", "0.1930", "0.3600"});
  CHECK(printed({0.193}, "overlap_ratio") == std::vector<std::string>{"0.193"});
  // Never "1.0" beside "1": one precision, enough to tell them apart.
  CHECK(printed({0.99998, 1.0}, "coverage_ratio") == std::vector<std::string>{"0.99998", "1.00000"});
  CHECK(printed({18, 20, 58}, "turns") == std::vector<std::string>{"18", "20", "58"});
  CHECK(printed({2990.0, 1480.5}, "path_length_m") == std::vector<std::string>{"2990", "1480"});
  CHECK(printed({2990.0, 2990.4}, "path_length_m") == std::vector<std::string>{"2990.0", "2990.4"});
  // Rounding noise is not a difference.
  CHECK(printed({0.625242571995, 0.6252425719954}, "coverage_ratio") == std::vector<std::string>{"0.625", "0.625"});
  // Random near-equal values: distinct ones (beyond a millionth) print
  // distinct, and each keeps at least three significant digits.
  Rng rng(2812);
  for (int n = 0; n < 500; ++n) {
    const double base = std::exp(rng.uniform(std::log(1e-4), std::log(1e5)));
    std::vector<double> v;
    for (int k = 0; k < 6; ++k) v.push_back(base * (1.0 + std::pow(10.0, rng.uniform(-5.5, -1.0)) * (rng.uniform() - 0.5)));
    const char* column = n % 2 ? "pos" : "path_length_m";
    const std::vector<std::string> p = printed(v, column);
    const int d = column_decimals(v, column);
    for (std::size_t i = 0; i < v.size(); ++i) {
      CHECK(std::abs(std::stod(p[i]) - v[i]) <= 0.5 * std::pow(10.0, -d) * (1 + 1e-9));
      for (std::size_t j = 0; j < i; ++j)
        if (std::abs(v[i] - v[j]) > 1e-5 * std::max(v[i], v[j]) && d < 12) CHECK(p[i] != p[j]);
    }
    CHECK(std::abs(std::stod(p[0])) >= 0.0);
    CHECK(d >= 2 - static_cast<int>(std::floor(std::log10(*std::min_element(v.begin(), v.end())))));
  }
}
