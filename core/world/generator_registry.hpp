#pragma once
// Seeded world generators by name, with their declared parameters (the
// same ParamInfo and validator as planners). A new generator is one file
// in core/world/ with its function and its registered entry (see
// generator_registry() below), or a plugin calling register_generator
// (core/plugin/plugin.hpp).
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/params/param_info.hpp"
#include "core/params/registry.hpp"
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

// The registry itself, for the static registrars of the built-in
// generators (the rank orders `sarbench generators`; ties by name):
//
//   GeneratorEntry my_world_entry() { return {"my_world", ...}; }
//   const BuiltInGenerator kRegistered{900, my_world_entry};
Registry<GeneratorEntry>& generator_registry();
using BuiltInGenerator = BuiltIn<GeneratorEntry, generator_registry>;

}  // namespace sarbench
