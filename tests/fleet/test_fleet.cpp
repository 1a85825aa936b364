// Fleets (issue 13 item 3): the partition of an area among N vehicles and
// the fleet's merged figures, on every shipped area and on a convex one.
#include <catch2/catch.hpp>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/path/transit.hpp"
#include "core/fleet/area_partition.hpp"
#include "result_format/results_table.hpp"
#include "core/fleet/vehicle_flight.hpp"
#include "core/kinematics/mission_timing.hpp"
#include "core/search/detection.hpp"
#include "core/flight/timed_path.hpp"
#include "experiments/kinds/coverage_kind.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sweep/trial_space.hpp"

using namespace sarbench;
namespace bg = boost::geometry;

namespace {

using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint>;
using BgMulti = bg::model::multi_polygon<BgPolygon>;

BgMulti to_multi(const std::vector<Region>& parts) {
  BgMulti m;
  for (const Region& r : parts) {
    BgPolygon p;
    for (const Vec2& v : r.outer()) p.outer().emplace_back(v.x, v.y);
    for (const Ring& h : r.holes()) {
      p.inners().emplace_back();
      for (const Vec2& v : h) p.inners().back().emplace_back(v.x, v.y);
    }
    bg::correct(p);
    m.push_back(std::move(p));
  }
  return m;
}

double area_of(const BgMulti& m) { return bg::area(m); }

BgMulti united(const std::vector<SearchArea>& parts) {
  BgMulti all;
  for (const SearchArea& p : parts) {
    BgMulti next;
    bg::union_(all, to_multi(p.searchable), next);
    all = std::move(next);
  }
  return all;
}

struct ShippedArea {
  std::string name;  // scenario / region
  std::shared_ptr<const CoverageRegion> region;
  double sweep_width_m;
  double altitude_m;
  double speed_m_s;
  VehicleProfile profile;
};

// Every coverage region of every shipped scenario (first sweep width,
// altitude and speed it is flown with).
std::vector<ShippedArea> shipped_areas() {
  std::vector<ShippedArea> out;
  std::map<const CoverageRegion*, bool> seen;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SARBENCH_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".json" || entry.path().filename() == "schema.json") continue;
    const Scenario scenario = load_scenario(entry.path().string());
    const TrialSpace space(scenario);
    for (std::uint64_t i = 0; i < space.size(); ++i) {
      const Trial t = space.trial(i);
      const auto* r = dynamic_cast<const CoverageRecipe*>(t.recipe.get());
      if (r == nullptr || seen[r->region.get()]) continue;
      seen[r->region.get()] = true;
      out.push_back({entry.path().stem().string() + "/" + r->region->name, r->region, r->sweep_width_m, r->altitude_m,
                     r->speed_m_s, t.profile});
    }
  }
  return out;
}

// A parallel track over `part` from `home`, timed with the kinematic model.
VehicleFlight parallel_track(const SearchArea& part, Vec2 home, const ShippedArea& a,
                             std::optional<double> direction = std::nullopt) {
  CoverageRequest request{part, a.sweep_width_m, a.altitude_m, direction, std::nullopt};
  request.home = home;
  VehicleFlight f;
  f.flight = fly(home, generate_pattern("parallel_line", request), home, {a.speed_m_s, &a.profile, &part.keep_out});
  return f;
}

// How many vehicles an area takes while each strip stays a few sweep
// widths wide.
std::size_t fleet_size_for(const ShippedArea& a, std::size_t wanted) {
  const Box2 b = a.region->area.region.bounds();
  const double across = std::min(b.width(), b.height());
  return std::clamp<std::size_t>(static_cast<std::size_t>(across / (4.0 * a.sweep_width_m)), 1, wanted);
}

// A convex pentagon of about 4.6 km^2, home at its south-west corner.
ShippedArea convex_area() {
  ShippedArea a;
  auto region = std::make_shared<CoverageRegion>();
  region->name = "convex";
  region->area = SearchArea::plain(Region({{0, 0}, {2600, -150}, {3000, 1500}, {1500, 2300}, {-100, 1700}}));
  region->home = {0.0, 0.0};
  a.region = region;
  a.name = "convex";
  a.sweep_width_m = 40.0;
  a.altitude_m = 40.0;
  a.speed_m_s = 10.0;
  a.profile = *find_profile(kDefaultProfile);
  return a;
}

}  // namespace

TEST_CASE("strips: equal shares whose union is the area and which do not overlap", "[fleet]") {
  const auto areas = shipped_areas();
  REQUIRE(areas.size() >= 5);
  for (const ShippedArea& a : areas) {
    const SearchArea& area = a.region->area;
    const BgMulti whole = to_multi(area.searchable);
    for (std::size_t n : {2, 3, 4}) {
      for (double dir : {default_partition_direction(area), 30.0}) {
        INFO(a.name << " n=" << n << " direction " << dir);
        const Partition p = strips_partition(area, n, dir);
        REQUIRE(p.parts.size() == n);
        REQUIRE(p.cuts.size() == n - 1);
        CHECK(std::is_sorted(p.cuts.begin(), p.cuts.end()));
        const BgMulti all = united(p.parts);
        BgMulti missing, extra;
        bg::difference(whole, all, missing);
        bg::difference(all, whole, extra);
        CHECK(area_of(missing) + area_of(extra) <= 1e-6 * area.searchable_area_m2);
        for (std::size_t i = 0; i < n; ++i) {
          CHECK(std::abs(p.parts[i].searchable_area_m2 - area.searchable_area_m2 / n) <= 1e-6 * area.searchable_area_m2);
          CHECK(p.parts[i].keep_out.size() == area.keep_out.size());
          for (std::size_t j = i + 1; j < n; ++j) {
            BgMulti both;
            bg::intersection(to_multi(p.parts[i].searchable), to_multi(p.parts[j].searchable), both);
            CHECK(area_of(both) <= 1e-6 * area.searchable_area_m2);
          }
        }
      }
    }
  }
}

TEST_CASE("across-area profile: exact area below a cut, holes subtracted", "[fleet]") {
  // A 100 x 50 rectangle with a 20 x 10 hole from y = 20 to 30.
  const Region r({{0, 0}, {100, 0}, {100, 50}, {0, 50}}, {{{40, 20}, {60, 20}, {60, 30}, {40, 30}}});
  const AcrossAreaProfile prof({r}, 0.0);
  CHECK(prof.total() == Approx(4800.0));
  CHECK(prof.area_below(10.0) == Approx(1000.0));
  CHECK(prof.area_below(25.0) == Approx(2500.0 - 100.0));
  CHECK(prof.area_below(60.0) == Approx(4800.0));
  CHECK(prof.cut_for_area(2400.0) == Approx(20.0 + 400.0 / 80.0).epsilon(1e-9));
  // Legs along y: cuts run north-south, the across axis points west.
  const AcrossAreaProfile north({r}, 90.0);
  CHECK(north.total() == Approx(4800.0));
  CHECK(north.area_below(-50.0) == Approx(2400.0));
}

TEST_CASE("balanced: makespan never above the strips one on every shipped area", "[fleet]") {
  for (const ShippedArea& a : shipped_areas()) {
    const SearchArea& area = a.region->area;
    const std::size_t n = fleet_size_for(a, 4);
    if (n < 2) continue;
    INFO(a.name << " n=" << n);
    const Vec2 home = a.region->home;
    const double dir = default_partition_direction(area);
    const PartTimer timer = [&](std::size_t, const SearchArea& part) {
      return parallel_track(part, home, a).flight.timing.flight_time_s;
    };
    const Partition strips = strips_partition(area, n, dir);
    double strips_makespan = 0.0;
    for (const SearchArea& part : strips.parts) strips_makespan = std::max(strips_makespan, timer(0, part));
    const Partition balanced = balanced_partition(area, n, dir, timer);
    CHECK(balanced.makespan_s() <= strips_makespan);
    CHECK(balanced.timer_calls >= n);
    // The balanced parts still tile the area.
    BgMulti missing;
    bg::difference(to_multi(area.searchable), united(balanced.parts), missing);
    CHECK(area_of(missing) <= 1e-6 * area.searchable_area_m2);
  }
}

TEST_CASE("balanced: candidates the pattern cannot fly are skipped, the strips start must fly", "[fleet]") {
  const SearchArea area = SearchArea::plain(Region::rectangle({1000.0, 600.0}));
  int calls = 0;
  // Only parts of exactly a third of the area fly; slower the farther north.
  const PartTimer picky = [&](std::size_t, const SearchArea& part) {
    ++calls;
    if (std::abs(part.searchable_area_m2 - 200000.0) > 1.0) throw std::invalid_argument("cannot fly this part");
    return 1000.0 + part.region.centroid().y;
  };
  const Partition p = balanced_partition(area, 3, 0.0, picky);
  REQUIRE(p.times_s.size() == 3);
  CHECK(p.makespan_s() == Approx(1000.0 + 500.0));
  CHECK(calls > 3);  // it did try other shares
  for (double share : p.shares_m2) CHECK(share == Approx(200000.0));
  const PartTimer never = [](std::size_t, const SearchArea&) -> double { throw std::invalid_argument("no"); };
  CHECK_THROWS_AS(balanced_partition(area, 3, 0.0, never), std::invalid_argument);
}

TEST_CASE("fleet on a convex area: makespan within 1.3 x single time / N, merged coverage, overlap", "[fleet]") {
  const ShippedArea a = convex_area();
  const SearchArea& area = a.region->area;
  const Vec2 home = a.region->home;
  const double single = parallel_track(area, home, a).flight.timing.flight_time_s;
  const double dir = default_partition_direction(area);
  for (std::size_t n : {2, 3, 4}) {
    for (PartitionMethod m : {PartitionMethod::strips, PartitionMethod::balanced}) {
      INFO("n=" << n << (m == PartitionMethod::strips ? " strips" : " balanced"));
      const PartTimer timer = [&](std::size_t, const SearchArea& part) {
        return parallel_track(part, home, a).flight.timing.flight_time_s;
      };
      const Partition p = m == PartitionMethod::strips ? strips_partition(area, n, dir)
                                                       : balanced_partition(area, n, dir, timer);
      std::vector<VehicleFlight> flights;
      std::vector<Waypoints> paths;
      for (const SearchArea& part : p.parts) {
        flights.push_back(parallel_track(part, home, a));
        paths.push_back(flights.back().path());
      }
      std::vector<MissionTiming> timings;
      for (const VehicleFlight& f : flights) timings.push_back(f.flight.timing);
      const FleetTimes times = fleet_times(timings);
      CHECK(times.makespan_s <= 1.3 * single / static_cast<double>(n));
      CHECK(times.sum_flight_time_s >= times.makespan_s);
      const CoverageFigures merged = coverage_figures(area, paths, a.sweep_width_m);
      CHECK(merged.coverage_ratio >= 0.995);
      // Neighbours' footprints overlap at most one sweep width along their
      // common cut (they meet there, they do not cover each other's part).
      const Box2 b = area.region.bounds();
      const double cut_length = std::hypot(b.width(), b.height());
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          const double ci = coverage_figures(area, paths[i], a.sweep_width_m).covered_area_m2;
          const double cj = coverage_figures(area, paths[j], a.sweep_width_m).covered_area_m2;
          const double cij = coverage_figures(area, std::vector<Waypoints>{paths[i], paths[j]}, a.sweep_width_m).covered_area_m2;
          CHECK(ci + cj - cij <= a.sweep_width_m * cut_length);
        }
      WARN("convex n=" << n << ": makespan " << times.makespan_s << " s, single / n " << single / n << " s, ratio "
                       << times.makespan_s / (single / n) << ", merged coverage " << merged.coverage_ratio);
    }
  }
}

TEST_CASE("merged coverage of every shipped area split in strips", "[fleet]") {
  for (const ShippedArea& a : shipped_areas()) {
    const std::size_t n = fleet_size_for(a, 3);
    if (n < 2) continue;
    INFO(a.name << " n=" << n);
    const SearchArea& area = a.region->area;
    const double single = coverage_figures(area, parallel_track(area, a.region->home, a).path(), a.sweep_width_m).coverage_ratio;
    const Partition p = strips_partition(area, n, default_partition_direction(area));
    std::vector<Waypoints> paths;
    for (const SearchArea& part : p.parts) paths.push_back(parallel_track(part, a.region->home, a).path());
    const double merged = coverage_figures(area, paths, a.sweep_width_m).coverage_ratio;
    CHECK(merged >= std::min(0.995, single));
  }
}

TEST_CASE("merged detections: passes of all vehicles in time order on one clock", "[fleet]") {
  // A uniform prior on a 200 x 100 field, 1 m cells.
  ProbabilityGrid grid;
  grid.origin = {0.0, 0.0};
  grid.cell_m = 1.0;
  grid.cols = 200;
  grid.rows = 100;
  grid.mass.assign(grid.cols * grid.rows, 1.0 / (200.0 * 100.0));
  const VehicleProfile profile = *find_profile(kDefaultProfile);
  const SearchArea area = SearchArea::plain(Region::rectangle({200.0, 100.0}));
  const Waypoints whole = generate_pattern("parallel_line", area.region, 10.0, 25.0);
  const TimedPath one = time_search_path({0, 0}, whole, 10.0, profile);
  DetectionModel model;
  model.width_m = 10.0;
  SECTION("one path gives the single-path figures") {
    const SearchFigures a = evaluate_search(grid, one, model, 1.0);
    const SearchFigures b = evaluate_search(grid, std::vector<const TimedPath*>{&one}, model, 1.0);
    CHECK(a.pos == b.pos);
    CHECK(a.t_pos50_s == b.t_pos50_s);
    CHECK(a.etd_s == b.etd_s);
  }
  SECTION("two vehicles over two halves find as much, sooner") {
    const Partition p = strips_partition(area, 2, 0.0);
    std::vector<TimedPath> timed;
    for (const SearchArea& part : p.parts) {
      CoverageRequest request{part, 10.0, 25.0, std::nullopt, std::nullopt};
      request.home = Vec2{0, 0};
      timed.push_back(time_search_path({0, 0}, generate_pattern("parallel_line", request), 10.0, profile));
    }
    const SearchFigures single = evaluate_search(grid, one, model, 1.0);
    const SearchFigures fleet = evaluate_search(grid, {&timed[0], &timed[1]}, model, 1.0);
    CHECK(fleet.pos == Approx(single.pos).margin(1e-3));
    REQUIRE(fleet.t_pos50_s);
    REQUIRE(single.t_pos50_s);
    CHECK(*fleet.t_pos50_s < 0.75 * *single.t_pos50_s);
  }
  SECTION("sampled targets: one path as the single-path search, two paths in time order") {
    std::vector<Vec2> targets;
    for (int i = 0; i < 50; ++i) targets.push_back({4.0 * i + 2.0, 1.5 * i + 10.0});
    Rng a(7), b(7);
    const TargetFigures single = find_targets(targets, one, model, a);
    const TargetFigures wrapped = find_targets(targets, std::vector<const TimedPath*>{&one}, model, b);
    CHECK(single.times_s == wrapped.times_s);
    // The same path flown twice at once: every target found at the same time.
    Rng c(7);
    const TargetFigures twice = find_targets(targets, {&one, &one}, model, c);
    CHECK(twice.times_s == single.times_s);
    // pd = 0.5: a target needing its second pass gets it from the other vehicle at once.
    model.pd = 0.5;
    Rng d(7), e(7);
    const TargetFigures one_pd = find_targets(targets, one, model, d);
    const TargetFigures two_pd = find_targets(targets, {&one, &one}, model, e);
    // Each target one vehicle finds, two find no later (its n-th pass comes
    // no later), so the k-th earliest detection is no later either; and
    // some need the second vehicle's pass.
    REQUIRE(two_pd.found >= one_pd.found);
    for (std::size_t k = 0; k < one_pd.found; ++k) CHECK(two_pd.times_s[k] <= one_pd.times_s[k]);
    CHECK(two_pd.found > one_pd.found);
  }
  SECTION("pd < 1: two vehicles on the same path detect with 1 - (1 - pd)^2") {
    model.pd = 0.5;
    const SearchFigures single = evaluate_search(grid, one, model, 1.0);
    const SearchFigures twice = evaluate_search(grid, {&one, &one}, model, 1.0);
    // Cell by cell the fleet detects 1 - (1 - p)^2 of what one vehicle's p
    // does (its passes come twice); summed, at most 1 - (1 - single)^2
    // (concavity), and at least 0.75 where one pass each covers the field.
    CHECK(twice.pos > single.pos);
    CHECK(twice.pos <= 1.0 - (1.0 - single.pos) * (1.0 - single.pos) + 1e-9);
    CHECK(twice.pos >= 0.74);
  }
}

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int run_cli(const std::string& args) {
  const std::string cmd = std::string(SARBENCH_BINARY) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("fleet through the CLI: one path file, plot colour and mission file per vehicle", "[fleet][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sarbench_fleet_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path scenario = dir / "fleet.json";
  std::ofstream(scenario) << R"({ "format_version": 1, "name": "fleet", "seed": 1, "experiments": [
    {"name": "f", "kind": "coverage", "regions": [{"name": "r", "length_m": 1200, "breadth_m": 800}],
     "sweep_width_m": 20, "altitude_m": 30, "speed_m_s": 10,
     "fleet": {"vehicles": [1, 3], "partition": "balanced"}, "patterns": ["parallel_line"],
     "target": {"prior": "uniform", "targets_per_trial": 400}}]})";
  const fs::path out = dir / "results";
  REQUIRE(run_cli("run " + scenario.string() + " --save-paths -q --out " + out.string()) == 0);
  // Trial 0: one vehicle, the single-file layout; trial 1: three vehicles.
  CHECK(fs::exists(out / "paths" / "0.csv"));
  CHECK_FALSE(fs::exists(out / "paths" / "0-v1.csv"));
  CHECK_FALSE(fs::exists(out / "paths" / "1.csv"));
  for (int k = 1; k <= 3; ++k) CHECK(fs::exists(out / "paths" / ("1-v" + std::to_string(k) + ".csv")));
  CHECK_FALSE(fs::exists(out / "paths" / "1-v4.csv"));
  const std::string csv = slurp(out / "results.csv");
  CHECK(csv.find("vehicles=3;partition=balanced") != std::string::npos);
  // The rows' figures: one vehicle's fleet times are its flight time; three
  // vehicles finish sooner, cover the area and find the prior's mass sooner.
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    rows.emplace_back();
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) rows.back().push_back(cell);
  }
  REQUIRE(rows.size() == 3);
  auto value = [&](std::size_t row, const std::string& column) {
    const auto it = std::find(rows[0].begin(), rows[0].end(), column);
    REQUIRE(it != rows[0].end());
    return std::stod(rows[row].at(static_cast<std::size_t>(it - rows[0].begin())));
  };
  CHECK(value(1, "vehicles") == 1);
  CHECK(value(1, "makespan_s") == value(1, "flight_time_s"));
  CHECK(value(1, "sum_flight_time_s") == value(1, "flight_time_s"));
  CHECK(value(2, "vehicles") == 3);
  CHECK(value(2, "makespan_s") < 0.5 * value(1, "makespan_s"));
  CHECK(value(2, "sum_flight_time_s") > value(2, "makespan_s"));
  CHECK(value(2, "coverage_ratio") >= 0.995);
  CHECK(value(2, "pos") == Approx(value(1, "pos")).margin(0.01));
  CHECK(value(2, "t_pos50_s") < 0.5 * value(1, "t_pos50_s"));
  // The same 400 targets (same draws), found by the fleet as by one vehicle, sooner.
  CHECK(value(1, "found_pct") >= 99.0);
  CHECK(value(2, "found_pct") == Approx(value(1, "found_pct")).margin(1.0));
  CHECK(value(2, "mean_time_to_find_s") < 0.5 * value(1, "mean_time_to_find_s"));

  REQUIRE(run_cli("plot coverage " + out.string() + " --trial 1 --out " + (dir / "fleet.svg").string()) == 0);
  const std::string svg = slurp(dir / "fleet.svg");
  for (const char* colour : {"#0072B2", "#CC6677", "#117733"}) CHECK(svg.find(colour) != std::string::npos);
  CHECK(svg.find("vehicle 3 (") != std::string::npos);
  CHECK(svg.find("vehicle 4 (") == std::string::npos);

  REQUIRE(run_cli("export mission " + out.string() + " --trial 1 --format plan --out " + (dir / "m.plan").string()) == 0);
  CHECK_FALSE(fs::exists(dir / "m.plan"));
  // One file per vehicle, or per sortie of a vehicle the battery splits:
  // as many missions as the trial's sorties.
  auto missions = [&](const std::string& prefix, const std::string& ext) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir))
      n += e.path().filename().string().rfind(prefix, 0) == 0 && e.path().extension() == ext;
    return n;
  };
  for (int k = 1; k <= 3; ++k) {
    const std::string v = "m-v" + std::to_string(k);
    CHECK(fs::exists(dir / (v + ".plan")) != fs::exists(dir / (v + "-s1.plan")));
  }
  CHECK(missions("m-v", ".plan") == static_cast<std::size_t>(value(2, "sorties")));  // row 2: trial 1
  REQUIRE(run_cli("export mission " + out.string() + " --trial 0 --format wpl --out " + (dir / "one.waypoints").string()) == 0);
  CHECK(fs::exists(dir / "one.waypoints") == (value(1, "sorties") == 1));
  CHECK(missions("one", ".waypoints") == static_cast<std::size_t>(value(1, "sorties")));
  fs::remove_all(dir);
}

TEST_CASE("vehicle bases: ordered across the sweep direction like the parts, shared out in order", "[fleet]") {
  const std::vector<Vec2> bases = {{0, 10}, {5, -10}, {-3, 0}};
  // Legs along x: parts go south to north, so do the bases.
  const std::vector<Vec2> two = vehicle_bases(bases, 2, 0.0, {99, 99});
  REQUIRE(two.size() == 2);
  CHECK(two[0] == Vec2{5, -10});
  CHECK(two[1] == Vec2{-3, 0});
  const std::vector<Vec2> six = vehicle_bases(bases, 6, 0.0, {99, 99});
  CHECK(six == std::vector<Vec2>{{5, -10}, {5, -10}, {-3, 0}, {-3, 0}, {0, 10}, {0, 10}});
  // Legs along y (90 degrees): across is -x, so east comes first.
  CHECK(vehicle_bases(bases, 3, 90.0, {99, 99}) == std::vector<Vec2>{{5, -10}, {0, 10}, {-3, 0}});
  CHECK(vehicle_bases({}, 3, 0.0, {7, 8}) == std::vector<Vec2>(3, Vec2{7, 8}));
}

TEST_CASE("fleet with bases: each vehicle takes off at the base beside its part", "[fleet][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sarbench_fleet_bases_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto scenario = [&](const std::string& name, const std::string& bases) {
    const fs::path p = dir / (name + ".json");
    std::ofstream(p) << R"({ "format_version": 1, "name": "fb", "seed": 1,
      "vehicle": {"overrides": {"battery_wh": 100000}}, "experiments": [
      {"name": "f", "kind": "coverage", "regions": [{"name": "r", "length_m": 800, "breadth_m": 800,
       "home": {"x_m": 0, "y_m": 0}}], "sweep_width_m": 20, "altitude_m": 30, "speed_m_s": 10,
       "fleet": {"vehicles": 2, "partition": "strips"}, "patterns": ["parallel_line"])"
                     << bases << "}]}";
    return p;
  };
  const fs::path with = scenario("with", R"(, "bases": [{"x_m": 400, "y_m": 790}, {"x_m": 400, "y_m": 10}])");
  const fs::path without = scenario("without", "");
  REQUIRE(run_cli("run " + with.string() + " --save-paths -q --out " + (dir / "a").string()) == 0);
  REQUIRE(run_cli("run " + without.string() + " --save-paths -q --out " + (dir / "b").string()) == 0);
  auto column = [&](const fs::path& csv, const std::string& name) {
    const ResultsTable t = read_results_csv(csv.string());  // quoted cells hold commas
    REQUIRE(t.rows.size() == 1);
    return std::stod(t.rows[0][t.column(name)]);
  };
  // From bases beside their parts the northern vehicle no longer crosses the
  // area from the home corner and back.
  const double makespan_with = column(dir / "a" / "results.csv", "makespan_s");
  const double makespan_without = column(dir / "b" / "results.csv", "makespan_s");
  INFO("with bases " << makespan_with << " s, from home " << makespan_without << " s");
  CHECK(makespan_with < makespan_without - 30.0);
  // The exported missions start at those bases: the southern vehicle's plan
  // at (400, 10), the northern one's at (400, 790), 780 m apart.
  REQUIRE(run_cli("export mission " + (dir / "a").string() + " --trial 0 --format wpl --out " +
                  (dir / "m.waypoints").string()) == 0);
  auto home_row = [&](const fs::path& f) {
    std::istringstream lines(slurp(f));
    std::string line;
    std::getline(lines, line);  // header
    std::getline(lines, line);  // row 0: home
    std::vector<std::string> cells;
    std::istringstream cs(line);
    for (std::string c; std::getline(cs, c, '\t');) cells.push_back(c);
    REQUIRE(cells.size() == 12);
    return std::pair<double, double>{std::stod(cells[8]), std::stod(cells[9])};
  };
  const auto h1 = home_row(dir / "m-v1.waypoints"), h2 = home_row(dir / "m-v2.waypoints");
  CHECK(h2.first > h1.first);  // the northern base is the second vehicle's
  // 780 m of latitude at PX4 SITL's default home: about 0.00701 degrees.
  CHECK(h2.first - h1.first == Approx(780.0 / 111200.0).epsilon(0.01));
  CHECK(h2.second == Approx(h1.second).margin(1e-9));
  // The figure draws both bases (neither is home) and names them in the
  // legend; from home alone there is no such entry.
  REQUIRE(run_cli("plot coverage " + (dir / "a").string() + " --trial 0 --out " + (dir / "a.svg").string()) == 0);
  REQUIRE(run_cli("plot coverage " + (dir / "b").string() + " --trial 0 --out " + (dir / "b.svg").string()) == 0);
  const std::string with_svg = slurp(dir / "a.svg"), without_svg = slurp(dir / "b.svg");
  CHECK(with_svg.find("other bases (2)") != std::string::npos);
  auto count = [](const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
  };
  // The two base squares and the legend's swatch, drawn as they are.
  CHECK(count(with_svg, "fill=\"#E69F00\" stroke=\"#000000\"") == 3);
  CHECK(without_svg.find("other base") == std::string::npos);
  CHECK(count(without_svg, "#E69F00") == 0);
  fs::remove_all(dir);
}
