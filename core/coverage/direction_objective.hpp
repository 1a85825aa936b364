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
// register from a static DirectionObjectiveRegistrar beside their class.
void register_direction_objective(std::unique_ptr<const DirectionObjective> objective);

template <class T>
struct DirectionObjectiveRegistrar {
  DirectionObjectiveRegistrar() { register_direction_objective(std::make_unique<const T>()); }
};

}  // namespace sarbench
