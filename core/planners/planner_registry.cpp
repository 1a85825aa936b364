#include "core/planners/planner_registry.hpp"

#include <stdexcept>

#include "core/params/named_entries.hpp"
#include "core/params/registration.hpp"

namespace sarbench {

Registry<PlannerEntry>& planner_registry() {
  static Registry<PlannerEntry> registry("planner");
  return registry;
}

namespace {

const PlannerEntry& find_or_throw(const std::string& name) {
  if (const PlannerEntry* e = find_planner(name)) return *e;
  std::string known;
  for (const PlannerEntry& e : planner_entries()) known += (known.empty() ? " " : ", ") + e.name;
  throw std::invalid_argument("unknown planner '" + name + "'; known planners:" + known);
}

}  // namespace

bool planner_optimises(const PlannerEntry& entry) {
  if (entry.anytime) return true;
  for (const ParamInfo& p : entry.params)
    if (p.name == "optimize") return true;
  return false;
}

const std::deque<PlannerEntry>& planner_entries() { return planner_registry().entries(); }

const PlannerEntry* find_planner(const std::string& name) { return find_named(planner_entries(), name); }

std::vector<std::string> planner_names() { return names_of(planner_entries()); }

std::string planner_description(const std::string& name) { return find_or_throw(name).description; }

std::vector<ParamInfo> planner_params(const std::string& name) { return find_or_throw(name).params; }

std::unique_ptr<Planner> make_planner(const std::string& name, const ParamValues& params) {
  const PlannerEntry& entry = find_or_throw(name);
  return entry.make(complete_params(entry.params, params, "planner '" + name + "'"));
}

void register_planner(PlannerEntry entry) {
  const bool has_factory = entry.make != nullptr;
  append_registration(planner_registry().entries_for_append(), std::move(entry), "planner", has_factory);
}

}  // namespace sarbench
