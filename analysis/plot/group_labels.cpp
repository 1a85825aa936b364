#include "analysis/plot/group_labels.hpp"

#include <set>

namespace sarbench {

std::vector<LabelledGroup> label_groups(const std::vector<Section>& sections) {
  std::vector<LabelledGroup> out;
  std::set<std::string> firsts;
  std::size_t count = 0;
  for (const Section& s : sections)
    for (const Group& g : s.groups) {
      firsts.insert(s.experiment + "\x1f" + (g.key.empty() ? "" : g.key.front()));
      ++count;
    }
  const bool short_labels = firsts.size() == count;
  for (const Section& s : sections)
    for (const Group& g : s.groups) {
      std::string label = short_labels && !g.key.empty() ? g.key.front() : group_label(s, g);
      if (sections.size() > 1 && !s.experiment.empty()) label = s.experiment + ": " + label;
      out.push_back({label, &g});
    }
  return out;
}

}  // namespace sarbench
