#pragma once
// The second stage of a sweep pattern (as Fields2Cover's route planning):
// the order in which swaths are flown, each in the direction it is flown
// (start to end).
#include <vector>

#include "core/coverage/coverage_pattern.hpp"
#include "core/coverage/swaths.hpp"

namespace sarbench {

// Boustrophedon: tracks in order, alternating direction, starting forward;
// a backward track flies its swaths in reverse.
std::vector<Swath> boustrophedon_order(const std::vector<std::vector<Swath>>& tracks);

// Cells flown one after another, each boustrophedon: the first from its
// first swath's start; every next one the unvisited cell with the entry
// (first or last swath, either end) nearest to where the last one ended.
std::vector<Swath> cell_order(const std::vector<std::vector<Swath>>& cells);

}  // namespace sarbench
