#include "experiments/sinks/csv_writer.hpp"

#include <charconv>
#include <cmath>

namespace sarbench {

const std::vector<std::string>& result_columns() {
  static const std::vector<std::string> columns = {
      "experiment", "trial", "seed", "kind", "algorithm", "region", "length_m", "breadth_m", "sweep_width_m",
      "altitude_m", "speed_m_s", "status", "error", "iterations", "waypoints", "path_length_m", "turns",
      "mission_time_s", "rtl_time_s", "flight_time_s", "plan_time_ms",
      // Beyond the fixed format:
      "seed_index", "profile", "home", "params", "tree_nodes", "collision_checks", "walk_length_m",
      "min_clearance_m"};
  return columns;
}

bool is_timing_column(const std::string& name) { return name == "plan_time_ms"; }

void append_csv_field(std::string& out, const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) {
    out += field;
    return;
  }
  out += '"';
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
}

std::string csv_escape(const std::string& field) {
  std::string out;
  append_csv_field(out, field);
  return out;
}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

namespace {
// Numbers go straight into the line through to_chars: no temporary strings.
template <class T>
void append_number(std::string& line, T v) {
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(v)) {
      line += format_double(v);
      return;
    }
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, res.ptr);
}
template <class T>
void put(std::string& line, const std::optional<T>& v) {
  line += ',';
  if (v) append_number(line, *v);
}
void put(std::string& line, const std::string& s) {
  line += ',';
  append_csv_field(line, s);
}
}  // namespace

std::string csv_header_line() {
  std::string line;
  for (const std::string& c : result_columns()) {
    if (!line.empty()) line += ',';
    line += c;
  }
  return line + "\n";
}

std::string csv_row_line(const ResultRow& r) {
  std::string line;
  line.reserve(256);
  append_csv_field(line, r.experiment);
  line += ',';
  append_number(line, r.trial);
  line += ',';
  append_number(line, r.seed);
  put(line, r.kind);
  put(line, r.algorithm);
  put(line, r.region);
  put(line, r.length_m);
  put(line, r.breadth_m);
  put(line, r.sweep_width_m);
  put(line, r.altitude_m);
  put(line, r.speed_m_s);
  put(line, r.status);
  put(line, r.error);
  put(line, r.iterations);
  put(line, r.waypoints);
  put(line, r.path_length_m);
  put(line, r.turns);
  put(line, r.mission_time_s);
  put(line, r.rtl_time_s);
  put(line, r.flight_time_s);
  put(line, std::optional<double>(r.plan_time_ms));
  line += ',';
  append_number(line, r.seed_index);
  put(line, r.profile);
  put(line, r.home);
  put(line, r.params);
  put(line, r.tree_nodes);
  put(line, r.collision_checks);
  put(line, r.walk_length_m);
  put(line, r.min_clearance_m);
  line += '\n';
  return line;
}

std::string tree_csv(const std::vector<std::pair<Vec3, Vec3>>& edges) {
  std::string out = "x0_m,y0_m,z0_m,x1_m,y1_m,z1_m\n";
  for (const auto& [a, b] : edges)
    out += format_double(a.x) + ',' + format_double(a.y) + ',' + format_double(a.z) + ',' + format_double(b.x) + ',' +
           format_double(b.y) + ',' + format_double(b.z) + '\n';
  return out;
}

std::string path_csv(const std::vector<Vec3>& path) {
  std::string out = "x_m,y_m,z_m\n";
  for (const Vec3& p : path) out += format_double(p.x) + ',' + format_double(p.y) + ',' + format_double(p.z) + '\n';
  return out;
}

}  // namespace sarbench
