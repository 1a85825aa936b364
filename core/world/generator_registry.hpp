#pragma once
// Seeded world generators by name, with their declared parameters (the
// same ParamInfo and validator as planners). A new generator is one
// function plus one entry in generator_registry.cpp.
#include <cstdint>
#include <span>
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
};

std::span<const GeneratorEntry> generator_entries();
const GeneratorEntry* find_generator(const std::string& name);  // nullptr when unknown
std::vector<std::string> generator_names();

}  // namespace sarbench
