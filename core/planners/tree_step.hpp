#pragma once
// RRT's extension step, shared by the tree planners: from the tree's node
// nearest a sample, at most `step` toward it.
#include <cstddef>
#include <optional>

#include "core/geometry/vec.hpp"
#include "core/planners/search_tree.hpp"
#include "core/world/collision_checker.hpp"

namespace sarbench {

struct TreeStep {
  std::size_t nearest;  // the node stepped from
  Vec3 from, to;
};

// The step toward `sample`: to the sample itself when it is within `step`
// of its nearest node; none when the sample is a node already or the
// motion is blocked (one motion check).
inline std::optional<TreeStep> step_toward(const SearchTree& tree, Vec3 sample, double step,
                                           CollisionChecker& checker) {
  const std::size_t nearest = tree.nearest(sample);
  const Vec3 from = tree.point(nearest);
  const double d = distance(from, sample);
  if (d == 0.0) return std::nullopt;
  const Vec3 to = d <= step ? sample : from + (step / d) * (sample - from);
  if (!checker.motion_valid(from, to)) return std::nullopt;
  return TreeStep{nearest, from, to};
}

}  // namespace sarbench
