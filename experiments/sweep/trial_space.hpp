#pragma once
// The trial list of a scenario: per experiment, the cartesian product of
// the sweep axes its kind declares, times the seeds. Trials are never
// materialised; a trial index decodes (mixed radix) into one digit per
// axis, which the kind turns into a typed recipe, so 10^7 trials cost nothing.
#include <cstdint>
#include <string>
#include <vector>

#include "experiments/kinds/experiment_kind.hpp"
#include "experiments/scenario/scenario.hpp"

namespace sarbench {

// One named axis of the sweep, for `plan`.
struct SweepAxis {
  std::string experiment;
  SweepAxisInfo info;
};

class TrialSpace {
 public:
  explicit TrialSpace(const Scenario& scenario);

  std::uint64_t size() const { return total_; }
  Trial trial(std::uint64_t index) const;
  std::vector<SweepAxis> axes() const;

 private:
  struct Block {
    const ExperimentSpec* experiment;
    std::uint64_t first;
    std::uint64_t count;
    std::vector<std::uint64_t> radix;  // the kind's axes, then seeds (innermost last)
  };
  std::vector<Block> blocks_;
  std::uint64_t total_ = 0;
};

}  // namespace sarbench
