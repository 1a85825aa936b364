#include "result_format/shortest_double.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

namespace sarbench {

namespace {

constexpr std::uint64_t kPow10[20] = {1ULL,
                                      10ULL,
                                      100ULL,
                                      1000ULL,
                                      10000ULL,
                                      100000ULL,
                                      1000000ULL,
                                      10000000ULL,
                                      100000000ULL,
                                      1000000000ULL,
                                      10000000000ULL,
                                      100000000000ULL,
                                      1000000000000ULL,
                                      10000000000000ULL,
                                      100000000000000ULL,
                                      1000000000000000ULL,
                                      10000000000000000ULL,
                                      100000000000000000ULL,
                                      1000000000000000000ULL,
                                      10000000000000000000ULL};

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "4041424344454647484950515253545556575859606162636465666768697071727374757677787980"
    "81828384858687888990919293949596979899";

int digit_count(std::uint64_t s) {  // s > 0
  const int t = (std::bit_width(s) * 1233) >> 12;  // floor(log10) or one less
  return t + (s >= kPow10[t]);
}

// Eight digits of v < 10^8 at `out`, with leading zeros, two at a time
// (the divisions by constants are multiplications).
void put8(char* out, std::uint32_t v) {
  const std::uint32_t a = v / 10000, b = v % 10000;
  std::memcpy(out, kPairs + 2 * (a / 100), 2);
  std::memcpy(out + 2, kPairs + 2 * (a % 100), 2);
  std::memcpy(out + 4, kPairs + 2 * (b / 100), 2);
  std::memcpy(out + 6, kPairs + 2 * (b % 100), 2);
}

// Seventeen digits of s < 10^17 (a double's shortest significand) at `out`,
// with leading zeros.
void put17(char* out, std::uint64_t s) {
  const auto hi = static_cast<std::uint32_t>(s / 100000000);
  const auto lo = static_cast<std::uint32_t>(s - std::uint64_t{hi} * 100000000);
  out[0] = static_cast<char>('0' + hi / 100000000);
  put8(out + 1, hi % 100000000);
  put8(out + 9, lo);
}

}  // namespace

char* write_shortest(char* at, double v) {
  // Zero, non-finite values and integers from 2^53 (where fixed form has
  // zeros past the shortest digits) stay with the standard library; none is
  // common in results.
  if (!std::isfinite(v) || v == 0.0 || std::abs(v) >= 9007199254740992.0) return std::to_chars(at, at + 32, v).ptr;
  // v = s x 10^e with s the fewest digits that read back to v, and among
  // those the closest (ties to even), as the standard asks of to_chars.
  const auto dec = fmt::detail::dragonbox::to_decimal(std::abs(v));
  const std::uint64_t s = dec.significand;
  const int e = dec.exponent;
  const int n = digit_count(s);
  const int point = e + n - 1;  // the exponent in scientific form
  const int abs_point = point < 0 ? -point : point;
  const int scientific_len = n + (n > 1 ? 1 : 0) + 2 + (abs_point >= 100 ? 3 : 2);
  const int fixed_len = e >= 0 ? n + e : point >= 0 ? n + 1 : n + 1 - point;
  if (e > 0 && fixed_len <= scientific_len) return std::to_chars(at, at + 32, v).ptr;
  // The digits right-aligned in 17 places, with slack after them: every
  // copy below has a constant size (inlined, no library call) and may carry
  // digits past the ones it needs, which later stores overwrite or the
  // returned end leaves out. Writes stay within 34 characters of `at`.
  char buf[40];
  put17(buf, s);
  const char* d = buf + 17 - n;
  if (v < 0) *at++ = '-';
  if (fixed_len <= scientific_len) {
    if (e == 0) {  // an integer
      std::memcpy(at, d, 17);
      return at + n;
    }
    if (point >= 0) {  // digits, point, digits
      const int whole = point + 1;  // 1 to n - 1
      std::memcpy(at, d, 16);
      at[whole] = '.';
      std::memcpy(at + whole + 1, d + whole, 16);
      return at + n + 1;
    }
    // 0.ddd to 0.000ddd (a fourth zero makes scientific the shorter)
    std::memcpy(at, "0.000", 5);
    at += 1 - point;
    std::memcpy(at, d, 17);
    return at + n;
  }
  at[0] = d[0];  // d.ddde+XX
  at[1] = '.';
  std::memcpy(at + 2, d + 1, 16);
  at += n > 1 ? n + 1 : 1;
  *at++ = 'e';
  *at++ = point < 0 ? '-' : '+';
  if (abs_point >= 100) *at++ = static_cast<char>('0' + abs_point / 100);
  std::memcpy(at, kPairs + 2 * (abs_point % 100), 2);
  return at + 2;
}

}  // namespace sarbench
