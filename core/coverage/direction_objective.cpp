#include "core/coverage/direction_objective.hpp"

#include <algorithm>
#include <stdexcept>

namespace sarbench {

const Flight& DirectionCandidate::flight() const {
  if (!flown_) {
    flight_ = fly(base_, waypoints_, base_, conditions_);
    flown_ = true;
  }
  return flight_;
}

Registry<DirectionObjectiveEntry>& direction_objective_registry() {
  static Registry<DirectionObjectiveEntry> registry("direction objective");
  return registry;
}

const DirectionObjective* find_direction_objective(std::string_view name) {
  const DirectionObjectiveEntry* entry = direction_objective_registry().find(std::string(name));
  return entry ? entry->objective.get() : nullptr;
}

std::vector<std::string> direction_objective_names() {
  std::vector<std::string> out = direction_objective_registry().names();
  std::sort(out.begin(), out.end());  // registrations too, not only the built-ins
  return out;
}

void register_direction_objective(std::unique_ptr<const DirectionObjective> objective) {
  if (!objective || objective->name().empty()) throw std::invalid_argument("a direction objective needs a name");
  std::string name(objective->name());
  auto& entries = direction_objective_registry().entries_for_append();
  for (const DirectionObjectiveEntry& e : entries)
    if (e.name == name) throw std::invalid_argument("direction objective \"" + name + "\" is already registered");
  entries.push_back({std::move(name), std::move(objective)});
}

}  // namespace sarbench
