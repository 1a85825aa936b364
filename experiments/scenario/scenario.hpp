#pragma once
// A validated scenario (format version 1). Every numeric parameter is held
// as a list of values: one axis of the parameter sweep.
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/coverage/pattern.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/world/world.hpp"

namespace sarbench {

inline constexpr int kScenarioFormatVersion = 1;
// A scenario that expands to more trials than this is refused unless the
// user passes --force: it is almost always a typo in a list.
inline constexpr std::uint64_t kMaxTrialsWithoutForce = 10'000'000;

// Where the vehicle takes off and lands: a corner (A = origin, B = east,
// C = north-east, D = north) or the centre of the region, or a point.
struct HomeSpec {
  enum class Kind { corner, centre, point } kind = Kind::corner;
  char corner = 'A';
  double x_m = 0.0, y_m = 0.0;
  Vec2 resolve(const Rectangle& r) const;
  std::string label() const;
};

struct RegionSpec {
  std::string name;
  std::vector<double> length_m;
  std::vector<double> breadth_m;
  HomeSpec home;
};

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

struct CoverageSpec {
  std::vector<RegionSpec> regions;
  std::vector<double> sweep_width_m;
  std::vector<double> altitude_m;
  std::vector<double> speed_m_s;
  std::vector<Pattern> patterns;
};

// A named numeric parameter with its sweep values.
struct NamedAxis {
  std::string name;
  std::vector<double> values;
};

// A seeded obstacle generator; its numeric parameters may be swept.
struct GeneratorSpec {
  std::string kind;  // forest | urban
  std::vector<NamedAxis> params;
};

struct PlannerSpec {
  std::string name;
  std::vector<NamedAxis> params;  // planner parameters (step, goal_bias, ...)
  std::vector<double> max_iterations;
  std::vector<double> time_limit_s;
  std::uint64_t configurations() const;
};

struct ReachSpec {
  WorldSpec world;  // bounds and explicit obstacles
  std::vector<GeneratorSpec> generators;
  Vec3 start, goal;
  std::vector<double> goal_tolerance_m;
  std::vector<double> uav_radius_m;
  std::vector<double> speed_m_s;
  std::vector<PlannerSpec> planners;
};

// Published figures for a group of results (rows whose columns equal every
// `match` value), shown by reports beside the measured values.
struct ReferenceGroup {
  std::string source;
  std::string note;
  std::vector<std::pair<std::string, std::string>> match;
  std::vector<std::pair<std::string, double>> values;
};

struct ExperimentSpec {
  std::string name;
  std::string kind;  // "coverage" | "reach"
  std::uint64_t seeds = 1;
  VehicleSpec vehicle;
  CoverageSpec coverage;
  ReachSpec reach;
  std::vector<ReferenceGroup> references;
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
  std::string source_text;   // exactly as read, copied into the manifest
  std::string hash;          // FNV-1a 64 of source_text plus overrides, hex
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  std::vector<ExperimentSpec> experiments;
};

// Parses and validates; throws InputError naming the file and JSON pointer.
Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides = {});
Scenario parse_scenario(const std::string& text, const std::string& file);
Scenario parse_scenario(const std::string& text, const std::string& file, const ScenarioOverrides& overrides);
// Applies --set and --seeds to a parsed document; throws InputError.
void apply_overrides(nlohmann::json& doc, const ScenarioOverrides& overrides, const std::string& file);

std::string fnv1a_hex(const std::string& text);
std::uint64_t fnv1a(std::string_view text);

}  // namespace sarbench
