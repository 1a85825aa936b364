// Search effectiveness (issue 11): priors, detection models, the kinematic
// clock, budgets, the POS figures and sampled targets, the .npy reader.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/coverage/pattern_registry.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/search/detection.hpp"
#include "core/search/probability_grid.hpp"
#include "core/flight/flight.hpp"
#include "core/flight/timed_path.hpp"
#include "experiments/areas/raster_file.hpp"
#include "experiments/runner/run_trial.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sweep/trial_space.hpp"

using namespace sarbench;

namespace {

VehicleProfile iris() { return *find_profile("px4_iris_sitl"); }

std::vector<ResultRow> run_all(const std::string& text) {
  const Scenario s = parse_scenario(text, SARBENCH_SOURCE_DIR "/scenarios/test_search.json");
  const TrialSpace space(s);
  std::vector<ResultRow> rows;
  for (std::uint64_t i = 0; i < space.size(); ++i) rows.push_back(run_trial(space.trial(i), RunFlags{}));
  return rows;
}

std::string coverage_scenario(const std::string& region, const std::string& target, const std::string& patterns,
                              const std::string& extra = "") {
  return R"({"format_version": 1, "name": "s", "seed": 3, "experiments": [{"name": "e", "kind": "coverage",
    "regions": [)" + region + R"(], "sweep_width_m": 10, "altitude_m": 25, "speed_m_s": 8,
    "patterns": )" + patterns + R"(, "target": )" + target + extra + "}]}";
}

const std::string kThesis = R"({"name": "thesis", "length_m": 300, "breadth_m": 100, "home": "A"})";
const std::string kAllFixed =
    R"(["parallel_line", "creeping_line", "spiral_long_edge_first", "spiral_short_edge_first", "expanding_square", "sector_search"])";

}  // namespace

TEST_CASE("the search clock is the kinematic model's, takeoff included", "[search]") {
  const std::vector<Vec3> w = {{50, 0, 25}, {50, 80, 25}, {120, 80, 25}};
  const VehicleProfile p = iris();
  const TimedPath tp = time_search_path({0, 0}, w, 10, p);
  const MissionTiming m = time_mission({0, 0}, w, 10, p);
  REQUIRE(tp.segments() == 3);
  CHECK(tp.t.front() == Approx(m.takeoff_s));
  CHECK(tp.end_time() == Approx(m.mission_time_s).epsilon(1e-12));
  CHECK(tp.length() == Approx(50 + 80 + 70));
  double last = 0.0;
  for (double d = 0.0; d <= tp.length(); d += 0.5) {
    const double t = tp.time_at_distance(d);
    CHECK(t >= last - 1e-12);
    last = t;
  }
  // Slower than distance / speed: it accelerates, brakes for the corners.
  CHECK(tp.time_at_distance(50) - tp.t.front() > 50.0 / 10.0);
}

TEST_CASE("budgets cut the pattern where the search stops", "[search]") {
  const std::vector<Vec3> w = {{50, 0, 25}, {50, 80, 25}, {120, 80, 25}};
  const std::vector<Vec3> c = cut_to_length({0, 0}, w, 100.0);
  REQUIRE(c.size() == 2);
  CHECK(c.back().x == Approx(50));
  CHECK(c.back().y == Approx(50));
  CHECK(cut_to_length({0, 0}, w, 1e9).size() == 3);
  const VehicleProfile p = iris();
  const double budget = 25.0;
  const FlightConditions at{10, &p, nullptr};
  const Flight cut = cut_to_mission_time(fly({0, 0}, w, {0, 0}, at), budget, at);
  const double got = time_mission({0, 0}, cut.waypoints, 10, p).mission_time_s;
  CHECK(cut.timing.mission_time_s == got);
  CHECK(got <= budget);
  CHECK(got > budget - 0.05);
}

TEST_CASE("acceptance 1: uniform prior, footprint pd 1 and 0.7", "[search][acceptance]") {
  for (const ResultRow& row : run_all(coverage_scenario(kThesis, R"({"prior": "uniform"})", kAllFixed))) {
    INFO(row.text(Column::algorithm) << ": " << row.text(Column::error));
    REQUIRE(row.text(Column::status) == "ok");
    CHECK(*row.number(Column::poa) == Approx(1.0).epsilon(1e-12));
    if (*row.number(Column::coverage_ratio) == Approx(1.0).epsilon(1e-9)) {
      CHECK(std::abs(*row.number(Column::pos) - 1.0) <= 1e-6);
      REQUIRE(row.has(Column::t_pos90_s));
      CHECK(*row.number(Column::t_pos50_s) < *row.number(Column::t_pos90_s));
      CHECK(*row.number(Column::t_pos90_s) <= *row.number(Column::mission_time_s));
    } else {
      CHECK(*row.number(Column::pos) < 0.99);
      CHECK(!row.has(Column::t_pos90_s));
    }
  }
  // Single coverage: home on the first waypoint (no transit looking at the
  // tracks ahead), parallel tracks one footprint apart.
  const std::string single = R"({"name": "thesis", "length_m": 300, "breadth_m": 100, "home": {"x_m": 5, "y_m": 5}})";
  const auto rows = run_all(coverage_scenario(single, R"({"prior": "uniform", "detection": {"kind": "footprint", "pd": 0.7}})",
                                              R"(["parallel_line", "creeping_line"])"));
  for (const ResultRow& row : rows) {
    INFO(row.text(Column::algorithm));
    CHECK(std::abs(*row.number(Column::pos) - 0.7) <= 1e-6);
  }
}

TEST_CASE("a target on the shared side of two lanes' footprints is seen whatever the path's rounding", "[search]") {
  // Cell centres on rows y = 0, 10, ..., 60; two lanes of a 20 m footprint
  // at y = 10 and 30 whose shared side, y = 20, runs through a row. The
  // lanes are moved apart by a rounding error: the row stays seen.
  ProbabilityGrid g;
  g.origin = {0, -5};
  g.cell_m = 10;
  g.cols = 10;
  g.rows = 7;
  g.mass.assign(g.cols * g.rows, 1.0 / 70.0);
  const DetectionModel footprint{DetectionModel::Kind::footprint, 1.0, 20.0};
  for (double gap : {0.0, 1e-13, 4e-12}) {
    INFO("lanes " << gap << " m further apart than the footprint");
    const double lo = 10.0 - 0.5 * gap, hi = 30.0 + 0.5 * gap;
    const std::vector<Vec3> w = {{0, lo, 25}, {100, lo, 25}, {100, hi, 25}, {0, hi, 25}};
    const TimedPath tp = time_search_path({0, lo}, w, 8, iris());
    // Rows 0-40 are inside a lane's footprint; rows 50 and 60 are not.
    CHECK(evaluate_search(g, tp, footprint, 1.0).pos == Approx(50.0 / 70.0).epsilon(1e-12));
  }
}

TEST_CASE("acceptance 2: found_pct of 10^4 targets agrees with pos", "[search][acceptance]") {
  const std::string field = R"({"name": "field", "file": "areas/f2c_test_field.geojson", "home": "centre"})";
  for (const std::string& region : {kThesis, field})
    for (const std::string& target :
         {std::string(R"({"prior": "uniform", "targets_per_trial": 10000})"),
          std::string(R"({"prior": "uniform", "detection": {"kind": "footprint", "pd": 0.6}, "targets_per_trial": 10000})"),
          std::string(R"({"prior": "uniform", "detection": {"kind": "disc", "radius_m": 4}, "targets_per_trial": 10000})")}) {
      for (const ResultRow& row : run_all(coverage_scenario(region, target, kAllFixed))) {
        INFO(row.text(Column::region) << " " << row.text(Column::algorithm) << " " << target << ": "
                                      << row.text(Column::error));
        REQUIRE(row.text(Column::status) == "ok");
        CHECK(std::abs(*row.number(Column::found_pct) - 100.0 * *row.number(Column::pos)) <= 1.5);
        CHECK(*row.number(Column::median_time_to_find_s) > 0.0);
      }
    }
  // A gaussian prior too, and seeds matter: two seeds draw different targets.
  const auto rows = run_all(coverage_scenario(
      kThesis, R"({"prior": {"kind": "gaussian", "centre": [150, 50], "sigma_m": 40}, "targets_per_trial": 10000})",
      R"(["parallel_line", "density_strips"])", R"(, "seeds": 2)"));
  REQUIRE(rows.size() == 4);
  for (const ResultRow& row : rows) {
    INFO(row.text(Column::algorithm));
    CHECK(std::abs(*row.number(Column::found_pct) - 100.0 * *row.number(Column::pos)) <= 1.5);
  }
  CHECK(*rows[0].number(Column::mean_time_to_find_s) != *rows[1].number(Column::mean_time_to_find_s));
}

namespace {
std::string npy_file(const std::string& name, std::size_t rows, std::size_t cols, const std::vector<double>& v);
}

TEST_CASE("acceptance 0: found_pct / 100 estimates pos over the whole prior, with and without a crop",
          "[search][acceptance]") {
  // A raster of 5 m cells reaching past the 300 x 100 m region on every
  // side (mass outside the searchable area), then cropped to a circle that
  // cuts the region too: found_pct counts targets drawn from the whole
  // raster, pos the searchable cells of the cropped one.
  const std::size_t rows = 64, cols = 120;
  std::vector<double> v(rows * cols);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const double x = -150.0 + 5.0 * (static_cast<double>(c) + 0.5), y = -110.0 + 5.0 * (static_cast<double>(r) + 0.5);
      v[r * cols + c] = 0.2 + std::exp(-((x - 200) * (x - 200) + (y - 60) * (y - 60)) / (2.0 * 80.0 * 80.0));
    }
  const std::string file = npy_file("found_pct_raster.npy", rows, cols, v);
  const std::string raster = R"({"kind": "raster", "file": ")" + file + R"(", "cell_m": 5, "centre": [150, 50], "row0": "south")";
  const std::string patterns = R"(["parallel_line", "spiral_long_edge_first", "expanding_square", "sector_search", "density_strips", "greedy_lookahead"])";
  struct Case {
    std::string prior, extra;
  };
  const std::vector<Case> cases = {
      {raster + "}", R"(, "budget": {"path_length_m": 1500})"},
      {raster + R"(, "crop_radius_m": 120})", R"(, "budget": {"path_length_m": 1500})"},
      {raster + R"(, "crop_radius_m": 120})", ""},
      {raster + R"(, "crop_radius_m": 120})", R"(, "fleet": {"vehicles": [2]}, "budget": {"path_length_m": 1500})"},
      {R"({"kind": "gaussian", "centre": [280, 60], "sigma_m": 60})", R"(, "budget": {"path_length_m": 1500})"},
      {R"({"kind": "isrid", "ipp": [150, 50], "terrain": "flat", "climate": "temperate"})", ""}};
  for (const Case& k : cases) {
    const auto rows_out = run_all(coverage_scenario(
        kThesis, R"({"prior": )" + k.prior + R"(, "detection": {"kind": "footprint", "pd": 0.8}, "targets_per_trial": 10000})",
        patterns, k.extra));
    for (const ResultRow& row : rows_out) {
      INFO(row.text(Column::algorithm) << " " << k.prior << k.extra << ": " << row.text(Column::error));
      REQUIRE(row.text(Column::status) == "ok");
      const double pos = *row.number(Column::pos), poa = *row.number(Column::poa);
      CHECK(pos <= poa + 1e-12);
      CHECK(std::abs(*row.number(Column::found_pct) - 100.0 * pos) <= 1.5);
    }
  }
}

TEST_CASE("inverse cube: Koopman's lateral range curve and sweep width", "[search]") {
  DetectionModel m;
  m.kind = DetectionModel::Kind::inverse_cube;
  m.width_m = 20.0;
  // A long straight pass (50 W each side) approximates the infinite one.
  TimedPath tp;
  tp.xy = {{-1000, 0}, {1000, 0}};
  tp.s = {0, 2000};
  tp.t = {0, 200};
  SegmentTiming g;
  g.length = 2000;
  g.v_in = g.peak = g.v_out = 10;
  g.time_s = 200;
  tp.seg = {g};
  double swept = 0.0;
  for (double x : {2.0, 5.0, 10.0, 20.0, 40.0}) {
    ProbabilityGrid one;
    one.origin = {-0.5, x - 0.5};
    one.cell_m = 1;
    one.cols = one.rows = 1;
    one.mass = {1.0};
    const double p = evaluate_search(one, tp, m, 1.0).pos;
    CHECK(p == Approx(1.0 - std::exp(-m.width_m * m.width_m / (4 * std::numbers::pi * x * x))).epsilon(1e-3));
  }
  // The lateral range curve integrates to W (within the 5 W cut-off).
  ProbabilityGrid strip;
  strip.cell_m = 0.05;
  strip.cols = 1;
  strip.rows = static_cast<std::size_t>(2 * 5 * m.width_m / strip.cell_m);
  strip.origin = {-0.025, -5 * m.width_m};
  strip.mass.assign(strip.rows, strip.cell_m);
  swept = evaluate_search(strip, tp, m, 1.0).pos;
  // The cut-off drops 2 x integral over x > 5 W of W^2 / (4 pi x^2) = W / (10 pi).
  CHECK(swept == Approx(m.width_m * (1.0 - 1.0 / (10.0 * std::numbers::pi))).epsilon(0.003));
  // Two passes combine as 1 - (1 - p)^2.
  tp.xy = {{-1000, 0}, {1000, 0}, {-1000, 0}};
  tp.s = {0, 2000, 4000};
  tp.t = {0, 200, 400};
  tp.seg = {g, g};
  ProbabilityGrid one;
  one.origin = {-0.5, 9.5};
  one.cell_m = 1;
  one.cols = one.rows = 1;
  one.mass = {1.0};
  const double p1 = 1.0 - std::exp(-m.width_m * m.width_m / (4 * std::numbers::pi * 100.0));
  CHECK(evaluate_search(one, tp, m, 1.0).pos == Approx(1.0 - (1.0 - p1) * (1.0 - p1)).epsilon(1e-3));
}

TEST_CASE("disc detection: radius from the field of view, passes combine", "[search]") {
  const std::string disc = R"({"prior": "uniform", "detection": {"kind": "disc", "fov_deg": 90}})";
  // fov 90 at 25 m: radius 25 m; a single pass along the middle of a 300 x
  // 50 rectangle sees everything.
  const std::string region = R"({"name": "r", "length_m": 300, "breadth_m": 50, "home": {"x_m": 0, "y_m": 25}})";
  const std::string text = R"({"format_version": 1, "name": "s", "seed": 3, "experiments": [{"name": "e", "kind": "coverage",
    "regions": [)" + region + R"(], "sweep_width_m": 50, "altitude_m": 25, "speed_m_s": 8,
    "patterns": ["parallel_line"], "target": )" + disc + "}]}";
  const auto rows = run_all(text);
  REQUIRE(rows[0].text(Column::status) == "ok");
  // Everything but the far end's corners outside the last disc:
  // 25 x 50 - pi 25^2 / 2 of 300 x 50.
  CHECK(*rows[0].number(Column::pos) == Approx(1.0 - (1250.0 - std::numbers::pi * 625.0 / 2.0) / 15000.0).epsilon(2e-3));
  // pd 0.5 with two passes over a cell: 0.75.
  TimedPath tp;
  tp.xy = {{-100, 0}, {100, 0}, {100, 200}, {-100, 200}, {-100, 0}, {100, 0}};
  SegmentTiming g;
  g.length = 200;
  g.v_in = g.peak = g.v_out = 1;
  g.time_s = 200;
  tp.seg.assign(5, g);
  for (int i = 0; i < 6; ++i) tp.s.push_back(200.0 * i), tp.t.push_back(200.0 * i);
  ProbabilityGrid one;
  one.origin = {-0.5, 1.5};
  one.cell_m = 1;
  one.cols = one.rows = 1;
  one.mass = {1.0};
  DetectionModel m;
  m.kind = DetectionModel::Kind::disc;
  m.radius_m = 5;
  m.pd = 0.5;
  const SearchFigures f = evaluate_search(one, tp, m, 1.0, 100);
  CHECK(f.pos == Approx(0.75));
  // Detected on entering the disc: x = -sqrt(25 - 4) on the first leg.
  REQUIRE(f.t_pos50_s);
  CHECK(*f.t_pos50_s == Approx(100 - std::sqrt(21.0)));
  CHECK(f.curve.back().pos == Approx(0.75));
  for (std::size_t i = 1; i < f.curve.size(); ++i) CHECK(f.curve[i].pos >= f.curve[i - 1].pos);
}

TEST_CASE("priors: ISRID rings, gaussian mass, sampling", "[search]") {
  TargetPrior isrid;
  isrid.kind = TargetPrior::Kind::isrid;
  isrid.rings.q = isrid_quartiles_m("flat", "temperate");
  CHECK(isrid.rings.cdf(600) == Approx(0.25));
  CHECK(isrid.rings.cdf(1800) == Approx(0.5));
  CHECK(isrid.rings.cdf(3200) == Approx(0.75));
  CHECK(isrid.rings.cdf(9900) == Approx(0.95));
  CHECK(isrid.rings.cdf(isrid.rings.max_radius()) == Approx(1.0));
  for (double u : {0.1, 0.3, 0.6, 0.9, 0.99}) CHECK(isrid.rings.cdf(isrid.rings.quantile(u)) == Approx(u));
  CHECK_THROWS_AS(isrid_quartiles_m("swamp", "temperate"), std::invalid_argument);
  // Mass within 1.8 km on the grid: half.
  isrid.grid_m = 20;
  const double r = 1800;
  const SearchArea circle = SearchArea::plain(Region(Ring{{-r, -r}, {r, -r}, {r, r}, {-r, r}}));
  const auto g = isrid.grid_for(circle);
  double inside = 0.0;
  for (std::size_t i = 0; i < g->rows; ++i)
    for (std::size_t j = 0; j < g->cols; ++j)
      if (norm(g->centre(i, j)) <= r) inside += g->at(i, j);
  CHECK(inside == Approx(0.5).epsilon(0.01));
  Rng rng(5);
  const auto samples = sample_targets(isrid, circle, 20000, rng);
  std::size_t near = 0;
  for (const Vec2& p : samples) near += norm(p) <= r;
  CHECK(static_cast<double>(near) / 20000.0 == Approx(0.5).epsilon(0.03));

  TargetPrior gauss;
  gauss.kind = TargetPrior::Kind::gaussian;
  gauss.centre = {10, -20};
  gauss.sigma_x_m = 30;
  gauss.sigma_y_m = 10;
  gauss.rotation_deg = 30;
  gauss.grid_m = 2;
  const SearchArea box = SearchArea::plain(Region(Ring{{-200, -200}, {200, -200}, {200, 200}, {-200, 200}}));
  CHECK(gauss.grid_for(box)->total() == Approx(1.0).epsilon(1e-4));
  CHECK(probability_of_area(*gauss.grid_for(box), box) == Approx(1.0).epsilon(1e-4));
  const auto gs = sample_targets(gauss, box, 20000, rng);
  double along = 0.0;
  for (const Vec2& p : gs) {
    const Vec2 d = p - gauss.centre;
    const double u = d.x * std::cos(std::numbers::pi / 6) + d.y * std::sin(std::numbers::pi / 6);
    along += u * u;
  }
  CHECK(std::sqrt(along / 20000.0) == Approx(30.0).epsilon(0.03));
}

namespace {
std::string npy(const std::string& header_dict, const std::string& data, int major = 1) {
  std::string h = header_dict;
  const std::size_t pre = major == 1 ? 10 : 12;
  while ((pre + h.size() + 1) % 64 != 0) h += ' ';
  h += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(major);
  out += '\0';
  if (major == 1) {
    out += static_cast<char>(h.size() & 0xff);
    out += static_cast<char>(h.size() >> 8);
  } else {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((h.size() >> (8 * i)) & 0xff);
  }
  return out + h + data;
}
std::string write_temp(const std::string& name, const std::string& bytes) {
  const auto p = std::filesystem::temp_directory_path() / ("sarbench_test_" + name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}
template <class T>
std::string raw(std::initializer_list<T> v) {
  std::string s;
  for (T x : v) s.append(reinterpret_cast<const char*>(&x), sizeof x);
  return s;
}
std::string npy_file(const std::string& name, std::size_t rows, std::size_t cols, const std::vector<double>& v) {
  std::string data;
  for (double x : v) data.append(reinterpret_cast<const char*>(&x), sizeof x);
  return write_temp(name, npy("{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                                  std::to_string(cols) + "), }",
                              data));
}
}  // namespace

TEST_CASE(".npy reader: v1 and v2 headers, float64 and float32, bad files", "[search][npy]") {
  const RasterData a = read_npy(write_temp(
      "a.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }", raw<double>({1, 2, 3, 4, 5, 6}))));
  CHECK(a.rows == 2);
  CHECK(a.cols == 3);
  CHECK(a.values == std::vector<double>{1, 2, 3, 4, 5, 6});
  const RasterData b = read_npy(write_temp(
      "b.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (1, 2), }", raw<float>({0.5f, 0.25f}), 2)));
  CHECK(b.values == std::vector<double>{0.5, 0.25});
  const auto fails = [](const std::string& name, const std::string& bytes, const std::string& what) {
    INFO(name);
    try {
      read_npy(write_temp(name, bytes));
      FAIL("accepted");
    } catch (const std::runtime_error& e) {
      CHECK_THAT(e.what(), Catch::Contains(what));
    }
  };
  fails("magic.npy", "NOTNUMPY", "bad magic");
  fails("dtype.npy", npy("{'descr': '<i8', 'fortran_order': False, 'shape': (1, 1), }", raw<double>({1})), "dtype");
  fails("big.npy", npy("{'descr': '>f8', 'fortran_order': False, 'shape': (1, 1), }", raw<double>({1})), "dtype");
  fails("size.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 2), }", raw<double>({1, 2, 3})), "bytes");
  fails("fortran.npy", npy("{'descr': '<f8', 'fortran_order': True, 'shape': (1, 1), }", raw<double>({1})), "C order");
  fails("dims.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (4,), }", raw<double>({1, 2, 3, 4})), "2-D");
  fails("missing.npy", "", "bad magic");
  CHECK_THROWS_WITH(read_npy("/nonexistent/x.npy"), Catch::Contains("no such file"));
}

TEST_CASE("prior-aware patterns need a prior and respect budget and no-fly zones", "[search]") {
  const std::string zone = R"({"name": "z", "polygon": [[0,0],[600,0],[600,400],[0,400]], "home": {"x_m": 20, "y_m": 20},
      "no_fly": [[[250,100],[350,100],[350,300],[250,300]]]})";
  const auto rows = run_all(coverage_scenario(
      zone, R"({"prior": {"kind": "gaussian", "centre": [300, 200], "sigma_m": 120}})",
      R"(["density_strips", "greedy_lookahead", "parallel_line"])", R"(, "budget": {"path_length_m": 3000}, "no_fly_margin_m": 5)"));
  REQUIRE(rows.size() == 3);
  for (const ResultRow& row : rows) {
    INFO(row.text(Column::algorithm) << ": " << row.text(Column::error));
    REQUIRE(row.text(Column::status) == "ok");
    // The budget counts the transit from home.
    CHECK(*row.number(Column::path_length_m) <= 3000.0 + 1e-6);
  }
  // Prior-aware beats the lawnmower under the same budget.
  CHECK(*rows[0].number(Column::pos) > *rows[2].number(Column::pos));
  CHECK(*rows[1].number(Column::pos) > *rows[2].number(Column::pos));
  // Without a target they are refused when the scenario is read.
  CHECK_THROWS_WITH(parse_scenario(R"({"format_version": 1, "name": "s", "experiments": [{"name": "e", "kind": "coverage",
    "regions": [{"name": "r", "length_m": 100, "breadth_m": 100}], "sweep_width_m": 10, "altitude_m": 25,
    "speed_m_s": 8, "patterns": ["density_strips"]}]})", "x.json"),
                    Catch::Contains("needs a \"target\""));
}

TEST_CASE("GIS rasters through GDAL: an ESRI ASCII grid, northern row first", "[search][gdal]") {
  const std::string asc = write_temp("prior.asc",
                                     "ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 10\nNODATA_value -9999\n"
                                     "1 2 3\n4 5 -9999\n");
  const RasterData r = read_raster_file(asc);
  REQUIRE(r.rows == 2);
  REQUIRE(r.cols == 3);
  CHECK(r.values[0] == 1);
  CHECK(r.values[3] == 4);
  CHECK(r.has_nodata);
  CHECK(r.values[5] == r.nodata);
  CHECK(r.georeferenced);
  CHECK(r.geotransform[1] == 10);
  // In a scenario: the first row is the northern one, no-data is zero mass.
  const std::string text = R"({"format_version": 1, "name": "s", "experiments": [{"name": "e", "kind": "coverage",
    "regions": [{"name": "north", "polygon": [[0, 10], [30, 10], [30, 20], [0, 20]]}], "sweep_width_m": 10, "altitude_m": 25,
    "speed_m_s": 8, "patterns": ["parallel_line"],
    "target": {"prior": {"kind": "raster", "file": ")" + asc + R"(", "cell_m": 10, "centre": [15, 10]}}}]})";
  const auto rows = run_all(text);
  REQUIRE(rows[0].text(Column::status) == "ok");
  // The northern half holds the file's first row: (1 + 2 + 3) / 15.
  CHECK(*rows[0].number(Column::poa) == Approx(0.4));
  CHECK(*rows[0].number(Column::pos) >= 0.4 - 1e-12);
}

TEST_CASE("a georeferenced raster is placed through the scenario's origin", "[search][gdal]") {
  // A transverse Mercator grid centred on the origin: projected metres are
  // the local east and north to well under a metre here.
  const std::string dir = (std::filesystem::temp_directory_path() / "sarbench_test_geo").string();
  std::filesystem::create_directories(dir);
  std::string grid = "ncols 30\nnrows 20\nxllcorner -150\nyllcorner -100\ncellsize 10\n";
  for (int row = 0; row < 20; ++row) {  // the first line is the northern row
    for (int col = 0; col < 30; ++col) grid += (row == 10 && col == 15) ? "1 " : "0 ";
    grid += "\n";
  }
  std::ofstream(dir + "/prior.asc") << grid;
  std::ofstream(dir + "/prior.prj")
      << R"(PROJCS["local_tm",GEOGCS["GCS_WGS_1984",DATUM["D_WGS_1984",SPHEROID["WGS_1984",6378137.0,298.257223563]],)"
         R"(PRIMEM["Greenwich",0.0],UNIT["Degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],)"
         R"(PARAMETER["False_Easting",0.0],PARAMETER["False_Northing",0.0],PARAMETER["Central_Meridian",8.5456],)"
         R"(PARAMETER["Scale_Factor",1.0],PARAMETER["Latitude_Of_Origin",47.3977],UNIT["Meter",1.0]])";
  const RasterData r = read_raster_file(dir + "/prior.asc");
  REQUIRE(r.has_wgs84_corners);
  // The one nonzero cell: column 15, 10 rows below the top of 20, so its
  // centre is at (-150 + 15.5 x 10, -100 + 9.5 x 10) = (5, -5).
  const auto scenario = [&](const std::string& ring) {
    return R"({"format_version": 1, "name": "s", "origin": {"lat_deg": 47.3977, "lon_deg": 8.5456},
      "experiments": [{"name": "e", "kind": "coverage", "regions": [{"name": "r", "polygon": )" + ring + R"(}],
      "sweep_width_m": 5, "altitude_m": 25, "speed_m_s": 8, "patterns": ["parallel_line"],
      "target": {"prior": {"kind": "raster", "file": ")" + dir + R"(/prior.asc"}}}]})";
  };
  const auto rows = run_all(scenario("[[-1, -9], [11, -9], [11, -1], [-1, -1]]"));
  REQUIRE(rows[0].text(Column::status) == "ok");
  CHECK(*rows[0].number(Column::poa) == Approx(1.0));
  // Without the scenario's origin it is refused.
  const std::string no_origin = R"({"format_version": 1, "name": "s",
      "experiments": [{"name": "e", "kind": "coverage", "regions": [{"name": "r", "length_m": 30, "breadth_m": 20}],
      "sweep_width_m": 5, "altitude_m": 25, "speed_m_s": 8, "patterns": ["parallel_line"],
      "target": {"prior": {"kind": "raster", "file": ")" + dir + R"(/prior.asc"}}}]})";
  CHECK_THROWS_WITH(parse_scenario(no_origin, "x.json"), Catch::Contains("needs the scenario's \"origin\""));
}

TEST_CASE("battery sorties: POS, its times and the found targets' times follow the sorties' timeline", "[search][sorties]") {
  // A 600 x 600 m field from a corner: one sortie with a large battery,
  // several with a small one (home is the only base). Then a fleet of two.
  const std::string region = R"({"name": "field", "length_m": 600, "breadth_m": 600, "home": {"x_m": 0, "y_m": 0}})";
  const std::string target = R"({"prior": "uniform", "targets_per_trial": 300})";
  for (const std::string& fleet : {std::string(), std::string(R"(, "fleet": {"vehicles": 2})")}) {
    INFO("fleet: " << fleet);
    std::string text = coverage_scenario(region, target, R"(["parallel_line"])", fleet);
    text.insert(text.find("\"experiments\""), R"("vehicle": {"overrides": {"battery_wh": [1e6, 25]}}, )");
    const auto rows = run_all(text);
    REQUIRE(rows.size() == 2);
    for (const ResultRow& row : rows) {
      INFO(row.text(Column::error));
      REQUIRE(row.text(Column::status) == "ok");
    }
    const bool first_large = *rows[0].number(Column::sorties) < *rows[1].number(Column::sorties);
    const ResultRow& large = rows[first_large ? 0 : 1];
    const ResultRow& small = rows[first_large ? 1 : 0];
    const double vehicles = fleet.empty() ? 1.0 : 2.0;
    REQUIRE(*large.number(Column::sorties) == vehicles);
    const double sorties = *small.number(Column::sorties);
    REQUIRE(sorties >= 3 * vehicles);
    // The same cells searched: the same POS; every time later.
    CHECK(*small.number(Column::pos) == Approx(*large.number(Column::pos)).epsilon(1e-12));
    CHECK(*small.number(Column::found_pct) == *large.number(Column::found_pct));
    for (Column c : {Column::t_pos50_s, Column::t_pos90_s, Column::etd_s, Column::mean_time_to_find_s,
                     Column::median_time_to_find_s}) {
      INFO("column " << static_cast<int>(c));
      REQUIRE(large.number(c));
      REQUIRE(small.number(c));
      CHECK(*small.number(c) > *large.number(c));
    }
    // Half the POS comes well into the split: at least one swap later.
    CHECK(*small.number(Column::t_pos50_s) >= *large.number(Column::t_pos50_s) + 120.0);
  }
}

TEST_CASE("battery sorties: the single flight's figures when one battery suffices", "[search][sorties]") {
  // The thesis region: one sortie with the default battery and with a large
  // one; the POS figures are the single flight's. (The sampled targets'
  // figures are not compared: the override is part of the trial's seed.)
  const std::string target = R"({"prior": {"kind": "gaussian", "centre": [150, 50], "sigma_m": 60},
    "detection": {"kind": "footprint", "pd": 0.8}})";
  std::string text = coverage_scenario(kThesis, target, kAllFixed);
  const auto base = run_all(text);
  text.insert(text.find("\"experiments\""), R"("vehicle": {"overrides": {"battery_wh": 1e6}}, )");
  const auto large = run_all(text);
  REQUIRE(base.size() == large.size());
  for (std::size_t i = 0; i < base.size(); ++i) {
    INFO(base[i].text(Column::algorithm));
    REQUIRE(*base[i].number(Column::sorties) == 1);
    REQUIRE(*large[i].number(Column::sorties) == 1);
    for (Column c : {Column::pos, Column::t_pos50_s, Column::t_pos90_s, Column::etd_s})
      CHECK(base[i].number(c) == large[i].number(c));
  }
}

TEST_CASE("battery sorties: a pattern point beyond a round trip fails the trial with the split's problem",
          "[search][sorties]") {
  // A long thin field from one end: the battery reaches its near part (the
  // scenario is accepted) but not its far end and back.
  const std::string region = R"({"name": "strip", "length_m": 3000, "breadth_m": 200, "home": {"x_m": 0, "y_m": 0}})";
  for (const std::string& fleet : {std::string(), std::string(R"(, "fleet": {"vehicles": 2})")}) {
    INFO("fleet: " << fleet);
    std::string text = R"({"format_version": 1, "name": "s", "seed": 3,
      "vehicle": {"overrides": {"battery_wh": [12, 1e6]}},
      "experiments": [{"name": "e", "kind": "coverage", "regions": [)" + region + R"(], "sweep_width_m": 20,
      "altitude_m": 25, "speed_m_s": 10, "patterns": ["parallel_line"], "target": {"prior": "uniform"})" + fleet + "}]}";
    const auto rows = run_all(text);
    REQUIRE(rows.size() == 2);
    const bool small_first = rows[0].text(Column::status) == "error";
    const ResultRow& small = rows[small_first ? 0 : 1];
    const ResultRow& large = rows[small_first ? 1 : 0];
    INFO(small.text(Column::error));
    CHECK(large.text(Column::status) == "ok");
    REQUIRE(small.text(Column::status) == "error");
    // The split's problem (SortiePlan::problem), a fleet's naming its vehicle.
    const std::string expected = "battery too small: 12 Wh with a 15 % reserve cannot fly from (0, 0) to the pattern point (";
    if (fleet.empty()) {
      CHECK_THAT(small.text(Column::error), Catch::StartsWith(expected));
    } else {
      CHECK_THAT(small.text(Column::error), Catch::StartsWith("vehicle "));
      CHECK_THAT(small.text(Column::error), Catch::Contains(" of 2: " + expected));
    }
    CHECK_THAT(small.text(Column::error), Catch::EndsWith(") and return to a base"));
    CHECK_FALSE(small.number(Column::sorties));
    CHECK_FALSE(small.number(Column::energy_wh));
    CHECK_FALSE(small.number(Column::pos));
  }
}
