#include "result_format/artifact_csv.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "result_format/csv_text.hpp"
#include "result_format/results_table.hpp"

namespace sarbench {

namespace {

const std::vector<std::string> kPathHeader = {"x_m", "y_m", "z_m"};
const std::vector<std::string> kTreeHeader = {"x0_m", "y0_m", "z0_m", "x1_m", "y1_m", "z1_m"};
const std::vector<std::string> kCurveHeader = {"time_s", "distance_m", "pos"};

std::string header_line(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out + "\n";
}

void append_point(std::string& out, const Vec3& p) {
  append_number(out, p.x);
  out += ',';
  append_number(out, p.y);
  out += ',';
  append_number(out, p.z);
}

// Rows of numbers under the expected header.
std::vector<std::vector<double>> numbers(const std::string& text, const std::string& file,
                                         const std::vector<std::string>& header) {
  const ResultsTable t = parse_results_csv(text, file);
  if (t.columns != header) throw std::runtime_error(file + ": unexpected header (expected " + header_line(header).substr(0, header_line(header).size() - 1) + ")");
  std::vector<std::vector<double>> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<double> row;
    for (const std::string& s : t.rows[r]) {
      double v = 0.0;
      const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
      if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size())
        throw std::runtime_error(file + ": line " + std::to_string(r + 2) + ": \"" + s + "\" is not a number");
      row.push_back(v);
    }
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace

std::string path_csv(const std::vector<Vec3>& path) {
  std::string out = header_line(kPathHeader);
  for (const Vec3& p : path) {
    append_point(out, p);
    out += '\n';
  }
  return out;
}

std::string tree_csv(const std::vector<std::pair<Vec3, Vec3>>& edges) {
  std::string out = header_line(kTreeHeader);
  for (const auto& [a, b] : edges) {
    append_point(out, a);
    out += ',';
    append_point(out, b);
    out += '\n';
  }
  return out;
}

std::vector<Vec3> parse_path_csv(const std::string& text, const std::string& file) {
  std::vector<Vec3> out;
  for (const auto& v : numbers(text, file, kPathHeader)) out.push_back({v[0], v[1], v[2]});
  return out;
}

std::vector<std::pair<Vec3, Vec3>> parse_tree_csv(const std::string& text, const std::string& file) {
  std::vector<std::pair<Vec3, Vec3>> out;
  for (const auto& v : numbers(text, file, kTreeHeader)) out.push_back({{v[0], v[1], v[2]}, {v[3], v[4], v[5]}});
  return out;
}

std::string curve_csv(const std::vector<std::array<double, 3>>& curve) {
  std::string out = header_line(kCurveHeader);
  for (const auto& c : curve) {
    append_number(out, c[0]);
    out += ',';
    append_number(out, c[1]);
    out += ',';
    append_number(out, c[2]);
    out += '\n';
  }
  return out;
}

std::vector<std::array<double, 3>> parse_curve_csv(const std::string& text, const std::string& file) {
  std::vector<std::array<double, 3>> out;
  for (const auto& v : numbers(text, file, kCurveHeader)) out.push_back({v[0], v[1], v[2]});
  return out;
}

namespace {
const std::vector<std::string> kProgressHeader = {"time_s",    "iterations", "best_cost",       "best_length_m",
                                                  "best_flight_time_s", "tree_nodes", "collision_checks"};

// An empty cell for a figure not known (NaN, or a negative count).
void append_known(std::string& out, double v) {
  if (std::isfinite(v)) append_number(out, v);
}
}  // namespace

std::string progress_csv(const std::vector<ProgressSample>& progress) {
  std::string out = header_line(kProgressHeader);
  for (const ProgressSample& p : progress) {
    append_number(out, p.time_s);
    out += ',' + std::to_string(p.iterations) + ',';
    append_known(out, p.best_cost);
    out += ',';
    append_known(out, p.best_length_m);
    out += ',';
    append_known(out, p.best_flight_time_s);
    out += ',';
    if (p.tree_nodes >= 0) out += std::to_string(p.tree_nodes);
    out += ',' + std::to_string(p.collision_checks) + '\n';
  }
  return out;
}

std::vector<ProgressSample> parse_progress_csv(const std::string& text, const std::string& file) {
  const ResultsTable t = parse_results_csv(text, file);
  if (t.columns != kProgressHeader)
    throw std::runtime_error(file + ": unexpected header (expected " +
                             header_line(kProgressHeader).substr(0, header_line(kProgressHeader).size() - 1) + ")");
  std::vector<ProgressSample> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    double v[7];
    for (std::size_t c = 0; c < 7; ++c) {
      const std::string& s = t.rows[r][c];
      v[c] = std::numeric_limits<double>::quiet_NaN();
      if (s.empty() && (c >= 2 && c <= 5)) continue;
      const auto res = std::from_chars(s.data(), s.data() + s.size(), v[c]);
      if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size())
        throw std::runtime_error(file + ": line " + std::to_string(r + 2) + ": \"" + s + "\" is not a number");
    }
    out.push_back({v[0], static_cast<std::int64_t>(v[1]), v[2], v[3], v[4],
                   std::isfinite(v[5]) ? static_cast<std::int64_t>(v[5]) : -1, static_cast<std::int64_t>(v[6])});
  }
  return out;
}

}  // namespace sarbench
