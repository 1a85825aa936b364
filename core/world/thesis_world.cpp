#include "core/world/thesis_world.hpp"

namespace sarbench {

WorldSpec thesis_world() {
  WorldSpec world;
  world.bounds_min = {0.0, 0.0, 0.0};
  world.bounds_max = {100.0, 100.0, 100.0};
  world.obstacles = {
      make_cylinder({4.0, 4.0, 0.0}, 3.0, 10.0),
      make_cylinder({15.0, 10.6, 0.0}, 3.0, 15.0),
      make_cylinder({30.0, 40.0, 0.0}, 3.0, 25.0),
      make_cylinder({12.0, 30.0, 0.0}, 5.0, 20.0),
      make_cylinder({70.0, 70.0, 0.0}, 8.0, 12.0),
      make_cylinder({90.0, 20.0, 0.0}, 6.0, 15.0),
      make_cone({70.0, 30.0, 0.0}, 5.0, 20.0),
      make_sphere({50.0, 50.0, 30.0}, 20.0),
  };
  return world;
}

}  // namespace sarbench
