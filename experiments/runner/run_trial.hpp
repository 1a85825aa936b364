#pragma once
#include "experiments/runner/result_row.hpp"
#include "experiments/sweep/trial_space.hpp"

namespace sarbench {

// The identity columns of a trial's row (names, seed, parameters).
void fill_identity(const Trial& trial, ResultRow& row);

// Runs one trial; never throws: a failure becomes a row with status "error".
ResultRow run_trial(const Trial& trial, bool keep_path, bool keep_tree = false);

}  // namespace sarbench
