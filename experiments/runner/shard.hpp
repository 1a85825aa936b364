#pragma once
// --shard K/N: the K-th (1-based) of N deterministic slices of the trial
// set, trial i belonging to shard (i mod N) + 1. Round-robin slices spread
// every region of the parameter space over all shards, so they take about
// equally long.
#include <cstdint>
#include <string>

namespace sarbench {

struct Shard {
  std::uint64_t index = 1;  // K, 1-based
  std::uint64_t count = 1;  // N

  // Trials of this shard among `total`, and the global index of the j-th one.
  std::uint64_t size(std::uint64_t total) const {
    return total >= index ? (total - index) / count + 1 : 0;
  }
  std::uint64_t global(std::uint64_t j) const { return (index - 1) + j * count; }
  bool whole() const { return count == 1; }
  std::string label() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// Parses "K/N"; throws InputError on anything else.
Shard parse_shard(const std::string& text);

}  // namespace sarbench
