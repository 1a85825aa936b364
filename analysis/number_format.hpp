#pragma once
// Number formatting for analysis output. Exact: the shortest decimal that
// reads back to the same double (machine-readable outputs). Display: four
// significant digits, decimals capped by the column's unit, so tables are
// readable and identical on every platform (no locale, no printf %g).
#include <string>
#include <vector>

namespace sarbench {

std::string exact_number(double v);  // "nan" never: NaN gives ""
std::string display_number(double v, const std::string& column);
// Fixed decimals, e.g. fixed_number(2.345, 1) == "2.3"; NaN gives "".
std::string fixed_number(double v, int decimals);
// The decimals for values of one column printed together (a table's
// column, a metric's statistics): integers as integers; otherwise enough
// that the smallest non-zero value has 3 significant digits (ratios and
// probabilities: unitless, not a count) or 4 (quantities with a unit),
// then more until values that differ (by more than a millionth) print
// differently (at most 12 decimals). So
// 0.06 is "0.0600", not "0.1", and 0.99998 beside 1 is "0.99998" beside
// "1.00000".
int column_decimals(const std::vector<double>& values, const std::string& column);
// "+2.4 %", "-1.0 %".
std::string signed_percent(double percent);

}  // namespace sarbench
