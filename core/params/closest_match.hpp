#pragma once
// "Did you mean": the candidate nearest a mistyped name by edit distance,
// for every message about an unknown name (scenario keys, parameters,
// columns).
#include <string>
#include <string_view>
#include <vector>

namespace sarbench {

// Closest candidate by edit distance, or empty if none is close (at most a
// third of the word wrong, and at least 2 edits allowed).
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace sarbench
