#include "core/coverage/pattern.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "core/coverage/canonical_frame.hpp"

namespace sarbench {

namespace {
constexpr std::array<Pattern, 5> kPatterns = {
    Pattern::parallel_line, Pattern::creeping_line, Pattern::spiral_long_edge_first,
    Pattern::spiral_short_edge_first, Pattern::expanding_square};
}  // namespace

namespace detail {
std::vector<double> track_positions(double extent, double sweep_width) {
  std::vector<double> tracks;
  const double first = sweep_width / 2.0;
  const double last = extent - sweep_width / 2.0;
  if (last <= first + 1e-9) {
    tracks.push_back(extent / 2.0);
    return tracks;
  }
  // Relative tolerance so that 100 / 10 gives exactly ten tracks despite rounding.
  const double eps = 1e-9 * std::max(1.0, extent);
  for (double p = first; p < last - eps; p += sweep_width) tracks.push_back(p);
  tracks.push_back(last);
  return tracks;
}
}  // namespace detail

Waypoints generate_pattern(Pattern pattern, const Rectangle& region, double sweep_width, double altitude) {
  if (!(region.length_m > 0.0) || !(region.breadth_m > 0.0))
    throw std::invalid_argument("region sides must be positive");
  if (!(sweep_width > 0.0) || sweep_width > region.short_side() * (1.0 + 1e-12))
    throw std::invalid_argument("sweep width must be positive and at most the short side");
  switch (pattern) {
    case Pattern::parallel_line: return parallel_line(region, sweep_width, altitude);
    case Pattern::creeping_line: return creeping_line(region, sweep_width, altitude);
    case Pattern::spiral_long_edge_first: return spiral_long_edge_first(region, sweep_width, altitude);
    case Pattern::spiral_short_edge_first: return spiral_short_edge_first(region, sweep_width, altitude);
    case Pattern::expanding_square: return expanding_square(region, sweep_width, altitude);
  }
  throw std::invalid_argument("unknown pattern");
}

std::string_view pattern_name(Pattern pattern) {
  switch (pattern) {
    case Pattern::parallel_line: return "parallel_line";
    case Pattern::creeping_line: return "creeping_line";
    case Pattern::spiral_long_edge_first: return "spiral_long_edge_first";
    case Pattern::spiral_short_edge_first: return "spiral_short_edge_first";
    case Pattern::expanding_square: return "expanding_square";
  }
  return "unknown";
}

std::optional<Pattern> parse_pattern(std::string_view name) {
  for (Pattern p : kPatterns)
    if (pattern_name(p) == name) return p;
  return std::nullopt;
}

std::span<const Pattern> all_patterns() { return kPatterns; }

}  // namespace sarbench
