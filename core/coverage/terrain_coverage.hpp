#pragma once
// Coverage over an elevation model: the documented square footprint
// (swept_coverage.hpp) whose side follows the true height above the ground
// (core/terrain/sensor_scale.hpp). Each segment is split at the scale's
// stations; each piece sweeps a trapezoid (the sides at its two ends,
// across the segment), and each end of the segment adds its square at the
// scaled side (a path that never moves: one square). A segment's pieces
// and end squares are one sweep: where they overlap each other the ground
// is swept once; different segments' sweeps count towards overlap_ratio as
// the flat model's do. Exact with interval sweeps (no sampling), one per
// horizontal band of the sweep frame: a band's slabs hold only the few
// footprints that reach into it.
#include <cstddef>
#include <vector>

#include "core/coverage/swept_coverage.hpp"
#include "core/terrain/sensor_scale.hpp"

namespace sarbench {

// `scales[i]` is paths[i]'s (sensor_scale); `sweep_width` the nominal side.
CoverageFigures scaled_coverage_figures(const SearchArea& area, const std::vector<const Waypoints*>& paths,
                                        const std::vector<const SensorScale*>& scales, double sweep_width);

// The same with the sweep cut into `bands` bands (0: about one typical
// footprint high, what the overload above uses). Every count gives the
// same figures up to rounding; one band is the sweep over everything.
CoverageFigures scaled_coverage_figures(const SearchArea& area, const std::vector<const Waypoints*>& paths,
                                        const std::vector<const SensorScale*>& scales, double sweep_width,
                                        std::size_t bands);

}  // namespace sarbench
