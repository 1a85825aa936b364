#pragma once
// Short labels for the groups of a figure: the algorithm and only the
// values that differ between the figure's groups ("parallel_line,
// vehicles=4"; a swept params entry as its own name=value, numbers at their
// column's precision; a value that follows another one for one, such as a
// camera's GSD with the altitude, left out); prefixed with the experiment when the figure spans
// several. `full` keeps the whole group key for a subtitle or a footnote.
#include <string>
#include <utility>
#include <vector>

#include "analysis/report/grouping.hpp"

namespace sarbench {

struct LabelledGroup {
  std::string label;
  std::string full;
  const Group* group;
};

std::vector<LabelledGroup> label_groups(const std::vector<Section>& sections);

}  // namespace sarbench
