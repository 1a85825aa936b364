// The LaTeX report's tables: a column per varying parameter, the constant
// ones in the caption, long values abbreviated with a legend, one precision
// per number column, and the page fit chosen from the width estimate.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "analysis/report/latex_table.hpp"
#include "analysis/report/latex_width.hpp"
#include "analysis/report/paper_table.hpp"
#include "analysis/report/report.hpp"
#include "core/random/rng.hpp"
#include "synthetic_results.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// A fleet sweep in miniature: two patterns x two partitions x two fleet
// sizes, the partition and fleet size also in params, a constant params
// entry (step=5), one trial a group.
std::vector<Cells> fleet_rows() {
  std::vector<Cells> rows;
  int trial = 0;
  for (const char* algorithm : {"parallel_line", "spiral_long_edge_first"})
    for (const char* vehicles : {"1", "2"})
      for (const char* partition : {"strips", "balanced"}) {
        const double k = 1.0 + trial * 0.37;
        rows.push_back({{"experiment", "fleets"},
                        {"trial", std::to_string(trial)},
                        {"seed", std::to_string(7 + trial)},
                        {"kind", "coverage"},
                        {"algorithm", algorithm},
                        {"region", "valley"},
                        {"altitude_m", "40"},
                        {"sweep_width_m", "40"},
                        {"vehicles", vehicles},
                        {"params", std::string("vehicles=") + vehicles + ";partition=" + partition + ";step=5"},
                        {"status", "ok"},
                        {"coverage_ratio", trial % 3 ? "1" : "0.99998"},
                        {"poa", "0.6355759222324632"},
                        {"pos", "0.6355759222324632"},
                        {"path_length_m", std::to_string(170000 * k)},
                        {"makespan_s", std::to_string(18000 / k)},
                        {"flight_time_s", std::to_string(18000 / k)},
                        {"total_time_s", std::to_string(31000 / k)},
                        {"energy_wh", std::to_string(1600 / k)},
                        {"sorties", std::to_string(1 + trial)},
                        {"overlap_ratio", std::to_string(0.04 + 0.01 * trial)},
                        {"turns", std::to_string(150 + 3 * trial)},
                        {"plan_time_ms", std::to_string(12 * k)}});
        ++trial;
      }
  return rows;
}

}  // namespace

TEST_CASE("LaTeX report: a column per varying parameter, the fixed ones named once in the caption") {
  const std::vector<ResultsSet> sets = {load_results(write_results("latex_fleet", fleet_rows()))};
  const Report r = build_report(sets, {});
  const LatexTable t = fitted_paper_table(r.sections.at(0), false);
  std::vector<std::string> labels;
  for (const LatexColumn& c : t.columns) labels.push_back(c.label);
  REQUIRE(t.key_columns == 3);
  // The params entries that vary are columns; "vehicles" once, not twice.
  CHECK(std::vector<std::string>(labels.begin(), labels.begin() + 3) ==
        std::vector<std::string>{"algorithm", "vehicles", "partition"});
  CHECK(std::count(labels.begin(), labels.end(), "vehicles") == 1);
  CHECK_THAT(t.caption, Catch::Contains("step 5") && Catch::Contains("altitude 40 m") &&
                            Catch::Contains("sweep width 40 m") && Catch::Contains("region valley"));
  // Equal in every group: in the caption, not a column. POS and POA in capitals.
  CHECK_THAT(t.caption, Catch::Contains("In every group: POS 0.636"));
  CHECK(std::find(labels.begin(), labels.end(), "POS") == labels.end());
  // The makespan repeats the flight time in every group: one of them only.
  CHECK(std::count(labels.begin(), labels.end(), "makespan") +
            std::count(labels.begin(), labels.end(), "flight time") ==
        1);
  // Blocks of the first column together, in order of first appearance.
  const std::vector<std::string>& alg = t.columns[0].cells;
  CHECK(std::is_sorted(alg.begin(), alg.end(), [](const std::string& a, const std::string& b) {
    return a == "parallel_line" && b != "parallel_line";
  }));
  CHECK(t.columns[2].cells == std::vector<std::string>{"strips", "balanced", "strips", "balanced", "strips", "balanced",
                                                       "strips", "balanced"});
  // One precision per column: never "1" beside "0.99998".
  const auto cov = std::find(labels.begin(), labels.end(), "coverage ratio");
  REQUIRE(cov != labels.end());
  for (const std::string& cell : t.columns[static_cast<std::size_t>(cov - labels.begin())].cells)
    CHECK(cell.size() == std::string("0.99998").size());

  const std::string tex = render_report_latex(r);
  CHECK_THAT(tex, !Catch::Contains("partition=") && !Catch::Contains("params"));
  for (const char* rule : {"\\toprule", "\\midrule", "\\bottomrule"}) CHECK(count(tex, rule) == 1);
  // 22 characters: abbreviated in the table, spelled out under it, once.
  CHECK(count(tex, "spiral\\_long\\ldots{}\\textsuperscript{a}") == 1);  // the block's first row only
  CHECK_THAT(tex, Catch::Contains("Abbreviated: \\textsuperscript{a}\\,spiral\\_\\allowbreak{}long"));
  CHECK_THAT(tex, Catch::StartsWith("% sarbench report; needs \\usepackage{booktabs}\n"));
  // 13 characters: whole.
  CHECK_THAT(tex, Catch::Contains("parallel\\_line &"));
  // Units in the header, on a line of their own.
  CHECK_THAT(tex, Catch::Contains("(m)"));
}

TEST_CASE("LaTeX report: the page fit follows the estimated width") {
  Rng rng(2828);
  for (int trial = 0; trial < 300; ++trial) {
    LatexTable t;
    t.label = "tab:random";
    t.caption = "random";
    const int columns = 1 + static_cast<int>(rng.uniform(0, 16));
    const int rows = 1 + static_cast<int>(rng.uniform(0, 80));
    for (int c = 0; c < columns; ++c) {
      LatexColumn col;
      col.numeric = rng.uniform() < 0.6;
      col.label = col.numeric ? "metric " + std::to_string(c) : "parameter name " + std::to_string(c);
      col.unit = col.numeric && rng.uniform() < 0.5 ? "m^2" : "";
      for (int r = 0; r < rows; ++r) {
        std::string v;
        const int len = static_cast<int>(rng.uniform(0, col.numeric ? 9 : 30));
        for (int i = 0; i < len; ++i)
          v += col.numeric ? static_cast<char>('0' + static_cast<int>(rng.uniform(0, 10)))
                           : "abcdefgh_xyz=;WM%&#"[static_cast<int>(rng.uniform(0, 19))];
        col.cells.push_back(v);
      }
      t.columns.push_back(col);
    }
    const LatexLayout layout = latex_layout(t);
    // At least the column gaps; and every column at least its widest short cell.
    CHECK(layout.width_pt >= 2 * kTabColSepPt * columns);
    const PageFit expected = layout.width_pt <= kTextWidthPt - 2              ? PageFit::portrait
                             : layout.width_pt <= kTextWidthPt * kScaleAtMost ? PageFit::scaled
                             : layout.width_pt <= kTextHeightPt               ? PageFit::landscape
                                                                              : PageFit::landscape_scaled;
    CHECK(layout.fit == expected);
    const std::string tex = render_latex_table(t);
    const bool landscape = expected == PageFit::landscape || expected == PageFit::landscape_scaled;
    const bool scaled = expected == PageFit::scaled || expected == PageFit::landscape_scaled;
    CHECK((count(tex, "\\begin{landscape}") > 0) == landscape);
    CHECK((count(tex, "\\resizebox{\\linewidth}{!}") > 0) == scaled);
    const std::vector<std::string> packages = latex_table_packages(t);
    CHECK((std::find(packages.begin(), packages.end(), "pdflscape") != packages.end()) == landscape);
    CHECK((std::find(packages.begin(), packages.end(), "graphicx") != packages.end()) == scaled);
    // Long rows go into parts of a page each; every part has its rules and its width comment.
    const std::size_t parts = count(tex, "\\begin{tabular}");
    CHECK(parts == (static_cast<std::size_t>(rows) + (landscape ? 19 : 35)) / (landscape ? 20 : 36));
    CHECK(count(tex, "\\bottomrule") == parts);
    CHECK(count(tex, "estimated width") == parts);
    CHECK(count(tex, "(continued)") == parts - 1);
    // Adding a column never makes the table narrower.
    LatexTable wider = t;
    wider.columns.push_back(t.columns.front());
    CHECK(latex_layout(wider).width_pt > layout.width_pt);
  }
}

TEST_CASE("LaTeX report: text width estimate from Computer Modern's widths") {
  // cmr9 digits are 4.625 pt; "parallel\_line" sets at 47.55 pt (measured with pdflatex).
  CHECK(small_text_width_pt("0123456789") == Approx(46.25).epsilon(0.001));
  CHECK(small_text_width_pt("parallel_line") == Approx(47.55).epsilon(0.01));
  CHECK(small_text_width_pt("expanding_square") == Approx(70.73).epsilon(0.02));
  CHECK(small_text_width_pt("ab") + small_text_width_pt("cd") == Approx(small_text_width_pt("abcd")));
  CHECK(small_text_width_pt("\xc3\xa9") == Approx(small_text_width_pt("e")).epsilon(0.15));  // é counts once
}

TEST_CASE("LaTeX report: metrics dropped to fit, unless asked for with --metrics") {
  std::vector<Cells> rows = fleet_rows();
  // Five more swept parameters take the width, and a long home position.
  for (Cells& c : rows) {
    const std::string t = c["trial"];
    c["params"] += ";alpha_weight=0." + t + ";beta_weight=1." + t + ";gamma_weight=2." + t + ";delta_weight=3." + t +
                   ";epsilon_weight=4." + t;
    c["home"] = t == "0" ? "(1.74239e-10,-4.49143e-10)" : "(-1504.65,-849.638)";
  }
  const std::vector<ResultsSet> sets = {load_results(write_results("latex_fit", rows))};
  const Report r = build_report(sets, {});
  const LatexTable fitted = fitted_paper_table(r.sections.at(0), false);
  const std::size_t shown = fitted.columns.size() - fitted.key_columns;
  // Dropped from the least important until it fits, but never below three
  // (POS, equal in every group, is in the caption).
  CHECK(shown + 1 < essential_metrics(r.sections.at(0)).size());
  CHECK(shown >= 3);
  CHECK((latex_layout(fitted).fit == PageFit::portrait || shown == 3));
  CHECK_THAT(render_report_latex(r), Catch::Contains("Further metrics"));
  // A home position to the decimetre.
  CHECK_THAT(render_report_latex(r), Catch::Contains("(0.0,\\allowbreak{}0.0)") || Catch::Contains("(0.0,0.0)"));
  // Every metric the caller names, whatever the width.
  const std::vector<std::string> many = {"path_length_m", "makespan_s", "flight_time_s", "plan_time_ms",
                                         "coverage_ratio"};
  ReportOptions options;
  options.metrics = many;
  const Report asked = build_report(sets, options);
  const LatexTable all = fitted_paper_table(asked.sections.at(0), true);
  CHECK(all.columns.size() == all.key_columns + many.size());
  CHECK(latex_layout(all).fit != PageFit::portrait);
  const std::string tex = render_report_latex(asked);
  CHECK_THAT(tex, Catch::StartsWith("% sarbench report; needs \\usepackage{booktabs,"));
}

TEST_CASE("LaTeX report: groups with failures and spread get a success and an IQR column") {
  std::vector<Cells> rows;
  for (int s = 0; s < 10; ++s)
    for (const char* planner : {"rrt", "rrt_connect"}) {
      const bool failed = std::string(planner) == "rrt" && s % 4 == 0;
      Cells c{{"experiment", "reach"},
              {"trial", std::to_string(rows.size())},
              {"seed", std::to_string(s)},
              {"kind", "reach"},
              {"algorithm", planner},
              {"region", "world"},
              {"status", failed ? "failed" : "ok"}};
      if (!failed) c["path_length_m"] = std::to_string(100 + s * 3.5);
      rows.push_back(c);
    }
  const std::vector<ResultsSet> sets = {load_results(write_results("latex_reach", rows))};
  const LatexTable t = fitted_paper_table(build_report(sets, {}).sections.at(0), false);
  std::vector<std::string> labels;
  for (const LatexColumn& c : t.columns) labels.push_back(c.label);
  CHECK(labels == std::vector<std::string>{"algorithm", "success", "path length", "IQR"});
  CHECK(t.columns[1].cells == std::vector<std::string>{"70", "100"});
  CHECK(t.columns[1].unit == "%");
  CHECK_THAT(t.caption, Catch::Contains("10 trials per group") && Catch::Contains("interquartile range"));
}
