#pragma once
// Published figures from the scenario's `reference` objects, set beside the
// measured median of the trials they describe.
#include <string>
#include <vector>

#include "analysis/report/grouping.hpp"

namespace sarbench {

struct ReferenceComparison {
  std::size_t group = 0;  // index into Section::groups
  std::string source;
  std::string note;
  std::string metric;
  double reference = 0.0;
  std::size_t n = 0;     // successful trials behind `measured`
  double measured;       // median over them (NaN when none)
  double deviation_pct;  // (measured - reference) / reference, NaN when undefined
};

// For every group and every reference group of its experiment's scenario
// whose `match` selects some of the group's rows, one entry per value.
std::vector<ReferenceComparison> reference_comparisons(const Section& section);

}  // namespace sarbench
