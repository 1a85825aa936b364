// The results page's data block: the prior over the area in at most
// 200 x 200 blocks that keep its density, one scene per distinct area, every vehicle's path, and
// no text that could end a <script> element early.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/report/report.hpp"
#include "analysis/report/report_html.hpp"
#include "core/random/rng.hpp"
#include "synthetic_results.hpp"

using namespace sarbench;
using namespace sarbench::test;

namespace {

std::vector<Cells> rows(const std::string& algorithm, int n) {
  std::vector<Cells> out;
  for (int t = 0; t < n; ++t)
    out.push_back({{"experiment", "e"}, {"trial", std::to_string(t)}, {"seed", std::to_string(7 + t)},
                   {"kind", "coverage"}, {"algorithm", t % 2 ? algorithm : "parallel_line"}, {"region", "r"},
                   {"status", "ok"}, {"params", "vehicles=" + std::to_string(1 + t % 3) + ";partition=strips"},
                   {"path_length_m", std::to_string(100 + t)}});
  return out;
}

// A star-shaped, non-convex ring round (cx, cy).
Ring star(Rng& rng, double cx, double cy, double r) {
  Ring ring;
  const int n = 5 + static_cast<int>(rng.uniform() * 8);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, rr = r * (i % 2 ? 0.45 + 0.2 * rng.uniform() : 1.0);
    ring.push_back({cx + rr * std::cos(a), cy + rr * std::sin(a)});
  }
  return ring;
}

}  // namespace

TEST_CASE("html data: priors as density blocks, a scene per area, every vehicle's path") {
  const std::vector<ResultsSet> sets = {load_results(write_results("html_data", rows("spiral", 6)))};
  const Report report = build_report(sets, {});
  Rng rng(11);
  for (int round = 0; round < 25; ++round) {
    auto grid = std::make_shared<ProbabilityGrid>();
    grid->cols = 1 + static_cast<std::size_t>(rng.uniform() * 700);
    grid->rows = 1 + static_cast<std::size_t>(rng.uniform() * 700);
    grid->cell_m = 1 + rng.uniform() * 40;
    grid->origin = {-500 * rng.uniform(), -500 * rng.uniform()};
    grid->mass.resize(grid->cols * grid->rows);
    for (double& m : grid->mass) m = rng.uniform() < 0.3 ? 0.0 : rng.uniform();
    grid->mass[static_cast<std::size_t>(rng.uniform() * static_cast<double>(grid->mass.size()))] = 1.0 + rng.uniform();
    const double r = 200 + 800 * rng.uniform();
    CoverageScene scene;
    scene.region = Region(star(rng, 0, 0, r), {star(rng, 0, 0, r / 5)});
    scene.no_fly = {star(rng, r / 2, 0, r / 10)};
    scene.prior = grid;
    // Trials 0 and 1 share the scene; trial 2 flies a fleet over another area.
    CoverageScene other = scene;
    other.region = Region(star(rng, 10, 10, r), {});
    const std::size_t vehicles = 2 + static_cast<std::size_t>(rng.uniform() * 3);
    std::vector<std::vector<Vec3>> fleet(vehicles);
    for (auto& path : fleet)
      for (int i = 0, n = 1 + static_cast<int>(rng.uniform() * 50); i < n; ++i)
        path.push_back({r * rng.uniform(), r * rng.uniform(), 40});
    const std::vector<HtmlTrialMap> maps = {{0, 0, scene, {fleet[0]}}, {0, 1, scene, {fleet[1]}}, {0, 2, other, fleet}};
    const nlohmann::json data = nlohmann::json::parse(report_html_data(report, sets, maps));

    REQUIRE(data["scenes"].size() == 2);
    CHECK(data["trials"][0]["scene"] == data["trials"][1]["scene"]);
    CHECK(data["trials"][2]["scene"] != data["trials"][0]["scene"]);
    REQUIRE(data["trials"][2]["paths"].size() == vehicles);
    for (std::size_t v = 0; v < vehicles; ++v) CHECK(data["trials"][2]["paths"][v].size() == fleet[v].size());
    CHECK(data["trials"][3].count("scene") == 0);
    CHECK(data["scenes"][0]["parts"][0].size() == 2);  // outer ring and hole
    CHECK(data["scenes"][0]["no_fly"].size() == 1);

    // The blocks: the cells that meet the area's bounding box, in whole
    // cells, at most 200 a side, each the block's mean mass scaled to the
    // densest block's 1000 (computed here cell by cell).
    double lx = INFINITY, ly = INFINITY, hx = -INFINITY, hy = -INFINITY;
    for (const Vec2& q : scene.region.outer())
      lx = std::min(lx, q.x), ly = std::min(ly, q.y), hx = std::max(hx, q.x), hy = std::max(hy, q.y);
    const auto cell = [&](double v, double o, std::size_t n, bool up) {
      const double c = (v - o) / grid->cell_m;
      return static_cast<std::size_t>(std::clamp(up ? std::ceil(c) : std::floor(c), 0.0, static_cast<double>(n)));
    };
    const std::size_t c0 = cell(lx, grid->origin.x, grid->cols, false), c1 = cell(hx, grid->origin.x, grid->cols, true);
    const std::size_t r0 = cell(ly, grid->origin.y, grid->rows, false), r1 = cell(hy, grid->origin.y, grid->rows, true);
    const nlohmann::json& p = data["scenes"][0]["prior"];
    double top = 0;
    std::vector<double> sum, count;
    std::size_t ki = 1, bc = 0, br = 0;
    if (c0 < c1 && r0 < r1) {
      const std::size_t w = c1 - c0, h = r1 - r0;
      ki = (std::max(w, h) + kHtmlPriorBlocks - 1) / kHtmlPriorBlocks;
      bc = (w + ki - 1) / ki, br = (h + ki - 1) / ki;
      sum.assign(bc * br, 0.0), count.assign(bc * br, 0.0);
      for (std::size_t i = r0; i < r1; ++i)
        for (std::size_t j = c0; j < c1; ++j) {
          sum[((i - r0) / ki) * bc + (j - c0) / ki] += grid->at(i, j);
          count[((i - r0) / ki) * bc + (j - c0) / ki] += 1;
        }
      for (std::size_t b = 0; b < sum.size(); ++b) top = std::max(top, sum[b] / count[b]);
    }
    if (!(top > 0)) {
      CHECK(p.is_null());
      continue;
    }
    REQUIRE(p.is_object());
    CHECK(p["cols"] == bc);
    CHECK(p["rows"] == br);
    CHECK(bc <= kHtmlPriorBlocks);
    CHECK(br <= kHtmlPriorBlocks);
    CHECK(std::abs(p["block_m"].get<double>() - static_cast<double>(ki) * grid->cell_m) < 1e-9);
    CHECK(std::abs(p["x0"].get<double>() - (grid->origin.x + static_cast<double>(c0) * grid->cell_m)) <= 0.005);
    CHECK(std::abs(p["y0"].get<double>() - (grid->origin.y + static_cast<double>(r0) * grid->cell_m)) <= 0.005);
    REQUIRE(p["values"].size() == bc * br);
    for (std::size_t b = 0; b < sum.size(); ++b)
      CHECK(std::abs(p["values"][b].get<double>() - sum[b] / count[b] / top * 1000) <= 0.5 + 1e-6);
    CHECK(std::abs(p["max_density_km2"].get<double>() - top / (grid->cell_m * grid->cell_m) * 1e6) <=
          1e-9 * p["max_density_km2"].get<double>());
  }
}

TEST_CASE("html page: text from the results cannot end a script element") {
  const std::vector<ResultsSet> sets = {
      load_results(write_results("html_escape", rows("</script><script>alert(1)</script>", 4)))};
  const Report report = build_report(sets, {});
  const std::string data = report_html_data(report, sets, {});
  CHECK(data.find("</") == std::string::npos);
  // It still reads back to the same names.
  CHECK(nlohmann::json::parse(data)["trials"][1]["params"]["algorithm"] == "</script><script>alert(1)</script>");
  const std::string page = render_report_html(report, sets, {}, "/* vega */");
  std::size_t closes = 0;
  for (std::size_t at = 0; (at = page.find("</script", at)) != std::string::npos; ++at) ++closes;
  CHECK(closes == 4);  // the page's own: error handler, Vega, data, page script
  CHECK(page.find("/*SARBENCH_") == std::string::npos);
}
