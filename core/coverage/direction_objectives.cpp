// The built-in best-direction objectives: each one scoring function of a
// candidate, registered beside it.
#include "core/coverage/direction_objective.hpp"
#include "core/energy/power_model.hpp"
#include "core/geometry/path_metrics.hpp"

namespace sarbench {
namespace {

class ScoredBy : public DirectionObjective {
 public:
  using Score = double (*)(const DirectionCandidate&);
  ScoredBy(std::string_view name, std::string_view description, bool reads_flight, Score score)
      : name_(name), description_(description), reads_flight_(reads_flight), score_(score) {}
  std::string_view name() const override { return name_; }
  std::string_view description() const override { return description_; }
  double score(const DirectionCandidate& c) const override { return score_(c); }
  bool reads_flight() const override { return reads_flight_; }

 private:
  std::string_view name_, description_;
  bool reads_flight_;
  Score score_;
};

struct FlightTime final : ScoredBy {
  FlightTime()
      : ScoredBy("flight_time", "the whole flight's time, takeoff to landing (the default)", true,
                 [](const DirectionCandidate& c) { return c.flight().timing.flight_time_s; }) {}
};
const DirectionObjectiveRegistrar<FlightTime> flight_time;

struct Turns final : ScoredBy {
  Turns()
      : ScoredBy("turns", "the pattern's turns (each costs a slow-down)", false,
                 [](const DirectionCandidate& c) { return static_cast<double>(count_turns(c.waypoints())); }) {}
};
const DirectionObjectiveRegistrar<Turns> turns;

struct PathLength final : ScoredBy {
  PathLength()
      : ScoredBy("path_length", "the pattern's own length (no home legs)", false,
                 [](const DirectionCandidate& c) { return path_length(c.waypoints()); }) {}
};
const DirectionObjectiveRegistrar<PathLength> path_length_objective;

double flight_energy_j(const DirectionCandidate& c) {
  const FlightConditions& fc = c.conditions();
  return flight_figures(c.flight(), PowerModel(*fc.profile, fc.wind), fc).energy_j();
}
struct Energy final : ScoredBy {
  Energy() : ScoredBy("energy", "the whole flight's energy with the vehicle's power model", true, flight_energy_j) {}
};
const DirectionObjectiveRegistrar<Energy> energy;

}  // namespace
}  // namespace sarbench
