#pragma once
// The per-trial artifact files of a results directory: a path (x_m,y_m,z_m,
// one waypoint a line) and a tree (x0_m,...,z1_m, parent then child).
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/planners/planner.hpp"

namespace sarbench {

std::string path_csv(const std::vector<Vec3>& path);
std::string tree_csv(const std::vector<std::pair<Vec3, Vec3>>& edges);
// A POS curve: time_s,distance_m,pos, one point a line.
std::string curve_csv(const std::vector<std::array<double, 3>>& curve);
std::vector<std::array<double, 3>> parse_curve_csv(const std::string& text, const std::string& file);

// An optimising reach run's progress curve: time_s, iterations, best_cost,
// best_length_m, best_flight_time_s, tree_nodes, collision_checks, one
// sample a line; a figure not known (no path yet, no tree size) is empty.
std::string progress_csv(const std::vector<ProgressSample>& progress);
std::vector<ProgressSample> parse_progress_csv(const std::string& text, const std::string& file);

// Throw std::runtime_error naming `file` and the line on a wrong header or
// a cell that is not a number.
std::vector<Vec3> parse_path_csv(const std::string& text, const std::string& file);
std::vector<std::pair<Vec3, Vec3>> parse_tree_csv(const std::string& text, const std::string& file);

}  // namespace sarbench
