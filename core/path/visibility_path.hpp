#pragma once
// The shortest path over a visibility graph: nodes[0] the start, nodes[1]
// the goal, the rest corners; two nodes see each other when `sees` says so
// (tested lazily, as Dijkstra reaches them). Shared by the transit round
// the no-fly zones and the transit inside an area.
#include <functional>
#include <optional>
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

// The corners flown between start and goal (empty: they see each other
// straight), or nullopt when no path joins them.
std::optional<std::vector<Vec2>> visibility_path(const std::vector<Vec2>& nodes,
                                                 const std::function<bool(Vec2, Vec2)>& sees);

}  // namespace sarbench
