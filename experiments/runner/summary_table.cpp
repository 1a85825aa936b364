#include "experiments/runner/summary_table.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <vector>

namespace sarbench {

void SummaryTable::add(const ResultRow& row) {
  auto key = std::make_tuple(row.experiment, row.algorithm, row.region);
  auto [it, inserted] = groups_.try_emplace(key);
  Group& g = it->second;
  if (inserted) g.order = groups_.size();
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

void SummaryTable::print(std::ostream& out) const {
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
