#pragma once
// Seeded world generators by name, with their declared parameters (the
// same ParamInfo and validator as planners). A new generator is one
// function plus one entry in generator_registry.cpp, or a plugin calling
// register_generator (core/plugin/plugin.hpp).
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/params/param_info.hpp"
#include "core/world/world.hpp"

namespace sarbench {

// What a generator needs besides its parameters: the flight volume, the
// start and goal to keep clear, and the UAV radius.
struct GeneratorContext {
  Vec3 bounds_min{}, bounds_max{};
  Vec3 start{}, goal{};
  double uav_radius = 1.0;
};

struct GeneratorEntry {
  std::string name;
  std::string description;
  std::vector<ParamInfo> params;
  // Complete, validated values; throws std::invalid_argument when the
  // world cannot be generated (too dense, wider than the bounds).
  WorldSpec (*generate)(const ParamValues& values, const GeneratorContext& context, std::uint64_t seed);
  // "" for a built-in generator; "<plugin name>@<version>" for a plugin's.
  std::string plugin = {};
};

// Built-ins first, then registrations; entries never move.
const std::deque<GeneratorEntry>& generator_entries();
const GeneratorEntry* find_generator(const std::string& name);  // nullptr when unknown
std::vector<std::string> generator_names();

// Appends a generator (from a plugin); std::invalid_argument for a name
// already registered (or empty, or a null generate). Not thread-safe.
void register_generator(GeneratorEntry entry);

}  // namespace sarbench
