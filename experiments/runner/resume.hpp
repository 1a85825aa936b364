#pragma once
// Reading back what an interrupted run left: the manifest must match the
// scenario and sarbench version, and results.csv.partial is cut to its last
// whole, valid row.
#include <cstdint>
#include <functional>
#include <string>

#include "result_format/result_row.hpp"
#include "experiments/runner/shard.hpp"
#include "experiments/scenario/scenario.hpp"

namespace sarbench {

// Checks manifest.json in `dir` against this run; throws InputError naming
// what differs.
void check_resumable(const std::string& dir, const Scenario& scenario, const Shard& shard);

// Truncates a torn last line, validates the rows (column count, trial
// order), cuts anything invalid after the last good row, and calls
// `on_row` for each good row. Returns the number of good rows.
// True when the run stopped before its CSV header was whole (a full disk
// on the header, a kill between the manifest and the first write): the
// partial file is missing, empty or a piece of the header. Such a run has
// no rows; resuming starts its CSV afresh.
bool partial_lacks_header(const std::string& partial_path);

std::uint64_t recover_partial(const std::string& partial_path, const Shard& shard,
                              const std::function<void(const ResultRow&)>& on_row);

}  // namespace sarbench
