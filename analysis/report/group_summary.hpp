#pragma once
// Per-group statistics: trial counts by status (nothing is dropped) and, per
// metric, the distribution over the successful trials.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/report/grouping.hpp"
#include "analysis/statistics.hpp"

namespace sarbench {

struct StatusCounts {
  std::size_t total = 0, ok = 0, failed = 0, timeout = 0, error = 0;
  // Of `error`: trials whose worker process died (crash) or that exceeded
  // memory_limit_mb (memory); tables count them as errors, JSON also apart.
  std::size_t crash = 0, memory = 0;
  double success_rate() const { return total ? static_cast<double>(ok) / static_cast<double>(total) : 0.0; }
};

struct MetricSummary {
  std::string metric;
  std::size_t n = 0;  // successful trials with a value
  double median, q1, q3, mean, sd, min, max;
  Interval ci95;  // bootstrap of the median
};

struct GroupSummary {
  StatusCounts counts;
  std::vector<MetricSummary> metrics;  // in the order asked for
};

StatusCounts count_statuses(const std::vector<RowRef>& rows);
// The metric's values over the rows with status ok.
std::vector<double> ok_values(const std::vector<RowRef>& rows, const std::string& metric);
// `seed` makes the bootstrap reproducible; derive it from the group identity.
MetricSummary summarise_metric(const std::vector<double>& values, const std::string& metric, std::uint64_t seed);
GroupSummary summarise_group(const Section& section, const Group& group, const std::vector<std::string>& metrics);

// The bootstrap seed of a group and metric: FNV-1a of their names and values.
std::uint64_t group_seed(const Section& section, const Group& group, const std::string& metric);

}  // namespace sarbench
