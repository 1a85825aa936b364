#include "experiments/runner/summary_table.hpp"

#include <algorithm>
#include <cmath>

#include "core/random/rng.hpp"
#include <cstdio>
#include <ostream>
#include <vector>

namespace sarbench {

void SummaryTable::Sample::add(double v) {
  ++seen;
  if (values.size() < kKeep) {
    values.push_back(v);
    return;
  }
  // Reservoir sampling with a fixed generator: deterministic for a given row order.
  std::uint64_t state = seen;
  const std::uint64_t j = splitmix64(state) % seen;
  if (j < kKeep) values[j] = v;
}

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}
std::string median_iqr(const std::vector<double>& v, int decimals) {
  if (v.empty()) return "-";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f [%.*f, %.*f]", decimals, quantile(v, 0.5), decimals, quantile(v, 0.25),
                decimals, quantile(v, 0.75));
  return buf;
}
}  // namespace

void SummaryTable::add(const ResultRow& row) {
  if (row.kind == "reach") {
    auto [it, inserted] = reach_.try_emplace(std::make_tuple(row.experiment, row.algorithm, row.params));
    ReachGroup& g = it->second;
    if (inserted) g.order = reach_.size();
    ++g.trials;
    if (row.status != "ok") return;
    ++g.ok;
    if (row.iterations) g.iterations.add(static_cast<double>(*row.iterations));
    if (row.path_length_m) g.length.add(*row.path_length_m);
    if (row.turns) g.turns.add(static_cast<double>(*row.turns));
    if (row.flight_time_s) g.flight.add(*row.flight_time_s);
    return;
  }
  // Rows of a group usually come in runs: skip the map lookup (and the key
  // strings) while the group stays the same.
  if (!last_ || std::get<0>(last_->first) != row.experiment || std::get<1>(last_->first) != row.algorithm ||
      std::get<2>(last_->first) != row.region) {
    auto [it, inserted] = groups_.try_emplace(std::make_tuple(row.experiment, row.algorithm, row.region));
    if (inserted) it->second.order = groups_.size();
    last_ = &*it;
  }
  Group& g = last_->second;
  ++g.trials;
  if (row.status != "ok") return;
  ++g.ok;
  if (row.waypoints) g.waypoints.add(static_cast<double>(*row.waypoints));
  if (row.turns) g.turns.add(static_cast<double>(*row.turns));
  if (row.path_length_m) g.length.add(*row.path_length_m);
  if (row.mission_time_s) g.mission.add(*row.mission_time_s);
  if (row.rtl_time_s) g.rtl.add(*row.rtl_time_s);
  if (row.flight_time_s) g.flight.add(*row.flight_time_s);
}

void SummaryTable::print_reach(std::ostream& out) const {
  std::vector<std::pair<const std::tuple<std::string, std::string, std::string>*, const ReachGroup*>> rows;
  for (const auto& [k, g] : reach_) rows.emplace_back(&k, &g);
  std::sort(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.second->order < b.second->order; });
  std::size_t we = 10, wa = 7, wp = 6;
  for (auto& [k, g] : rows) {
    we = std::max(we, std::get<0>(*k).size());
    wa = std::max(wa, std::get<1>(*k).size());
    wp = std::max(wp, std::get<2>(*k).size());
  }
  char buf[768];
  std::snprintf(buf, sizeof buf, "%-*s  %-*s  %-*s  %6s  %8s  %-26s  %-26s  %-20s  %-26s\n", int(we), "experiment",
                int(wa), "planner", int(wp), "params", "trials", "success", "iterations median [IQR]",
                "path_length_m median [IQR]", "turns median [IQR]", "flight_time_s median [IQR]");
  out << buf;
  for (auto& [k, g] : rows) {
    const double rate = g->trials ? 100.0 * static_cast<double>(g->ok) / static_cast<double>(g->trials) : 0.0;
    char success[16];
    std::snprintf(success, sizeof success, "%.0f %%", rate);
    std::snprintf(buf, sizeof buf, "%-*s  %-*s  %-*s  %6llu  %8s  %-26s  %-26s  %-20s  %-26s\n", int(we),
                  std::get<0>(*k).c_str(), int(wa), std::get<1>(*k).c_str(), int(wp),
                  std::get<2>(*k).empty() ? "-" : std::get<2>(*k).c_str(), static_cast<unsigned long long>(g->trials),
                  success, median_iqr(g->iterations.values, 0).c_str(), median_iqr(g->length.values, 1).c_str(),
                  median_iqr(g->turns.values, 0).c_str(), median_iqr(g->flight.values, 1).c_str());
    out << buf;
  }
  out << "(medians and interquartile ranges over the successful trials)\n";
}

void SummaryTable::print(std::ostream& out) const {
  if (!reach_.empty()) {
    print_reach(out);
    if (groups_.empty()) return;
    out << "\n";
  }
  if (groups_.empty()) return;
  std::vector<std::pair<const std::tuple<std::string, std::string, std::string>*, const Group*>> rows;
  for (const auto& [k, g] : groups_) rows.emplace_back(&k, &g);
  std::sort(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.second->order < b.second->order; });
  std::size_t we = 10, wa = 9, wr = 6;
  for (auto& [k, g] : rows) {
    we = std::max(we, std::get<0>(*k).size());
    wa = std::max(wa, std::get<1>(*k).size());
    wr = std::max(wr, std::get<2>(*k).size());
  }
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-*s  %-*s  %-*s  %7s  %7s  %9s  %6s  %13s  %14s  %10s  %13s\n", int(we), "experiment",
                int(wa), "algorithm", int(wr), "region", "trials", "ok", "waypoints", "turns", "path_length_m",
                "mission_time_s", "rtl_time_s", "flight_time_s");
  out << buf;
  for (auto& [k, g] : rows) {
    std::snprintf(buf, sizeof buf, "%-*s  %-*s  %-*s  %7llu  %7llu  %9.1f  %6.1f  %13.1f  %14.1f  %10.1f  %13.1f\n",
                  int(we), std::get<0>(*k).c_str(), int(wa), std::get<1>(*k).c_str(), int(wr),
                  std::get<2>(*k).c_str(), static_cast<unsigned long long>(g->trials),
                  static_cast<unsigned long long>(g->ok), g->waypoints.mean(), g->turns.mean(), g->length.mean(),
                  g->mission.mean(), g->rtl.mean(), g->flight.mean());
    out << buf;
  }
  if (std::any_of(rows.begin(), rows.end(), [](auto& r) { return r.second->trials > 1; }))
    out << "(metrics are means over the ok trials of each group)\n";
}

}  // namespace sarbench
