#pragma once
// The target-reaching world of the thesis (chapter 6.3, Appendix C).
#include "core/geometry/vec.hpp"
#include "core/world/world.hpp"

namespace sarbench {

// Bounds [0,100]^3; six cylinders, one cone and one sphere, bases on z = 0.
// The thesis's 100 x 100 x 1 ground slab is drawn but never collision-checked
// in its code, so it is not an obstacle here. The thesis approximates the
// round solids by 10-sided meshes; these are the exact solids.
WorldSpec thesis_world();

// The start, goal and UAV figures the thesis uses with this world.
inline constexpr Vec3 kThesisStart{80.0, 78.0, 5.0};
inline constexpr Vec3 kThesisGoal{7.0, 50.0, 20.0};
inline constexpr double kThesisUavRadius = 1.0;
inline constexpr double kThesisStep = 5.0;
inline constexpr double kThesisGoalTolerance = 3.0;

}  // namespace sarbench
