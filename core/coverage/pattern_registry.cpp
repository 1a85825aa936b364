#include "core/coverage/pattern_registry.hpp"

#include <stdexcept>

#include "core/params/named_entries.hpp"
#include "core/params/registration.hpp"

namespace sarbench {

namespace {
std::deque<PatternEntry>& registry() {
  static std::deque<PatternEntry> entries = {
      parallel_line_entry(),
      creeping_line_entry(),
      spiral_long_edge_first_entry(),
      spiral_short_edge_first_entry(),
      expanding_square_entry(),
      sector_search_entry(),
      density_strips_entry(),
      greedy_lookahead_entry(),
  };
  return entries;
}
}  // namespace

const std::deque<PatternEntry>& pattern_entries() { return registry(); }

const PatternEntry* find_pattern(const std::string& name) { return find_named(pattern_entries(), name); }

std::vector<std::string> pattern_names() { return names_of(pattern_entries()); }

Waypoints generate_pattern(const std::string& name, const CoverageRequest& request, const ParamValues& params) {
  const PatternEntry* entry = find_pattern(name);
  if (!entry) throw std::invalid_argument("unknown pattern '" + name + "'");
  const auto pattern = entry->make(complete_params(entry->params, params, "pattern '" + name + "'"));
  return pattern->plan(request);
}

Waypoints generate_pattern(const std::string& name, const Region& region, double sweep_width, double altitude,
                           const ParamValues& params) {
  const SearchArea area = SearchArea::plain(region);
  return generate_pattern(name, CoverageRequest{area, sweep_width, altitude, std::nullopt, std::nullopt}, params);
}

void register_pattern(PatternEntry entry) {
  const bool has_factory = entry.make != nullptr;
  append_registration(registry(), std::move(entry), "pattern", has_factory);
}

}  // namespace sarbench
