#pragma once
// Coverage patterns by name, with their declared parameters, the way
// planners are registered. A new pattern is one file in core/coverage/
// defining and registering its entry (see pattern_registry() below), or a
// plugin calling register_pattern (core/plugin/plugin.hpp).
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "core/coverage/coverage_pattern.hpp"
#include "core/params/param_info.hpp"
#include "core/params/registry.hpp"

namespace sarbench {

struct PatternEntry {
  std::string name;
  std::string description;
  std::vector<ParamInfo> params;
  // True when the pattern is meant to cover the whole region (the
  // conformance tests hold it to coverage_ratio 1); false for datum-centred
  // searches such as the sector search.
  bool full_coverage = true;
  // Builds the pattern from complete, validated values (complete_params).
  std::unique_ptr<CoveragePattern> (*make)(const ParamValues& values);
  // True when the pattern flies its legs along CoverageRequest::direction_deg
  // (the sweep patterns); others ignore the direction.
  bool directional = false;
  // "" for a built-in pattern; "<plugin name>@<version>" for a plugin's.
  std::string plugin = {};
  // True when the pattern plans from the target prior (CoverageRequest::
  // prior): experiments without a `target` refuse it.
  bool needs_prior = false;
  // True when its trials should run in a worker process (a pattern not
  // known to be safe: a crash or hang then stays in its trial). A plugin's
  // patterns always do.
  bool process_isolation = false;
};

// Built-ins first, then registrations; entries never move.
const std::deque<PatternEntry>& pattern_entries();
const PatternEntry* find_pattern(const std::string& name);  // nullptr when unknown
std::vector<std::string> pattern_names();

// The entry's pattern from complete values (complete_params): a
// full-coverage pattern that plans without a prior flies a multi-part area
// part by part (core/coverage/part_by_part.hpp); the others plan it whole.
std::unique_ptr<CoveragePattern> make_pattern(const PatternEntry& entry, const ParamValues& values);

// Validates `params` (std::invalid_argument), checks the request and plans.
Waypoints generate_pattern(const std::string& name, const Region& region, double sweep_width, double altitude,
                           const ParamValues& params = {});
Waypoints generate_pattern(const std::string& name, const CoverageRequest& request, const ParamValues& params = {});

// Appends a pattern (from a plugin); std::invalid_argument for a name
// already registered (or empty, or a null make). Not thread-safe.
void register_pattern(PatternEntry entry);

// The registry itself, for the static registrars of the built-in patterns:
// a pattern file defines a function returning its entry and registers it
// beside it (the rank orders `sarbench patterns`: lower first, ties by
// name), e.g. in core/coverage/sector_search.cpp:
//
//   PatternEntry sector_search_entry() { return {"sector_search", ...}; }
//   static const BuiltInPattern kRegistered{60, sector_search_entry};
//
// Nothing else lists the built-ins; core/CMakeLists.txt compiles every .cpp
// of the folder.
Registry<PatternEntry>& pattern_registry();
using BuiltInPattern = BuiltIn<PatternEntry, pattern_registry>;

}  // namespace sarbench
