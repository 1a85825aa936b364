#pragma once
// FNV-1a 64-bit hash of a string: names and labels enter trial seeds and
// report bootstrap seeds through it, identically on every platform.
#include <cstdint>
#include <string_view>

namespace sarbench {

constexpr std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace sarbench
