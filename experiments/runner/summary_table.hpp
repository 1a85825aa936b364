#pragma once
// The compact table `sarbench run` prints when it finishes: one line per
// (experiment, algorithm, region), metrics averaged over the ok trials.
// Accumulates as rows stream past, so memory does not grow with trials.
#include <iosfwd>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "experiments/runner/result_row.hpp"

namespace sarbench {

class SummaryTable {
 public:
  void add(const ResultRow& row);
  void print(std::ostream& out) const;

 private:
  struct Stat {
    double sum = 0.0;
    std::uint64_t n = 0;
    void add(double v) { sum += v, ++n; }
    double mean() const { return n ? sum / static_cast<double>(n) : 0.0; }
  };
  struct Group {
    std::uint64_t order = 0;
    std::uint64_t trials = 0, ok = 0;
    Stat waypoints, turns, length, mission, rtl, flight;
  };
  std::map<std::tuple<std::string, std::string, std::string>, Group> groups_;
  std::pair<const std::tuple<std::string, std::string, std::string>, Group>* last_ = nullptr;

  // Reach groups (experiment, planner, swept parameters): distributions, so
  // the values are kept, at most kKeep per metric (then a seeded reservoir).
  static constexpr std::size_t kKeep = 100000;
  struct Sample {
    std::vector<double> values;
    std::uint64_t seen = 0;
    void add(double v);
  };
  struct ReachGroup {
    std::uint64_t order = 0;
    std::uint64_t trials = 0, ok = 0;
    Sample iterations, length, turns, flight;
  };
  std::map<std::tuple<std::string, std::string, std::string>, ReachGroup> reach_;
  void print_reach(std::ostream& out) const;
};

}  // namespace sarbench
