#include "core/world/generator_registry.hpp"

#include "core/params/named_entries.hpp"
#include <stdexcept>

#include "core/params/registration.hpp"
#include "core/world/world_generators.hpp"

namespace sarbench {

namespace {

WorldSpec generate_forest(const ParamValues& v, const GeneratorContext& c, std::uint64_t seed) {
  ForestParams p;
  p.bounds_min = c.bounds_min;
  p.bounds_max = c.bounds_max;
  p.count = static_cast<int>(v.at("count"));
  p.radius_min = v.at("radius_min_m");
  p.radius_max = v.at("radius_max_m");
  p.height_min = v.at("height_min_m");
  p.height_max = v.at("height_max_m");
  p.start = c.start;
  p.goal = c.goal;
  p.clearance_margin = v.at("clearance_m") + c.uav_radius;
  p.allow_overlap = v.at("allow_overlap") != 0.0;
  p.min_gap = v.at("min_gap_m");
  return make_forest(p, seed);
}

WorldSpec generate_urban(const ParamValues& v, const GeneratorContext& c, std::uint64_t seed) {
  UrbanParams p;
  p.bounds_min = c.bounds_min;
  p.bounds_max = c.bounds_max;
  p.rows = static_cast<int>(v.at("rows"));
  p.cols = static_cast<int>(v.at("cols"));
  p.footprint_x = v.at("footprint_x_m");
  p.footprint_y = v.at("footprint_y_m");
  p.street_width = v.at("street_width_m");
  p.height_min = v.at("height_min_m");
  p.height_max = v.at("height_max_m");
  p.yaw_max_deg = v.at("yaw_max_deg");
  p.start = c.start;
  p.goal = c.goal;
  p.clearance_margin = v.at("clearance_m") + c.uav_radius;
  return make_urban(p, seed);
}

constexpr double kBig = 1e9;

std::deque<GeneratorEntry>& registry() {
  static std::deque<GeneratorEntry> entries = {
      {"forest",
       "vertical cylinders (trunks) standing on the floor of the bounds",
       {{"count", 100, 1, 1e6, "number of trunks", true},
        {"radius_min_m", 1, 0, kBig, "smallest trunk radius"},
        {"radius_max_m", 3, 0, kBig, "largest trunk radius"},
        {"height_min_m", 10, 0, kBig, "lowest trunk"},
        {"height_max_m", 30, 0, kBig, "tallest trunk"},
        {"clearance_m", 3, 0, kBig, "xy gap kept between trunks and start / goal, beyond the UAV radius"},
        {"allow_overlap", 1, 0, 1, "whether trunks may overlap", true, true},
        {"min_gap_m", 0, 0, kBig, "gap between trunk surfaces when overlap is not allowed"}},
       generate_forest},
      {"urban",
       "a rows x cols grid of city blocks (boxes) separated by streets",
       {{"rows", 5, 1, 1e4, "blocks north-south", true},
        {"cols", 5, 1, 1e4, "blocks east-west", true},
        {"footprint_x_m", 12, 0, kBig, "block extent along x"},
        {"footprint_y_m", 12, 0, kBig, "block extent along y"},
        {"street_width_m", 6, 0, kBig, "street between blocks"},
        {"height_min_m", 10, 0, kBig, "lowest block"},
        {"height_max_m", 40, 0, kBig, "tallest block"},
        {"yaw_max_deg", 0, 0, 180, "blocks are yawed uniformly in [-yaw_max_deg, yaw_max_deg]"},
        {"clearance_m", 2, 0, kBig, "xy gap kept between blocks and start / goal, beyond the UAV radius"}},
       generate_urban},
  };
  return entries;
}

}  // namespace

const std::deque<GeneratorEntry>& generator_entries() { return registry(); }

const GeneratorEntry* find_generator(const std::string& name) { return find_named(generator_entries(), name); }

std::vector<std::string> generator_names() { return names_of(generator_entries()); }

void register_generator(GeneratorEntry entry) {
  const bool has_factory = entry.generate != nullptr;
  append_registration(registry(), std::move(entry), "generator", has_factory);
}

}  // namespace sarbench
