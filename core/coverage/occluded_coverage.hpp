#pragma once
// Coverage with terrain occlusion: a ground point inside the (scaled)
// footprint counts as seen only when the line of sight from the vehicle to
// it clears the terrain. Polygons cannot express that, so the searchable
// area is cut into square cells of the model's resolution (axis-aligned,
// from the area's south-west corner) and each cell is judged at its centre:
// a segment sees it when the centre lies in the segment's sweep (the
// trapezoids and end squares of terrain_coverage.hpp) and, at one of the
// positions along the segment whose square footprint holds the centre (sampled every quarter cell, both ends of that
// stretch included), the sight line from the vehicle to the ground at the
// centre stays above the ground (core/terrain/line_of_sight.hpp).
// coverage_ratio and overlap_ratio are then cell counts (cells seen
// once or more, twice or more, over the cells whose centres are
// searchable); covered_area_m2 is coverage_ratio x the exact searchable
// area.
#include <vector>

#include "core/coverage/swept_coverage.hpp"
#include "core/terrain/line_of_sight.hpp"
#include "core/terrain/sensor_scale.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

// `paths[i]`'s heights are above the ground at its takeoff point, whose
// height above sea level is `ground_ref_m[i]`; `scales[i]` is its
// sensor_scale.
CoverageFigures occluded_coverage_figures(const SearchArea& area, const std::vector<const Waypoints*>& paths,
                                          const std::vector<const SensorScale*>& scales,
                                          const std::vector<double>& ground_ref_m, double sweep_width,
                                          const TerrainGrid& grid);

}  // namespace sarbench
