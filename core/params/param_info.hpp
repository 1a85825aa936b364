#pragma once
// Declared parameters of a registered component (planner, coverage pattern,
// world generator): name, default, range, help. One validator serves every
// registry and the scenario parser, so a value is range-checked once, when
// the scenario is read.
#include <map>
#include <string>
#include <vector>

namespace sarbench {

struct ParamInfo {
  std::string name;
  double default_value;
  double min;  // inclusive
  double max;  // inclusive
  std::string help;
  bool integer = false;  // value must be a whole number
  bool flag = false;     // 0 or 1; scenarios may write JSON true / false
};

// Parameter values by name.
using ParamValues = std::map<std::string, double>;

// Empty when `value` is valid for `info`, else what is wrong ("must be in
// [0, 1], got 2").
std::string param_problem(const ParamInfo& info, double value);

// The declared parameter named `name`, or nullptr.
const ParamInfo* find_param(const std::vector<ParamInfo>& declared, const std::string& name);

// Defaults overlaid with `given`, without checks (for values validated
// when the scenario was read).
ParamValues with_defaults(const std::vector<ParamInfo>& declared, const ParamValues& given);

// Defaults overlaid with `given`. Throws std::invalid_argument naming
// `owner` for an unknown name or an invalid value.
ParamValues complete_params(const std::vector<ParamInfo>& declared, const ParamValues& given, const std::string& owner);

// Checks a registration (from a plugin): a non-empty name, a factory, and
// parameters with unique names whose defaults lie in their own ranges.
// Throws std::invalid_argument naming the `what` ("planner") and name.
void check_registration(const std::string& what, const std::string& name, bool has_factory,
                        const std::vector<ParamInfo>& declared);

// "step, goal_bias" (or "none").
std::string param_names(const std::vector<ParamInfo>& declared);

}  // namespace sarbench
