// The built-in best-direction objectives.
#include "core/coverage/direction_objective.hpp"
#include "core/energy/power_model.hpp"
#include "core/geometry/path_metrics.hpp"

namespace sarbench {
namespace {

// The whole flight's time, takeoff to landing (the default).
class FlightTime final : public DirectionObjective {
 public:
  std::string_view name() const override { return "flight_time"; }
  std::string_view description() const override { return "the whole flight's time, takeoff to landing (the default)"; }
  double score(const DirectionCandidate& c) const override { return c.flight().timing.flight_time_s; }
  bool reads_flight() const override { return true; }
};
const DirectionObjectiveRegistrar<FlightTime> flight_time;

// The pattern's turns (each costs a slow-down).
class Turns final : public DirectionObjective {
 public:
  std::string_view name() const override { return "turns"; }
  std::string_view description() const override { return "the pattern's turns (each costs a slow-down)"; }
  double score(const DirectionCandidate& c) const override { return count_turns(c.waypoints()); }
  bool reads_flight() const override { return false; }
};
const DirectionObjectiveRegistrar<Turns> turns;

// The pattern's own length (no home legs).
class PathLength final : public DirectionObjective {
 public:
  std::string_view name() const override { return "path_length"; }
  std::string_view description() const override { return "the pattern's own length (no home legs)"; }
  double score(const DirectionCandidate& c) const override { return path_length(c.waypoints()); }
  bool reads_flight() const override { return false; }
};
const DirectionObjectiveRegistrar<PathLength> path_length_objective;

// The whole flight's energy with the vehicle's power model.
class Energy final : public DirectionObjective {
 public:
  std::string_view name() const override { return "energy"; }
  std::string_view description() const override { return "the whole flight's energy with the vehicle's power model"; }
  double score(const DirectionCandidate& c) const override {
    const FlightConditions& fc = c.conditions();
    return flight_figures(c.flight(), PowerModel(*fc.profile), fc).energy_j();
  }
  bool reads_flight() const override { return true; }
};
const DirectionObjectiveRegistrar<Energy> energy;

}  // namespace
}  // namespace sarbench
