#include "core/world/world_generators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/random/rng.hpp"
#include "core/world/generator_registry.hpp"

namespace sarbench {

namespace {

void require(bool ok, const char* message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

WorldSpec make_forest(const ForestParams& p, std::uint64_t seed) {
  require(p.count >= 0, "forest: count must be non-negative");
  require(p.radius_min > 0.0 && p.radius_min <= p.radius_max, "forest: need 0 < radius_min <= radius_max");
  require(p.height_min > 0.0 && p.height_min <= p.height_max, "forest: need 0 < height_min <= height_max");
  require(p.clearance_margin >= 0.0 && p.min_gap >= 0.0, "forest: margins must be non-negative");
  require(p.attempts_per_cylinder > 0, "forest: attempts_per_cylinder must be positive");
  require(p.bounds_max.x - p.bounds_min.x >= 2.0 * p.radius_max && p.bounds_max.y - p.bounds_min.y >= 2.0 * p.radius_max,
          "forest: bounds too small for radius_max");

  WorldSpec world{p.bounds_min, p.bounds_max, {}};
  Rng rng(seed);
  const long long max_attempts = static_cast<long long>(p.attempts_per_cylinder) * p.count;
  long long attempts = 0;
  while (static_cast<int>(world.obstacles.size()) < p.count && attempts < max_attempts) {
    ++attempts;
    // Every attempt draws the same four numbers, so the stream stays aligned.
    const double r = rng.uniform(p.radius_min, p.radius_max);
    const double h = rng.uniform(p.height_min, p.height_max);
    const double x = rng.uniform(p.bounds_min.x + r, p.bounds_max.x - r);
    const double y = rng.uniform(p.bounds_min.y + r, p.bounds_max.y - r);
    const Vec2 c{x, y};
    if (norm(c - xy(p.start)) < r + p.clearance_margin) continue;
    if (norm(c - xy(p.goal)) < r + p.clearance_margin) continue;
    if (!p.allow_overlap) {
      const bool overlaps = std::any_of(world.obstacles.begin(), world.obstacles.end(), [&](const Obstacle& o) {
        return norm(c - xy(o.position)) < r + o.radius + p.min_gap;
      });
      if (overlaps) continue;
    }
    world.obstacles.push_back(make_cylinder({x, y, p.bounds_min.z}, r, h));
  }
  if (static_cast<int>(world.obstacles.size()) < p.count) {
    throw std::invalid_argument("forest too dense to place: placed " + std::to_string(world.obstacles.size()) + " of " +
                                std::to_string(p.count) + " cylinders after " + std::to_string(attempts) +
                                " attempts");
  }
  return world;
}

WorldSpec make_urban(const UrbanParams& p, std::uint64_t seed) {
  require(p.rows >= 0 && p.cols >= 0, "urban: rows and cols must be non-negative");
  require(p.footprint_x > 0.0 && p.footprint_y > 0.0, "urban: footprint must be positive");
  require(p.street_width >= 0.0, "urban: street_width must be non-negative");
  require(p.height_min > 0.0 && p.height_min <= p.height_max, "urban: need 0 < height_min <= height_max");
  require(p.yaw_max_deg >= 0.0 && p.clearance_margin >= 0.0, "urban: yaw_max_deg and margin must be non-negative");

  const double pitch_x = p.footprint_x + p.street_width;
  const double pitch_y = p.footprint_y + p.street_width;
  const double width = p.cols * p.footprint_x + std::max(0, p.cols - 1) * p.street_width;
  const double depth = p.rows * p.footprint_y + std::max(0, p.rows - 1) * p.street_width;
  require(width <= p.bounds_max.x - p.bounds_min.x && depth <= p.bounds_max.y - p.bounds_min.y,
          "urban: block grid does not fit in the bounds");
  const double x0 = 0.5 * (p.bounds_min.x + p.bounds_max.x - width) + 0.5 * p.footprint_x;
  const double y0 = 0.5 * (p.bounds_min.y + p.bounds_max.y - depth) + 0.5 * p.footprint_y;

  WorldSpec world{p.bounds_min, p.bounds_max, {}};
  Rng rng(seed);
  for (int row = 0; row < p.rows; ++row) {
    for (int col = 0; col < p.cols; ++col) {
      // Draw for every block, kept or not, so one skipped block does not
      // change the others.
      const double h = rng.uniform(p.height_min, p.height_max);
      const double yaw = p.yaw_max_deg > 0.0 ? rng.uniform(-p.yaw_max_deg, p.yaw_max_deg) : 0.0;
      const Vec2 c{x0 + col * pitch_x, y0 + row * pitch_y};
      auto too_close = [&](Vec3 point) {
        const Vec2 d = xy(point) - c;
        if (yaw == 0.0) {
          const double dx = std::max(std::abs(d.x) - 0.5 * p.footprint_x, 0.0);
          const double dy = std::max(std::abs(d.y) - 0.5 * p.footprint_y, 0.0);
          return std::hypot(dx, dy) < p.clearance_margin;
        }
        return norm(d) < 0.5 * std::hypot(p.footprint_x, p.footprint_y) + p.clearance_margin;
      };
      if (too_close(p.start) || too_close(p.goal)) continue;
      world.obstacles.push_back(
          make_box({c.x, c.y, p.bounds_min.z + 0.5 * h}, {p.footprint_x, p.footprint_y, h}, yaw));
    }
  }
  return world;
}

// The built-in generators: parameters from a scenario, validated by the
// registry (core/world/generator_registry.hpp).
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

GeneratorEntry forest_entry() {
  return {"forest",
       "vertical cylinders (trunks) standing on the floor of the bounds",
       {{"count", 100, 1, 1e6, "number of trunks", true},
        {"radius_min_m", 1, 0, kBig, "smallest trunk radius"},
        {"radius_max_m", 3, 0, kBig, "largest trunk radius"},
        {"height_min_m", 10, 0, kBig, "lowest trunk"},
        {"height_max_m", 30, 0, kBig, "tallest trunk"},
        {"clearance_m", 3, 0, kBig, "xy gap kept between trunks and start / goal, beyond the UAV radius"},
        {"allow_overlap", 1, 0, 1, "whether trunks may overlap", true, true},
        {"min_gap_m", 0, 0, kBig, "gap between trunk surfaces when overlap is not allowed"}},
       generate_forest};
}

GeneratorEntry urban_entry() {
  return {"urban",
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
       generate_urban};
}

// Registered beside their code (core/world/generator_registry.hpp).
const BuiltInGenerator kForest{10, forest_entry};
const BuiltInGenerator kUrban{20, urban_entry};

}  // namespace

}  // namespace sarbench
