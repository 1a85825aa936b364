#pragma once
// Short labels for the groups of a figure: the algorithm alone when that
// tells the groups apart, the full group label otherwise; prefixed with the
// experiment when the figure spans several.
#include <string>
#include <utility>
#include <vector>

#include "analysis/report/grouping.hpp"

namespace sarbench {

struct LabelledGroup {
  std::string label;
  const Group* group;
};

std::vector<LabelledGroup> label_groups(const std::vector<Section>& sections);

}  // namespace sarbench
