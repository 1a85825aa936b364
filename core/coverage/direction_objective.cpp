#include "core/coverage/direction_objective.hpp"

#include <map>
#include <stdexcept>

namespace sarbench {

const Flight& DirectionCandidate::flight() const {
  if (!flown_) {
    flight_ = fly(base_, waypoints_, base_, conditions_);
    flown_ = true;
  }
  return flight_;
}

namespace {
// Built on first use, so registrars in any translation unit may run first.
std::map<std::string, std::unique_ptr<const DirectionObjective>, std::less<>>& objectives() {
  static std::map<std::string, std::unique_ptr<const DirectionObjective>, std::less<>> all;
  return all;
}
}  // namespace

const DirectionObjective* find_direction_objective(std::string_view name) {
  const auto& all = objectives();
  const auto it = all.find(name);
  return it == all.end() ? nullptr : it->second.get();
}

std::vector<std::string> direction_objective_names() {
  std::vector<std::string> out;
  for (const auto& [name, objective] : objectives()) out.push_back(name);
  return out;
}

void register_direction_objective(std::unique_ptr<const DirectionObjective> objective) {
  if (!objective || objective->name().empty()) throw std::invalid_argument("a direction objective needs a name");
  std::string name(objective->name());
  if (!objectives().emplace(name, std::move(objective)).second)
    throw std::invalid_argument("direction objective \"" + name + "\" is already registered");
}

}  // namespace sarbench
