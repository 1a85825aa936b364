#include "experiments/kinds/experiment_kind.hpp"

#include <charconv>

namespace sarbench {

// experiment_kinds() is generated (kind_list.cpp.in) from the kind files.

const ExperimentKind* find_experiment_kind(std::string_view name) {
  for (const ExperimentKind* k : experiment_kinds())
    if (k->name() == name) return k;
  return nullptr;
}

std::vector<std::string> experiment_kind_names() {
  std::vector<std::string> names;
  for (const ExperimentKind* k : experiment_kinds()) names.emplace_back(k->name());
  return names;
}

void Trial::add_param(const std::string& name, double value) {
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, value);
  add_label(name + "=" + std::string(buf, res.ptr));
}

void Trial::add_label(const std::string& label) {
  if (label.empty()) return;
  if (!params.empty()) params += ';';
  params += label;
}

}  // namespace sarbench
