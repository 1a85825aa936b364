#include "core/params/param_info.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sarbench {

std::string param_problem(const ParamInfo& info, double value) {
  std::ostringstream s;
  if (info.flag) {
    if (value == 0.0 || value == 1.0) return "";
    s << "must be true or false (1 or 0), got " << value;
    return s.str();
  }
  if (value >= info.min && value <= info.max && (!info.integer || std::floor(value) == value)) return "";
  s << "must be " << (info.integer ? "a whole number " : "") << "in [" << info.min << ", " << info.max << "], got "
    << value;
  return s.str();
}

const ParamInfo* find_param(const std::vector<ParamInfo>& declared, const std::string& name) {
  for (const ParamInfo& p : declared)
    if (p.name == name) return &p;
  return nullptr;
}

std::string param_names(const std::vector<ParamInfo>& declared) {
  std::string out;
  for (const ParamInfo& p : declared) out += (out.empty() ? "" : ", ") + p.name;
  return out.empty() ? "none" : out;
}

ParamValues with_defaults(const std::vector<ParamInfo>& declared, const ParamValues& given) {
  ParamValues values = given;
  for (const ParamInfo& p : declared) values.emplace(p.name, p.default_value);
  return values;
}

ParamValues complete_params(const std::vector<ParamInfo>& declared, const ParamValues& given, const std::string& owner) {
  ParamValues values;
  for (const ParamInfo& p : declared) values[p.name] = p.default_value;
  for (const auto& [key, value] : given) {
    const ParamInfo* info = find_param(declared, key);
    if (info == nullptr)
      throw std::invalid_argument(owner + " has no parameter '" + key + "'; known parameters: " + param_names(declared));
    const std::string problem = param_problem(*info, value);
    if (!problem.empty()) throw std::invalid_argument("parameter '" + key + "' of " + owner + " " + problem);
    values[key] = value;
  }
  return values;
}

void check_registration(const std::string& what, const std::string& name, bool has_factory,
                        const std::vector<ParamInfo>& declared) {
  if (name.empty()) throw std::invalid_argument("a " + what + " needs a name");
  if (!has_factory) throw std::invalid_argument(what + " '" + name + "' has no factory function");
  for (std::size_t i = 0; i < declared.size(); ++i) {
    const ParamInfo& p = declared[i];
    if (p.name.empty()) throw std::invalid_argument(what + " '" + name + "': a parameter needs a name");
    for (std::size_t j = 0; j < i; ++j)
      if (declared[j].name == p.name)
        throw std::invalid_argument(what + " '" + name + "': parameter '" + p.name + "' is declared twice");
    if (!(p.min <= p.max)) throw std::invalid_argument(what + " '" + name + "': parameter '" + p.name + "' has min > max");
    const std::string problem = param_problem(p, p.default_value);
    if (!problem.empty())
      throw std::invalid_argument(what + " '" + name + "': default of parameter '" + p.name + "' " + problem);
  }
}

}  // namespace sarbench
