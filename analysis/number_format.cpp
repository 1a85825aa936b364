#include "analysis/number_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "analysis/columns.hpp"

namespace sarbench {

std::string exact_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string fixed_number(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  std::string s(buf, res.ptr);
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0.0"
  return s;
}

std::string display_number(double v, const std::string& column) {
  if (!std::isfinite(v)) return "";
  const std::string unit = column_unit(column);
  int max_decimals = 2;
  if (unit == "ms") max_decimals = 4;
  if (column == "pos" || column == "poa") {
    max_decimals = 4;  // probabilities: SAREnv's scores differ in the third decimal
  } else if (is_count_metric(column) || unit.empty()) {
    if (v == std::round(v)) return fixed_number(v, 0);
    max_decimals = 1;
  }
  const double magnitude = std::abs(v) > 0.0 ? std::floor(std::log10(std::abs(v))) : 0.0;
  int decimals = 3 - static_cast<int>(magnitude);
  if (decimals < 0) decimals = 0;
  if (decimals > max_decimals) decimals = max_decimals;
  return fixed_number(v, decimals);
}

int column_decimals(const std::vector<double>& values, const std::string& column) {
  std::vector<double> v;
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  if (std::all_of(v.begin(), v.end(), [](double x) { return x == std::round(x); })) return 0;
  const int sig = column_unit(column).empty() && !is_count_metric(column) ? 3 : 4;
  int d = 0;
  for (double x : v)
    if (x != 0.0) d = std::max(d, sig - 1 - static_cast<int>(std::floor(std::log10(std::abs(x)))));
  constexpr int kMost = 12;
  d = std::min(d, kMost);
  // Values within a millionth of each other are the same figure (the
  // last bits of a sum): they may print alike.
  std::sort(v.begin(), v.end());
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(std::abs(a), std::abs(b)); };
  v.erase(std::unique(v.begin(), v.end(), same), v.end());
  auto collide = [&](int dd) {
    for (std::size_t i = 1; i < v.size(); ++i)
      if (fixed_number(v[i - 1], dd) == fixed_number(v[i], dd)) return true;
    return false;
  };
  while (d < kMost && collide(d)) ++d;
  return d;
}

std::string signed_percent(double percent) {
  if (!std::isfinite(percent)) return "";
  std::string s = fixed_number(percent, 1);
  if (s[0] != '-') s = "+" + s;
  return s + " %";
}

}  // namespace sarbench
