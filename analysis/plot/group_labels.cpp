#include "analysis/plot/group_labels.hpp"

#include <algorithm>
#include <charconv>
#include <map>
#include <optional>
#include <set>

#include "analysis/number_format.hpp"

namespace sarbench {

namespace {

// One name=value part of a group key: a column, or an entry of params
// ("a=1;b=2" is two parts).
struct Part {
  std::string name, value;
};

std::vector<Part> key_parts(const Section& s, const Group& g) {
  std::vector<Part> parts;
  for (std::size_t i = 0; i < s.by.size() && i < g.key.size(); ++i) {
    if (s.by[i] != "params") {
      parts.push_back({s.by[i], g.key[i]});
      continue;
    }
    const std::string& p = g.key[i];
    for (std::size_t a = 0; a <= p.size();) {
      std::size_t b = p.find(';', a);
      if (b == std::string::npos) b = p.size();
      const std::string entry = p.substr(a, b - a);
      const std::size_t eq = entry.find('=');
      if (!entry.empty()) parts.push_back(eq == std::string::npos ? Part{"params", entry} : Part{entry.substr(0, eq), entry.substr(eq + 1)});
      a = b + 1;
    }
  }
  // A swept fleet size is both a column and a params entry: once.
  std::vector<Part> once;
  for (const Part& p : parts)
    if (std::none_of(once.begin(), once.end(), [&](const Part& q) { return q.name == p.name && q.value == p.value; }))
      once.push_back(p);
  return once;
}

std::optional<double> as_number(const std::string& s) {
  double v = 0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

std::vector<LabelledGroup> label_groups(const std::vector<Section>& sections) {
  // Every part's values over the figure's groups: a part that takes one
  // value everywhere tells no group apart and is left out of the labels.
  std::map<std::string, std::set<std::string>> values;
  std::size_t count = 0;
  for (const Section& s : sections)
    for (const Group& g : s.groups) {
      ++count;
      for (const Part& p : key_parts(s, g)) values[p.name].insert(p.value);
    }
  std::map<std::string, std::size_t> present;  // how many groups have the part
  for (const Section& s : sections)
    for (const Group& g : s.groups)
      for (const Part& p : key_parts(s, g)) ++present[p.name];
  // A part that follows another one for one (altitude and the camera's
  // sweep width and GSD) repeats it: only the first is shown.
  std::vector<std::map<std::string, std::string>> per_group;
  std::vector<std::string> order;  // part names in order of first appearance
  for (const Section& s : sections)
    for (const Group& g : s.groups) {
      per_group.emplace_back();
      for (const Part& p : key_parts(s, g)) {
        per_group.back()[p.name] = p.value;
        if (std::find(order.begin(), order.end(), p.name) == order.end()) order.push_back(p.name);
      }
    }
  auto one_for_one = [&](const std::string& a, const std::string& b) {
    std::map<std::string, std::string> ab, ba;
    for (const auto& m : per_group) {
      const auto ia = m.find(a), ib = m.find(b);
      const std::string va = ia == m.end() ? "\x1f" : ia->second, vb = ib == m.end() ? "\x1f" : ib->second;
      if (const auto [it, fresh] = ab.emplace(va, vb); !fresh && it->second != vb) return false;
      if (const auto [it, fresh] = ba.emplace(vb, va); !fresh && it->second != va) return false;
    }
    return true;
  };
  std::set<std::string> repeats;
  for (std::size_t j = 0; j < order.size(); ++j)
    for (std::size_t i = 0; i < j; ++i)
      if (order[i] != "algorithm" && order[j] != "algorithm" && !repeats.count(order[i]) && values[order[i]].size() > 1 &&
          one_for_one(order[i], order[j])) {
        repeats.insert(order[j]);
        break;
      }
  // Numbers at their column's precision: 38.39111111111111 is 38.39.
  std::map<std::string, int> decimals;
  for (const auto& [name, vs] : values) {
    std::vector<double> nums;
    bool numeric = true;
    for (const std::string& v : vs) {
      const auto x = as_number(v);
      if (!x) numeric = false; else nums.push_back(*x);
    }
    if (numeric && !nums.empty()) decimals[name] = column_decimals(nums, name);
  }
  std::vector<LabelledGroup> out;
  for (const Section& s : sections)
    for (const Group& g : s.groups) {
      std::string label;
      for (const Part& p : key_parts(s, g)) {
        const bool varies = values[p.name].size() > 1 || present[p.name] < count;
        if (p.name != "algorithm" && (!varies || count == 1 || repeats.count(p.name))) continue;
        std::string value = p.value;
        // Rounded only when that is shorter: 38.39111111111111 is 38.39, 0.05 stays 0.05.
        if (const auto it = decimals.find(p.name); it != decimals.end()) {
          const std::string rounded = fixed_number(*as_number(p.value), it->second);
          if (rounded.size() < value.size()) value = rounded;
        }
        if (!label.empty()) label += ", ";
        label += p.name == "algorithm" ? value : p.name + "=" + value;
      }
      std::string full = group_label(s, g);
      if (label.empty()) label = full;
      if (sections.size() > 1 && !s.experiment.empty()) {
        label = s.experiment + ": " + label;
        full = s.experiment + ": " + full;
      }
      out.push_back({label, full, &g});
    }
  return out;
}

}  // namespace sarbench
