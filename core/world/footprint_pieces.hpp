#pragma once
// A footprint polygon (outer ring and holes, as building outlines come)
// cut into convex pieces whose union is exactly the polygon: FCL's solid
// shapes are convex, so a non-convex building becomes one convex prism
// per piece. Ear clipping (holes bridged into the outer ring first), then
// Hertel-Mehlhorn: neighbouring triangles are merged while the union stays
// convex, at most four times as many pieces as the fewest possible.
#include <vector>

#include "core/region/region.hpp"

namespace sarbench {

// Triangles (each counter-clockwise) covering the polygon exactly, without
// overlap. rings = outer ring then holes, either winding, not closed, as
// polygon_problem (core/region/region.hpp) accepts them. Throws
// std::invalid_argument for a polygon it refuses.
std::vector<Ring> triangulate_footprint(const std::vector<Ring>& rings);

// Convex pieces (counter-clockwise, no collinear vertices) covering the
// polygon exactly, without overlap.
std::vector<Ring> convex_pieces(const std::vector<Ring>& rings);

}  // namespace sarbench
