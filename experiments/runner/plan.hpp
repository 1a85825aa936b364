#pragma once
// sarbench plan: the sweep axes, the trial count and an estimate of the
// output size, without running any trial.
#include <iosfwd>

#include "experiments/scenario/scenario.hpp"

namespace sarbench {

void print_plan(const Scenario& scenario, std::ostream& out);

}  // namespace sarbench
