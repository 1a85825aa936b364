#pragma once
// Area-coverage patterns (thesis chapter 4.1, Appendix B). Each is a pure
// function of (region, sweep width, altitude) returning waypoints in the
// region's local frame. Coverage model: the sensor footprint is a square of
// side `sweep_width` centred under the vehicle and aligned with its heading
// (the thesis insets every track by half a sweep width from the edges);
// every pattern covers the whole region under that model.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/region/rectangle.hpp"

namespace sarbench {

enum class Pattern {
  parallel_line,
  creeping_line,
  spiral_long_edge_first,
  spiral_short_edge_first,
  expanding_square,
};

using Waypoints = std::vector<Vec3>;

Waypoints parallel_line(const Rectangle& region, double sweep_width, double altitude);
Waypoints creeping_line(const Rectangle& region, double sweep_width, double altitude);
Waypoints spiral_long_edge_first(const Rectangle& region, double sweep_width, double altitude);
Waypoints spiral_short_edge_first(const Rectangle& region, double sweep_width, double altitude);
Waypoints expanding_square(const Rectangle& region, double sweep_width, double altitude);

Waypoints generate_pattern(Pattern pattern, const Rectangle& region, double sweep_width, double altitude);

std::string_view pattern_name(Pattern pattern);
std::optional<Pattern> parse_pattern(std::string_view name);
std::span<const Pattern> all_patterns();

}  // namespace sarbench
