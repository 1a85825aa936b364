#pragma once
// Lookups shared by the registries (planners, patterns, generators): each
// holds entries with a `name`.
#include <span>
#include <string>
#include <vector>

namespace sarbench {

template <class Entry>
const Entry* find_named(std::span<const Entry> entries, const std::string& name) {
  for (const Entry& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

template <class Entry>
std::vector<std::string> names_of(std::span<const Entry> entries) {
  std::vector<std::string> names;
  for (const Entry& e : entries) names.push_back(e.name);
  return names;
}

}  // namespace sarbench
