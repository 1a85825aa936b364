#pragma once
#include "experiments/kinds/experiment_kind.hpp"
#include "result_format/result_row.hpp"

namespace sarbench {

// The identity and parameter columns of a trial's row.
void fill_identity(const Trial& trial, ResultRow& row);

// Runs one trial through its kind; never throws: a failure becomes a row
// with status "error" (std::bad_alloc: "memory").
ResultRow run_trial(const Trial& trial, const RunFlags& flags);
// The same into `row`, which is reset first (a reused row keeps the
// capacity of its strings).
void run_trial(const Trial& trial, const RunFlags& flags, ResultRow& row);

}  // namespace sarbench
