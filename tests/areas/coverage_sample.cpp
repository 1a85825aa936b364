// Writes a sample of the full-coverage property test's random areas with
// each full-coverage pattern's path and its coverage figures, as JSON, for
// tests/areas/shapely_figures_check.py to recompute with shapely (GEOS):
// the first 20 areas of test_full_coverage.cpp (the same draws) and 5
// random multi-part areas, each with the 5 full-coverage patterns; and a
// plane's flown parallel line in wind over the first 10 areas, whose turns
// loop outside the area (the footprints that do not meet the area are
// left out of the sweep: the check says none that do is).
//   sarbench_coverage_sample OUT.json
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/flight/fixed_wing_flight.hpp"
#include "core/random/rng.hpp"
#include "support/multipart_areas.hpp"
#include "support/nonstar_areas.hpp"

using namespace sarbench;
using namespace sarbench::test;
using nlohmann::json;

namespace {

json ring_json(const Ring& r) {
  json out = json::array();
  for (const Vec2& p : r) out.push_back({p.x, p.y});
  return out;
}

json case_json(const std::string& name, const SearchArea& area, const std::string& pattern, double sw,
               const Waypoints& w) {
  json parts = json::array();
  for (std::size_t k = 0; k < area.part_count(); ++k) {
    json holes = json::array();
    for (const Ring& h : area.part(k).holes()) holes.push_back(ring_json(h));
    parts.push_back({{"outer", ring_json(area.part(k).outer())}, {"holes", holes}});
  }
  json zones = json::array();
  for (const Ring& z : area.keep_out) zones.push_back(ring_json(z));
  json path = json::array();
  for (const Vec3& p : w) path.push_back({p.x, p.y});
  const CoverageFigures f = coverage_figures(area, w, sw);
  return {{"name", name},      {"pattern", pattern}, {"parts", parts},
          {"keep_out", zones}, {"sweep_width_m", sw}, {"path", path},
          {"area_m2", f.area_m2}, {"covered_area_m2", f.covered_area_m2}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: sarbench_coverage_sample OUT.json\n";
    return 2;
  }
  json cases = json::array();
  // The first 20 areas of test_full_coverage.cpp's cases.
  for_each_full_coverage_case(20261218, 20, [&](int n, const NonStarArea& a, double sw, const PatternEntry& e,
                                                std::optional<double> deg) {
    const Waypoints w = make_pattern(e, {})->plan(CoverageRequest{a.area, sw, 30, deg, std::nullopt});
    cases.push_back(case_json("case " + std::to_string(n) + " (" + a.describe() + ")", a.area, e.name, sw, w));
  });
  Rng multi(20261219);
  for (int n = 0; n < 5; ++n) {
    const MultiPartArea a = multipart_area(multi, n);
    const double sw = nonstar_sweep(multi, NonStarArea{{}, a.smallest_size, NonStarKind::walk});
    for (const PatternEntry& e : pattern_entries()) {
      if (!e.full_coverage || e.needs_prior) continue;
      const Waypoints w = make_pattern(e, {})->plan(CoverageRequest{a.area, sw, 30, std::nullopt, std::nullopt});
      cases.push_back(case_json("multi-part " + std::to_string(n) + " (" + a.description + ")", a.area, e.name, sw, w));
    }
  }
  const VehicleProfile plane = *find_profile("px4_plane_sitl");
  for_each_full_coverage_case(20261218, 10, [&](int n, const NonStarArea& a, double sw, const PatternEntry& e,
                                                std::optional<double> deg) {
    if (e.name != "parallel_line") return;
    const TrackedPlan p = make_pattern(e, {})->plan_tracks(CoverageRequest{a.area, sw, 30, deg, std::nullopt});
    const double angle = 0.7 * n;
    const Vec2 wind{6.0 * std::cos(angle), 6.0 * std::sin(angle)};
    const Waypoints w = fixed_wing_plan(xy(p.waypoints.front()), p.waypoints, p.search, plane, 15.0, true, wind).waypoints;
    cases.push_back(case_json("plane, case " + std::to_string(n) + " (" + a.describe() + ")", a.area, e.name, sw, w));
  });
  std::ofstream out(argv[1]);
  out << json{{"cases", cases}}.dump() << "\n";
  return out ? 0 : 1;
}
