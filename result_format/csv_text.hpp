#pragma once
// RFC 4180 CSV text. Numbers use the shortest decimal form that reads back
// to the same double, so files are exact and deterministic.
#include <charconv>
#include <cmath>
#include <string>
#include <type_traits>

namespace sarbench {

// Appends the field, quoted only when it must be (rows are built in place).
void append_csv_field(std::string& out, const std::string& field);
std::string csv_escape(const std::string& field);
std::string format_double(double v);  // shortest round trip; "nan", "inf", "-inf"
double parse_special(const std::string& s);  // "nan", "inf", "-inf"

// Numbers go straight into the line through to_chars: no temporary strings.
template <class T>
void append_number(std::string& line, T v) {
  char buf[32];
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) {
      line += format_double(v);
      return;
    }
    // Whole numbers below 10^5 in magnitude: the shortest form is their
    // digits (scientific is never shorter there), which the integer
    // conversion writes at a fraction of the cost. -0.0 keeps its sign.
    if (v > -1e5 && v < 1e5 && v == static_cast<double>(static_cast<long>(v)) && !(v == 0.0 && std::signbit(v))) {
      const auto res = std::to_chars(buf, buf + sizeof buf, static_cast<long>(v));
      line.append(buf, res.ptr);
      return;
    }
  }
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, res.ptr);
}

// The header line of this build's results.csv (with its newline).
std::string csv_header_line();
// A row's CSV line (with its newline).
class ResultRow;
std::string csv_row_line(const ResultRow& row);

}  // namespace sarbench
