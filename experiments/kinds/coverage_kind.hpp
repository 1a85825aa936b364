#pragma once
// Coverage experiments: regions x sweep widths x altitudes x speeds x
// vehicle x pattern configurations x seeds. A trial generates its pattern,
// times it with the kinematic model and measures the swept coverage.
#include <memory>
#include <string>

#include "core/coverage/pattern_registry.hpp"
#include "core/region/region.hpp"
#include "experiments/kinds/experiment_kind.hpp"

namespace sarbench {

// One region of the sweep (one length x breadth of a `regions` entry).
struct CoverageRegion {
  std::string name;
  Region shape;
  Vec2 home;
  std::string home_label;  // "A".."D", "centre" or "(x,y)"
  double length_m = 0.0, breadth_m = 0.0;
};

struct CoverageRecipe final : TrialRecipe {
  std::shared_ptr<const CoverageRegion> region;
  double sweep_width_m = 0.0;
  double altitude_m = 0.0;
  double speed_m_s = 0.0;
  const PatternEntry* pattern = nullptr;
  ParamValues pattern_params;  // complete, validated when the scenario was read
};

}  // namespace sarbench
