#pragma once
// A validated scenario (format version 1): common settings, and per
// experiment its kind's parsed specification (experiments/kinds/).
#include <cstdint>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geo/local_frame.hpp"
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

inline constexpr int kScenarioFormatVersion = 1;
// A scenario that expands to more trials than this is refused unless the
// user passes --force: it is almost always a typo in a list.
inline constexpr std::uint64_t kMaxTrialsWithoutForce = 10'000'000;

// A swept override of one vehicle-profile parameter.
struct ProfileOverride {
  const ProfileParameter* parameter = nullptr;
  std::vector<double> values;
};

// The vehicle of an experiment: one or more presets (a named sweep axis,
// also over corner models), then swept numeric overrides.
struct VehicleSpec {
  std::vector<VehicleProfile> bases;  // presets with the corner model applied
  std::vector<std::string> labels;    // per base: "profile=..;corner_model=.." when swept, else ""
  std::vector<ProfileOverride> overrides;
};

// Published figures for a group of results (rows whose columns equal every
// `match` value), shown by reports beside the measured values.
struct ReferenceGroup {
  std::string source;
  std::string note;
  std::vector<std::pair<std::string, std::string>> match;
  std::vector<std::pair<std::string, double>> values;
};

class ExperimentKind;
class KindSpec;

struct ExperimentSpec {
  std::string name;
  const ExperimentKind* kind = nullptr;
  std::uint64_t seeds = 1;
  VehicleSpec vehicle;
  std::vector<ReferenceGroup> references;
  std::shared_ptr<const KindSpec> spec;  // the kind's own parameters and sweep axes
};

// Command-line changes to a scenario: --set PATH=VALUE and --seeds N.
struct ScenarioOverrides {
  std::vector<std::string> sets;
  std::optional<std::int64_t> seeds;
};

struct Scenario {
  std::string source_file;
  ScenarioOverrides overrides;
  std::string effective_text;  // the scenario after overrides (== source_text without)
  std::string source_text;     // exactly as read, copied into the manifest
  std::string hash;            // FNV-1a 64 of source_text plus overrides, hex
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  // The local frame's geodetic origin: the scenario's `origin`, or the
  // centroid of its first geographic area; unset for local scenarios.
  std::optional<GeoPoint> origin;
  std::string origin_source;
  std::vector<std::pair<std::string, GeoPoint>> area_origins;  // region name -> the origin of its local frame
  std::vector<std::string> plugins;  // "plugins" paths, resolved against the scenario's folder (loaded when parsed)
  std::vector<ExperimentSpec> experiments;
  std::vector<std::string> warnings;  // from parsing (e.g. mission items skipped); the CLI prints them
};

// Parses and validates; throws InputError naming the file and JSON pointer.
Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides = {});
Scenario parse_scenario(const std::string& text, const std::string& file);
Scenario parse_scenario(const std::string& text, const std::string& file, const ScenarioOverrides& overrides);
// Applies --set and --seeds to a parsed document; throws InputError.
void apply_overrides(nlohmann::json& doc, const ScenarioOverrides& overrides, const std::string& file);

std::string fnv1a_hex(const std::string& text);

}  // namespace sarbench
