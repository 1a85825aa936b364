#include "analysis/report/group_summary.hpp"

#include <algorithm>
#include <limits>

#include "core/random/fnv1a.hpp"

namespace sarbench {

StatusCounts count_statuses(const std::vector<RowRef>& rows) {
  StatusCounts c;
  for (const RowRef& r : rows) {
    ++c.total;
    const std::string& s = r.cell("status");
    if (s == "ok")
      ++c.ok;
    else if (s == "failed")
      ++c.failed;
    else if (s == "timeout")
      ++c.timeout;
    else {
      ++c.error;  // "error", "crash", "memory" and anything unexpected: counted, never dropped
      if (s == "crash") ++c.crash;
      else if (s == "memory") ++c.memory;
    }
  }
  return c;
}

std::vector<double> ok_values(const std::vector<RowRef>& rows, const std::string& metric) {
  std::vector<double> v;
  for (const RowRef& r : rows)
    if (r.cell("status") == "ok")
      if (const auto x = r.number(metric)) v.push_back(*x);
  return v;
}

MetricSummary summarise_metric(const std::vector<double>& values, const std::string& metric, std::uint64_t seed) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  MetricSummary m{metric, values.size(), nan, nan, nan, nan, nan, nan, nan, {nan, nan}};
  if (values.empty()) return m;
  m.median = median(values);
  m.q1 = quantile(values, 0.25);
  m.q3 = quantile(values, 0.75);
  m.mean = mean(values);
  m.sd = standard_deviation(values);
  m.min = *std::min_element(values.begin(), values.end());
  m.max = *std::max_element(values.begin(), values.end());
  m.ci95 = bootstrap_median_ci(values, 0.95, seed);
  return m;
}

std::uint64_t group_seed(const Section& section, const Group& group, const std::string& metric) {
  std::string identity = section.experiment;
  for (std::size_t i = 0; i < section.by.size(); ++i) identity += '\x1f' + section.by[i] + '=' + group.key[i];
  identity += '\x1f' + metric;
  return fnv1a(identity);
}

GroupSummary summarise_group(const Section& section, const Group& group, const std::vector<std::string>& metrics) {
  GroupSummary s;
  s.counts = count_statuses(group.rows);
  for (const std::string& m : metrics)
    s.metrics.push_back(summarise_metric(ok_values(group.rows, m), m, group_seed(section, group, m)));
  return s;
}

}  // namespace sarbench
