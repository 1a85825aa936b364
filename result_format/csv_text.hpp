#pragma once
// RFC 4180 CSV text. Numbers use the shortest decimal form that reads back
// to the same double, so files are exact and deterministic.
#include <charconv>
#include <cstddef>
#include <cmath>
#include <string>
#include <type_traits>

#include "result_format/shortest_double.hpp"

namespace sarbench {

// Appends the field, quoted only when it must be (rows are built in place).
void append_csv_field(std::string& out, const std::string& field);
// The same at `at`, which has room for 2 x size + 2; returns its end.
char* write_csv_field(char* at, const std::string& field);
std::string csv_escape(const std::string& field);
double parse_special(const std::string& s);  // "nan", "inf", "-inf"

// Writes the number at `at` (room for kMaxNumberChars) and returns its end.
inline constexpr std::size_t kMaxNumberChars = static_cast<std::size_t>(kShortestRoom);
template <class T>
char* write_number(char* at, T v) {
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) {
      const char* s = std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
      while (*s) *at++ = *s++;
      return at;
    }
    // Whole numbers below 10^5 in magnitude: the shortest form is their
    // digits (scientific is never shorter there), which the integer
    // conversion writes at a fraction of the cost. -0.0 keeps its sign.
    if (v > -1e5 && v < 1e5 && v == static_cast<double>(static_cast<long>(v)) && !(v == 0.0 && std::signbit(v)))
      return std::to_chars(at, at + kMaxNumberChars, static_cast<long>(v)).ptr;
    if constexpr (std::is_same_v<T, double>) return write_shortest(at, v);
    else return std::to_chars(at, at + kMaxNumberChars, v).ptr;
  } else {
    return std::to_chars(at, at + kMaxNumberChars, v).ptr;
  }
}

// Numbers go straight into the line: no temporary strings.
template <class T>
void append_number(std::string& line, T v) {
  char buf[kMaxNumberChars];
  line.append(buf, write_number(buf, v));
}

// The header line of this build's results.csv (with its newline).
std::string csv_header_line();
// A row's CSV line (with its newline).
class ResultRow;
std::string csv_row_line(const ResultRow& row);

}  // namespace sarbench
