#include "core/coverage/pattern_registry.hpp"

#include <stdexcept>

#include "core/coverage/part_by_part.hpp"
#include "core/params/named_entries.hpp"
#include "core/params/registration.hpp"

namespace sarbench {

Registry<PatternEntry>& pattern_registry() {
  static Registry<PatternEntry> registry("pattern");
  return registry;
}

const std::deque<PatternEntry>& pattern_entries() { return pattern_registry().entries(); }

const PatternEntry* find_pattern(const std::string& name) { return find_named(pattern_entries(), name); }

std::vector<std::string> pattern_names() { return names_of(pattern_entries()); }

std::unique_ptr<CoveragePattern> make_pattern(const PatternEntry& entry, const ParamValues& values) {
  auto pattern = entry.make(values);
  if (entry.full_coverage && !entry.needs_prior) return part_by_part(std::move(pattern));
  return pattern;
}

Waypoints generate_pattern(const std::string& name, const CoverageRequest& request, const ParamValues& params) {
  const PatternEntry* entry = find_pattern(name);
  if (!entry) throw std::invalid_argument("unknown pattern '" + name + "'");
  const auto pattern = make_pattern(*entry, complete_params(entry->params, params, "pattern '" + name + "'"));
  return pattern->plan(request);
}

Waypoints generate_pattern(const std::string& name, const Region& region, double sweep_width, double altitude,
                           const ParamValues& params) {
  const SearchArea area = SearchArea::plain(region);
  return generate_pattern(name, CoverageRequest{area, sweep_width, altitude, std::nullopt, std::nullopt}, params);
}

void register_pattern(PatternEntry entry) {
  const bool has_factory = entry.make != nullptr;
  append_registration(pattern_registry().entries_for_append(), std::move(entry), "pattern", has_factory);
}

}  // namespace sarbench
