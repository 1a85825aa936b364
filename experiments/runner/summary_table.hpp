#pragma once
// The compact table `sarbench run` prints when it finishes: per kind, one
// line per group, its metrics averaged (or as median and interquartile
// range) over the ok trials. A group is the kind's SummaryStyle columns
// and every other parameter column (a swept sweep width, speed, vehicle,
// fleet, ...): nothing swept is averaged over; the extra columns are
// printed only where they vary. Accumulates as
// rows stream past, so memory stays bounded whatever the trial count.
#include <cstdint>
#include <deque>
#include <iosfwd>
#include <map>
#include <unordered_map>
#include <string>
#include <vector>

#include "experiments/kinds/experiment_kind.hpp"
#include "result_format/result_row.hpp"

namespace sarbench {

class SummaryTable {
 public:
  explicit SummaryTable(const Scenario& scenario);
  void add(const ResultRow& row);
  void print(std::ostream& out) const;

 private:
  // Values of a median group are kept, at most kKeep per metric (then a
  // seeded reservoir).
  static constexpr std::size_t kKeep = 100000;
  struct Metric {
    double sum = 0.0;
    std::uint64_t n = 0;
    bool whole = true;  // every value a whole number
    std::vector<double> kept;
    std::uint64_t seen = 0;
    void add(double v, bool keep);
  };
  struct Group {
    std::vector<std::string> key;  // one cell per Section::key column (key_cell)
    std::uint64_t trials = 0, ok = 0;
    std::vector<Metric> metrics;
    std::size_t next_same_hash = SIZE_MAX;  // the next group whose key has this one's hash
  };
  struct Section {
    std::string kind;
    SummaryStyle style;
    std::vector<Column> key;  // style.group_by, then the other parameter columns
    std::deque<Group> groups;  // in the order their first rows came
    // The first group of each key hash, so a row finds its group without
    // building its key (a sweep of thousands of distinct trials).
    std::unordered_map<std::uint64_t, std::size_t> first_with_hash;
  };
  std::vector<Section> sections_;       // one per kind present in the scenario
  std::map<std::string, std::size_t> by_kind_;
  Section* last_section_ = nullptr;
  // Lines printed per section; the rest is counted (report lists them).
  static constexpr std::size_t kMaxLines = 60;
  void print_section(const Section& s, std::ostream& out) const;
};

}  // namespace sarbench
