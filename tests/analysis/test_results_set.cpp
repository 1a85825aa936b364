// Loading result sets: schema checks and one-line errors for bad input.
#include <bit>
#include <cctype>
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>

#include "analysis/analysis_error.hpp"
#include "analysis/columns.hpp"
#include "analysis/results_set.hpp"
#include "result_format/csv_text.hpp"
#include "result_format/shortest_double.hpp"
#include "result_format/results_table.hpp"
#include "synthetic_results.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {
test::Cells row(int trial) {
  return {{"experiment", "e"},      {"trial", std::to_string(trial)}, {"seed", "1"},
          {"kind", "coverage"},     {"algorithm", "parallel_line"},   {"status", "ok"},
          {"path_length_m", "10.5"}};
}

std::string error_of(const std::string& path) {
  try {
    load_results(path);
  } catch (const AnalysisInputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a results directory and a bare CSV file load") {
  const std::string dir = write_results("load_ok", {row(0), row(1)});
  const ResultsSet a = load_results(dir), b = load_results(dir + "/results.csv");
  CHECK(a.table.rows.size() == 2);
  CHECK(b.table.rows.size() == 2);
  CHECK(a.number(1, "path_length_m") == 10.5);
  CHECK_FALSE(a.number(1, "turns").has_value());
  CHECK_FALSE(a.manifest.has_value());
}

TEST_CASE("empty, truncated and foreign CSV files are refused with one line") {
  const auto dir = temp_dir("load_bad");
  write_file(dir / "empty.csv", "");
  CHECK_THAT(error_of((dir / "empty.csv").string()), Catch::Contains("empty file"));
  const std::string full = csv_text({row(0), row(1)});
  write_file(dir / "truncated.csv", full.substr(0, full.size() - 5));
  CHECK_THAT(error_of((dir / "truncated.csv").string()), Catch::Contains("truncated"));
  write_file(dir / "foreign.csv", "a,b,c\n1,2,3\n");
  CHECK_THAT(error_of((dir / "foreign.csv").string()),
             Catch::Contains("missing column(s) experiment, trial, seed, kind, algorithm, status"));
  CHECK_THAT(error_of((dir / "missing.csv").string()), Catch::Contains("no such file"));
  for (const std::string& e : {error_of((dir / "empty.csv").string()), error_of((dir / "truncated.csv").string())})
    CHECK(e.find('\n') == std::string::npos);
}

TEST_CASE("columns are read by name: newer files with more columns, older ones with fewer") {
  const auto dir = temp_dir("load_versions");
  const std::string full = csv_text({row(0), row(1)});
  std::string extra;  // a newer schema with one more column
  for (char c : full) extra += c == '\n' ? std::string(",x\n") : std::string(1, c);
  write_file(dir / "extra.csv", extra);
  const ResultsSet newer = load_results((dir / "extra.csv").string());
  CHECK(newer.number(1, "path_length_m") == 10.5);
  CHECK(newer.cell(0, "x") == "x");
  // An older file: no coverage_ratio column (schema version 1).
  const ResultsTable t = parse_results_csv(full, "full");
  std::string older;
  const int drop = t.column("coverage_ratio");
  REQUIRE(drop >= 0);
  for (const auto* r : {&t.columns, &t.rows[0], &t.rows[1]}) {
    std::string line;
    for (std::size_t c = 0; c < r->size(); ++c)
      if (static_cast<int>(c) != drop) {
        if (!line.empty()) line += ',';
        line += csv_escape((*r)[c]);
      }
    older += line + "\n";
  }
  write_file(dir / "older.csv", older);
  const ResultsSet old_set = load_results((dir / "older.csv").string());
  CHECK(old_set.number(1, "path_length_m") == 10.5);
  CHECK_FALSE(old_set.number(0, "coverage_ratio").has_value());
  CHECK_THROWS_WITH(require_columns(old_set, {"coverage_ratio"}, "--metrics"),
                    Catch::Contains("no column \"coverage_ratio\" (added in CSV schema version 2"));
}

TEST_CASE("a manifest's CSV schema version must be a positive integer; any version loads") {
  const std::string dir = write_results("load_schema", {row(0)});
  for (const char* v : {"1", "2", "3"}) {
    write_file(std::filesystem::path(dir) / "manifest.json",
               std::string(R"({"csv_schema_version": )") + v + R"(, "scenario": {"text": "{}"}})");
    CHECK(error_of(dir).empty());
  }
  write_file(std::filesystem::path(dir) / "manifest.json", R"({"csv_schema_version": "two", "scenario": {"text": "{}"}})");
  CHECK_THAT(error_of(dir), Catch::Contains("csv_schema_version is \"two\""));
  write_file(std::filesystem::path(dir) / "manifest.json", R"({"scenario": {"text": "{}"}})");
  CHECK_THAT(error_of(dir), Catch::Contains("no csv_schema_version"));
}

TEST_CASE("a cell that is not a number is reported with its row and column") {
  Cells bad = row(0);
  bad["path_length_m"] = "ten";
  const ResultsSet s = load_results(write_results("load_nan", {bad}));
  CHECK_THROWS_WITH(s.number(0, "path_length_m"), Catch::Contains("row 2, column path_length_m"));
}

TEST_CASE("unknown columns are named with the known ones") {
  const ResultsSet s = load_results(write_results("load_cols", {row(0)}));
  CHECK_NOTHROW(require_columns(s, {"algorithm", "turns"}, "--by"));
  CHECK_THROWS_WITH(require_columns(s, {"algoritm"}, "--by"), Catch::StartsWith("--by: unknown column \"algoritm\""));
}

// append_number writes whole numbers through the integer conversion: the
// text must be exactly the shortest round-trip form of the double.
TEST_CASE("CSV numbers are the shortest round-trip form of the double", "[results]") {
  auto shortest = [](double v) {
    char buf[64];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  };
  std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.5, 1e-7, 99999.0, -99999.0, 100000.0, -100000.0,
                                120000.0, 1e15, 1e16, 123456789.0, 0.1, 2.5e-300, 1.7976931348623157e308};
  for (int i = -120000; i <= 120000; i += 7) values.push_back(i);
  for (int i = 0; i <= 16; ++i) values.push_back(std::pow(10.0, i));
  std::uint64_t x = 88172645463325252ull;
  for (int i = 0; i < 20000; ++i) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    values.push_back(std::bit_cast<double>(x));
    values.push_back(static_cast<double>(static_cast<std::int64_t>(x % 400000) - 200000) / (i % 3 == 0 ? 1.0 : 4.0));
  }
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    std::string line;
    append_number(line, v);
    INFO(shortest(v));
    CHECK(line == shortest(v));
    double back = 1.0;
    std::from_chars(line.data(), line.data() + line.size(), back);
    CHECK(std::bit_cast<std::uint64_t>(back) == std::bit_cast<std::uint64_t>(v));
  }
}

// write_shortest lays out Dragonbox's digits itself; it must give
// std::to_chars's characters wherever the layout changes: the choice of
// fixed against scientific (0.0001 is "1e-04", 0.001 "0.001"), the point
// inside the digits or before leading zeros, one- and three-digit
// exponents, subnormals, the irregular spacing at powers of two, 2^53 and
// beyond (handed to the standard library), and negative values.
TEST_CASE("the fast shortest-double writer matches std::to_chars", "[results]") {
  std::vector<double> values;
  for (int e = -1074; e <= 1023; ++e) {
    const double p = std::ldexp(1.0, e);
    values.insert(values.end(), {p, std::nextafter(p, 0.0), std::nextafter(p, 1e308), 3 * p, p * 1.1});
  }
  for (int e = -323; e <= 308; ++e) {
    const double p = std::pow(10.0, e);
    values.insert(values.end(), {p, std::nextafter(p, 0.0), std::nextafter(p, 1e308), 1.5 * p, 1.25 * p, 9.99 * p});
  }
  values.insert(values.end(), {9007199254740991.0, 9007199254740992.0, 9007199254740993.0, 4503599627370495.5,
                               std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                               std::numeric_limits<double>::max(), 0.1, 0.2, 0.3, 1.0 / 3.0, 2.0 / 3.0});
  std::uint64_t x = 0x9E3779B97F4A7C15ull;
  auto next = [&] {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    return x;
  };
  for (int i = 0; i < 200000; ++i) {
    values.push_back(std::bit_cast<double>(next()));
    // k significant digits at a decimal exponent from -12 to 20: what
    // results hold (times, lengths, ratios, energies), fixed and scientific.
    const int k = 1 + static_cast<int>(next() % 17);
    const double digits = static_cast<double>(next() % static_cast<std::uint64_t>(std::pow(10.0, k)));
    values.push_back(digits * std::pow(10.0, static_cast<int>(next() % 33) - 12 - k));
    values.push_back(static_cast<double>(next() >> 11) * 0x1p-53 * 1000.0);
  }
  std::size_t checked = 0, wrong = 0;
  std::string first_wrong;
  for (double v : values)
    for (double s : {v, -v}) {
      if (!std::isfinite(s)) continue;
      char want[64], got[64];
      const std::string_view w(want, static_cast<std::size_t>(std::to_chars(want, want + sizeof want, s).ptr - want));
      const std::string_view g(got, static_cast<std::size_t>(write_shortest(got, s) - got));
      ++checked;
      if (w != g && wrong++ == 0) first_wrong = std::string(w) + " written as " + std::string(g);
    }
  INFO(first_wrong);
  CHECK(checked > 600000);
  CHECK(wrong == 0);
}

TEST_CASE("column labels carry their unit once") {
  CHECK(column_label("energy_wh") == "energy (Wh)");
  CHECK(column_label("mean_power_w") == "mean power (W)");
  CHECK(column_label("path_length_m") == "path length (m)");
  CHECK(column_label("speed_m_s") == "speed (m/s)");
  CHECK(column_label("plan_time_ms") == "plan time (ms)");
  CHECK(column_label("turns") == "turns");
  // Every metric: the unit's name is not left in the words before it.
  for (const std::string& c : metric_columns()) {
    const std::string label = column_label(c), unit = column_unit(c);
    if (unit.empty()) continue;
    std::string lower_unit;
    for (unsigned char ch : unit) lower_unit += static_cast<char>(std::tolower(ch));
    const std::string words = label.substr(0, label.size() - unit.size() - 3);
    const bool repeated = words.size() >= lower_unit.size() + 1 &&
                          words.compare(words.size() - lower_unit.size() - 1, std::string::npos, " " + lower_unit) == 0;
    INFO(c << ": " << label);
    CHECK_FALSE(repeated);
  }
}
