#include "experiments/scenario/param_axes.hpp"

#include <algorithm>
#include <charconv>
#include <nlohmann/json.hpp>

namespace sarbench {

namespace {
std::string number_text(double v) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}
}  // namespace

std::vector<NamedAxis> read_param_axes(const JsonReader& object, const std::vector<ParamInfo>& declared,
                                       const std::string& owner, const std::vector<std::string>& other_keys) {
  object.expect_object();
  std::vector<std::string> names;
  for (const ParamInfo& p : declared) names.push_back(p.name);
  std::vector<NamedAxis> out;
  for (auto it = object.value().begin(); it != object.value().end(); ++it) {
    if (std::find(other_keys.begin(), other_keys.end(), it.key()) != other_keys.end()) continue;
    const JsonReader item = object.at(it.key());
    const ParamInfo* info = find_param(declared, it.key());
    if (!info) {
      const std::string hint = closest_match(it.key(), names);
      item.fail("unknown parameter \"" + it.key() + "\" for " + owner +
                (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") + "; known parameters: " + param_names(declared));
    }
    NamedAxis axis{it.key(), {}};
    const bool is_list = item.value().is_array();
    const std::size_t n = is_list ? item.array_size() : 1;
    if (n == 0) item.fail("expected a number or a non-empty list of numbers");
    for (std::size_t i = 0; i < n; ++i) {
      const JsonReader at = is_list ? item.at(i) : item;
      double x = 0.0;
      if (info->flag && at.value().is_boolean())
        x = at.as_bool() ? 1.0 : 0.0;
      else
        x = at.as_number();
      const std::string problem = param_problem(*info, x);
      if (!problem.empty()) at.fail(problem);
      axis.values.push_back(x);
    }
    out.push_back(std::move(axis));
  }
  return out;
}

std::uint64_t AlgorithmSpec::configurations() const {
  std::uint64_t n = 1;
  for (const NamedAxis& a : params) n *= a.values.size();
  for (const NamedAxis& a : limits) n *= a.values.size();
  return n;
}

std::uint64_t configurations(const std::vector<AlgorithmSpec>& algorithms) {
  std::uint64_t n = 0;
  for (const AlgorithmSpec& a : algorithms) n += a.configurations();
  return n;
}

AlgorithmConfig configuration(const std::vector<AlgorithmSpec>& algorithms, std::uint64_t index) {
  for (const AlgorithmSpec& a : algorithms) {
    const std::uint64_t n = a.configurations();
    if (index >= n) {
      index -= n;
      continue;
    }
    AlgorithmConfig c;
    c.algorithm = &a;
    // Mixed radix over params then limits, innermost last.
    std::vector<const NamedAxis*> axes;
    for (const NamedAxis& x : a.params) axes.push_back(&x);
    for (const NamedAxis& x : a.limits) axes.push_back(&x);
    std::vector<std::uint64_t> digit(axes.size());
    for (std::size_t j = axes.size(); j-- > 0;) {
      digit[j] = index % axes[j]->values.size();
      index /= axes[j]->values.size();
    }
    auto add = [&](const std::string& name, double v) {
      if (!c.label.empty()) c.label += ';';
      c.label += name + "=" + number_text(v);
    };
    for (std::size_t j = 0; j < a.params.size(); ++j) {
      const double v = a.params[j].values[digit[j]];
      c.params[a.params[j].name] = v;
      add(a.params[j].name, v);
    }
    for (std::size_t j = 0; j < a.limits.size(); ++j) {
      const double v = a.limits[j].values[digit[a.params.size() + j]];
      c.limits.push_back(v);
      if (a.limits[j].values.size() > 1) add(a.limits[j].name, v);
    }
    return c;
  }
  return {};
}

std::string read_known_name(const JsonReader& r, const std::vector<std::string>& known, const std::string& what) {
  const std::string name = r.as_string();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    const std::string hint = closest_match(name, known);
    r.fail("unknown " + what + " \"" + name + "\"" + (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") +
           "; known " + what + "s: " + join(known));
  }
  return name;
}

}  // namespace sarbench
