#pragma once
// Lookups shared by the registries (planners, patterns, generators): each
// holds entries with a `name`.
#include <string>
#include <vector>

namespace sarbench {

template <class Entries>
const typename Entries::value_type* find_named(const Entries& entries, const std::string& name) {
  for (const auto& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

template <class Entries>
std::vector<std::string> names_of(const Entries& entries) {
  std::vector<std::string> names;
  for (const auto& e : entries) names.push_back(e.name);
  return names;
}

}  // namespace sarbench
