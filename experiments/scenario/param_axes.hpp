#pragma once
// Declared parameters (core/params) read from a scenario, each a value or a
// list of values (a sweep axis), checked once here with the registries'
// own validator. Planners, coverage patterns and world generators share it.
#include <string>
#include <vector>

#include "core/params/param_info.hpp"
#include "experiments/scenario/json_reader.hpp"

namespace sarbench {

// A named parameter with its sweep values.
struct NamedAxis {
  std::string name;
  std::vector<double> values;
};

// Every key of `object` except `other_keys` must be a declared parameter
// (the error names `owner`, e.g. "planner rrt", and the known parameters);
// values must pass param_problem. Flags take JSON true/false too. Keys come
// in the JSON object's (sorted) order.
std::vector<NamedAxis> read_param_axes(const JsonReader& object, const std::vector<ParamInfo>& declared,
                                       const std::string& owner, const std::vector<std::string>& other_keys = {});

// A registered algorithm (pattern or planner) with its parameter sweep and
// extra swept settings (iteration and time limits), as in the scenario.
struct AlgorithmSpec {
  std::string name;
  std::vector<NamedAxis> params;  // given parameters; every value is validated
  std::vector<NamedAxis> limits;  // extra settings, labelled only when swept
  std::uint64_t configurations() const;
};

// One configuration of a list of algorithms, flattened (params, then
// limits, innermost last, algorithm by algorithm).
struct AlgorithmConfig {
  const AlgorithmSpec* algorithm = nullptr;
  ParamValues params;         // the given parameters' values
  std::vector<double> limits; // one per AlgorithmSpec::limits
  std::string label;          // "name=value;..." of params and swept limits
};
std::uint64_t configurations(const std::vector<AlgorithmSpec>& algorithms);
AlgorithmConfig configuration(const std::vector<AlgorithmSpec>& algorithms, std::uint64_t index);

// A name from `known`, or fails with "unknown <what> "x" (did you mean
// "y"?); known <what>s: ...".
std::string read_known_name(const JsonReader& r, const std::vector<std::string>& known, const std::string& what);

}  // namespace sarbench
