#include "experiments/runner/shard.hpp"

#include <charconv>

#include "experiments/scenario/input_error.hpp"

namespace sarbench {

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  auto number = [&](std::string_view part, std::uint64_t& out) {
    auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && ptr == part.data() + part.size() && !part.empty();
  };
  const std::string_view all(text);
  if (slash == std::string::npos || !number(all.substr(0, slash), s.index) || !number(all.substr(slash + 1), s.count) ||
      s.count == 0 || s.index == 0 || s.index > s.count)
    throw InputError("--shard", "", "expected K/N with 1 <= K <= N, got \"" + text + "\"");
  return s;
}

}  // namespace sarbench
