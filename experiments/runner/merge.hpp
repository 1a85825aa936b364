#pragma once
// sarbench merge: joins the shard directories of one run (same scenario,
// same sarbench version, every shard K/N exactly once, each complete) into
// one results.csv identical to a single run's, streaming, in trial order.
#include <string>
#include <vector>

#include "experiments/runner/runner.hpp"

namespace sarbench {

struct MergeOptions {
  std::vector<std::string> shard_dirs;
  std::string out_dir;
  bool force = false;
  std::string command_line;
};

// Throws InputError for inconsistent, missing or duplicate shards and
// OutputError when the merged result cannot be written. Returns row counts.
RunStats merge_shards(const MergeOptions& options);

}  // namespace sarbench
