#pragma once
// What a "best" sweep direction minimises: one small class an objective,
// registered by name beside its code (direction_objectives.cpp), the way
// Fields2Cover's swath objectives are. A scenario picks one with
// "best_angle_objective".
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/flight/flight.hpp"
#include "core/params/registry.hpp"

namespace sarbench {

// One candidate direction's plan: its waypoints, and its flight from the
// vehicle's base flown only when an objective asks for it.
class DirectionCandidate {
 public:
  DirectionCandidate(const std::vector<Vec3>& waypoints, Vec2 base, const FlightConditions& conditions)
      : waypoints_(waypoints), base_(base), conditions_(conditions) {}
  const std::vector<Vec3>& waypoints() const { return waypoints_; }
  const FlightConditions& conditions() const { return conditions_; }
  // From the base and back, round the zones (core/flight).
  const Flight& flight() const;
  bool flown() const { return flown_; }

 private:
  const std::vector<Vec3>& waypoints_;
  Vec2 base_;
  const FlightConditions& conditions_;
  mutable Flight flight_;
  mutable bool flown_ = false;
};

class DirectionObjective {
 public:
  virtual ~DirectionObjective() = default;
  virtual std::string_view name() const = 0;
  // One line for `sarbench objectives` (an objective may leave it empty).
  virtual std::string_view description() const { return {}; }
  // Lower is better; the first candidate wins ties.
  virtual double score(const DirectionCandidate& candidate) const = 0;
  // True when the score reads the flight's speed or vehicle (a plan chosen
  // by it is not shared across speeds and vehicles).
  virtual bool reads_flight() const = 0;
};

// Registered objectives in name order; nullptr when unknown.
const DirectionObjective* find_direction_objective(std::string_view name);
std::vector<std::string> direction_objective_names();

// Registers an objective (std::invalid_argument for a taken name). Built-ins
// register from a static DirectionObjectiveRegistrar beside their class:
//
//   // core/coverage/direction_objectives.cpp, or a new file of coverage/
//   const DirectionObjectiveRegistrar<MyObjective> my_objective;
void register_direction_objective(std::unique_ptr<const DirectionObjective> objective);

// The registry (core/params/registry.hpp), for the registrars: every
// built-in has rank 0, so they are listed by name.
struct DirectionObjectiveEntry {
  std::string name;
  std::shared_ptr<const DirectionObjective> objective;
};
Registry<DirectionObjectiveEntry>& direction_objective_registry();

template <class T>
DirectionObjectiveEntry direction_objective_entry() {
  auto objective = std::make_shared<const T>();
  return {std::string(objective->name()), std::move(objective)};
}

template <class T>
struct DirectionObjectiveRegistrar {
  DirectionObjectiveRegistrar() { direction_objective_registry().add_builtin(0, &direction_objective_entry<T>); }
};

}  // namespace sarbench
