#pragma once
// RFC 4180 CSV output of result rows. Numbers use the shortest decimal form
// that reads back to the same double, so files are exact and deterministic.
#include <string>
#include <vector>

#include "experiments/runner/result_row.hpp"

namespace sarbench {

std::string csv_escape(const std::string& field);
// Appends the field, quoted only when it must be (a row is built in place).
void append_csv_field(std::string& out, const std::string& field);
std::string format_double(double v);
std::string csv_header_line();
std::string csv_row_line(const ResultRow& row);
// x_m,y_m,z_m, one waypoint a line.
std::string path_csv(const std::vector<Vec3>& path);
// One tree edge a line: parent then child.
std::string tree_csv(const std::vector<std::pair<Vec3, Vec3>>& edges);

}  // namespace sarbench
