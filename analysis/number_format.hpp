#pragma once
// Number formatting for analysis output. Exact: the shortest decimal that
// reads back to the same double (machine-readable outputs). Display: four
// significant digits, decimals capped by the column's unit, so tables are
// readable and identical on every platform (no locale, no printf %g).
#include <string>

namespace sarbench {

std::string exact_number(double v);  // "nan" never: NaN gives ""
std::string display_number(double v, const std::string& column);
// Fixed decimals, e.g. fixed_number(2.345, 1) == "2.3"; NaN gives "".
std::string fixed_number(double v, int decimals);
// "+2.4 %", "-1.0 %".
std::string signed_percent(double percent);

}  // namespace sarbench
