#pragma once
#include "experiments/runner/result_row.hpp"
#include "experiments/sweep/trial_space.hpp"

namespace sarbench {

// Runs one trial; never throws: a failure becomes a row with status "error".
ResultRow run_trial(const Trial& trial, bool keep_path, bool keep_tree = false);

}  // namespace sarbench
