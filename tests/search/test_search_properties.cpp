// Search figures over random inputs: non-star areas with holes and no-fly
// zones, uniform, gaussian, ISRID and raster priors (cropped or not), every
// registered pattern, single vehicles and fleets, budgets or none. The
// figures mean one thing everywhere: pos counts the searchable area only
// (pos <= poa), detections outside it go to pos_outside (>= 0).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/coverage/pattern_registry.hpp"
#include "experiments/runner/run_trial.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/sweep/trial_space.hpp"
#include "support/nonstar_areas.hpp"

using namespace sarbench;

namespace {

std::string ring_json(const Ring& r) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (std::size_t i = 0; i < r.size(); ++i) s << (i ? ", " : "") << "[" << r[i].x << ", " << r[i].y << "]";
  return s.str() + "]";
}

// A random smooth raster over the area's bounding box widened by a third
// (mass outside the area), as a .npy file.
std::string raster_file(Rng& rng, const Box2& b, double cell, int n, Vec2& centre) {
  const double pad = 0.33 * std::max(b.width(), b.height());
  const std::size_t cols = static_cast<std::size_t>(std::ceil((b.width() + 2 * pad) / cell));
  const std::size_t rows = static_cast<std::size_t>(std::ceil((b.height() + 2 * pad) / cell));
  centre = {0.5 * (b.min.x + b.max.x), 0.5 * (b.min.y + b.max.y)};
  const Vec2 o{centre.x - 0.5 * cell * static_cast<double>(cols), centre.y - 0.5 * cell * static_cast<double>(rows)};
  std::vector<Vec2> bumps;
  for (int k = 0; k < 3; ++k) bumps.push_back({rng.uniform(o.x, o.x + cell * cols), rng.uniform(o.y, o.y + cell * rows)});
  const double s = 0.2 * std::max(b.width(), b.height());
  std::string data;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const Vec2 p{o.x + (c + 0.5) * cell, o.y + (r + 0.5) * cell};
      double v = 0.05;
      for (const Vec2& q : bumps) v += std::exp(-dot(p - q, p - q) / (2 * s * s));
      data.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
  std::string h = "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                  std::to_string(cols) + "), }";
  while ((10 + h.size() + 1) % 64 != 0) h += ' ';
  h += '\n';
  std::string bytes = "\x93NUMPY";
  bytes += '\x01';
  bytes += '\0';
  bytes += static_cast<char>(h.size() & 0xff);
  bytes += static_cast<char>(h.size() >> 8);
  const auto path = std::filesystem::temp_directory_path() / ("sarbench_prop_raster_" + std::to_string(n) + ".npy");
  std::ofstream(path, std::ios::binary) << bytes << h << data;
  return path.string();
}

}  // namespace

TEST_CASE("property: pos <= poa and pos_outside >= 0 over random areas, priors, patterns and fleets",
          "[search][property]") {
  Rng rng(20261224);
  std::string patterns = "[";
  // Every pattern; the orienteering search at a tenth of its default
  // iterations (the property is the figures', not the planner's quality).
  for (const PatternEntry& e : pattern_entries())
    patterns += (patterns.size() > 1 ? ", " : "") +
                (e.name == "orienteering" ? std::string(R"({"name": "orienteering", "params": {"iterations": 60}})")
                                          : "\"" + e.name + "\"");
  patterns += "]";
  std::size_t ok = 0, rows_seen = 0, outside = 0;
  for (int n = 0; n < 12; ++n) {
    const test::NonStarArea a = test::nonstar_area(rng, n);
    const SearchArea& area = a.area;
    const Box2 b = area.bounds();
    const double sw = a.size * rng.uniform(1.0 / 30.0, 1.0 / 10.0);
    std::string holes = "[";
    for (const Ring& h : area.region.holes()) holes += (holes.size() > 1 ? ", " : "") + ring_json(h);
    holes += "]";
    std::string zones = "[";
    for (const Ring& z : area.keep_out) zones += (zones.size() > 1 ? ", " : "") + ring_json(z);
    zones += "]";
    // Home inside (the default datum: out of the no-fly zones), or outside
    // the area beyond a corner.
    std::ostringstream home;
    home.precision(17);
    const Vec2 in = default_datum(area);
    if (n % 3 == 2) home << R"({"x_m": )" << b.min.x - 0.2 * a.size << R"(, "y_m": )" << b.min.y - 0.1 * a.size << "}";
    else home << R"({"x_m": )" << in.x << R"(, "y_m": )" << in.y << "}";
    const Vec2 mid{0.5 * (b.min.x + b.max.x), 0.5 * (b.min.y + b.max.y)};
    std::ostringstream prior;
    prior.precision(17);
    const double grid = a.size / 60.0;
    switch (n % 4) {
      case 0: prior << R"({"kind": "uniform", "grid_m": )" << grid << "}"; break;
      case 1:
        prior << R"({"kind": "gaussian", "centre": [)" << b.min.x + rng.uniform(0.0, 1.0) * b.width() << ", "
              << b.min.y + rng.uniform(0.0, 1.0) * b.height() << R"(], "sigma_m": )" << a.size * rng.uniform(0.1, 0.5)
              << R"(, "grid_m": )" << grid << "}";
        break;
      case 2:
        prior << R"({"kind": "isrid", "ipp": [)" << mid.x << ", " << mid.y
              << R"(], "terrain": "flat", "climate": "temperate", "grid_m": )" << grid << "}";
        break;
      default: {
        Vec2 c;
        const std::string file = raster_file(rng, b, a.size / 40.0, n, c);
        prior << R"({"kind": "raster", "file": ")" << file << R"(", "cell_m": )" << a.size / 40.0 << R"(, "centre": [)"
              << c.x << ", " << c.y << R"(], "row0": "south")";
        if (rng.below(2)) prior << R"(, "crop_radius_m": )" << a.size * rng.uniform(0.2, 0.6);
        prior << "}";
      }
    }
    std::ostringstream budget;
    const double length = a.size * rng.uniform(3.0, 10.0);
    budget << R"("budget": {"path_length_m": )" << length << (rng.below(2) ? R"(, "per": "vehicle"})" : "}");
    const auto scenario_text = [&](const std::string& budget) { return
        R"({"format_version": 1, "name": "p", "seed": )" + std::to_string(n) +
        R"(, "experiments": [{"name": "e", "kind": "coverage", "regions": [{"name": "r", "polygon": )" +
        ring_json(area.region.outer()) + R"(, "holes": )" + holes + R"(, "no_fly": )" + zones + R"(, "home": )" +
        home.str() + "}], \"sweep_width_m\": " + std::to_string(sw) +
        R"(, "altitude_m": 30, "speed_m_s": 8, "patterns": )" + patterns +
        R"(, "fleet": {"vehicles": [1, 3], "partition": ["strips", "balanced"]}, "target": {"prior": )" + prior.str() +
        R"(, "detection": {"kind": "footprint", "pd": 0.9}}, )" + budget + "}]}"; };
    std::string text = scenario_text(budget.str());
    INFO("case " << n << " (" << a.describe() << "): " << text);
    const std::string file = SARBENCH_SOURCE_DIR "/scenarios/test_search_properties.json";
    Scenario s;
    try {
      s = parse_scenario(text, file);
    } catch (const std::exception& e) {
      // A fleet budget too small for a far part (bad input): each vehicle's.
      REQUIRE_THAT(e.what(), Catch::Contains("less than its way to its part and back"));
      s = parse_scenario(scenario_text(R"("budget": {"path_length_m": )" + std::to_string(length) + R"(, "per": "vehicle"})"), file);
    }
    const TrialSpace space(s);
    for (std::uint64_t i = 0; i < space.size(); ++i) {
      const ResultRow row = run_trial(space.trial(i), RunFlags{});
      ++rows_seen;
      if (row.text(Column::status) != "ok") continue;
      ++ok;
      INFO(row.text(Column::algorithm) << " " << row.text(Column::params));
      const double pos = *row.number(Column::pos), poa = *row.number(Column::poa);
      const double out = *row.number(Column::pos_outside);
      CHECK(pos <= poa + 1e-12);
      CHECK(out >= 0.0);
      if (out > 0.0) ++outside;
    }
  }
  // The cases run (most trials fly) and reach outside the area (the
  // separation is exercised).
  CHECK(ok >= rows_seen * 3 / 4);
  CHECK(outside > 0);
}
