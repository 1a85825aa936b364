#pragma once
// The ground of a terrain world in the reach figure: contour lines in the
// top view (exact for the mesh: each triangle is a plane, so a level cuts
// it in one straight segment) and, in the side view, the ground's
// silhouette (the highest ground across the world at each position along
// the view, sampled at half the cell size).
#include "analysis/svg/axis_scale.hpp"
#include "analysis/svg/svg_document.hpp"
#include "core/terrain/terrain_mesh.hpp"

namespace sarbench {

// A round contour interval giving about ten levels between the mesh's
// lowest and highest ground.
double contour_interval(const TerrainMesh& mesh);

// Contours every `interval` m (every fifth bolder), clipped to the xy box [lo, hi].
void draw_terrain_contours(SvgDocument& svg, const TerrainMesh& mesh, double interval, const AxisScale& xs,
                           const AxisScale& ys, Vec3 lo, Vec3 hi, const std::string& colour);

// The silhouette over [lo, hi] seen along y (along_y false: x across the
// figure) or along x (along_y true: y across), filled down to lo.z.
void draw_terrain_silhouette(SvgDocument& svg, const TerrainMesh& mesh, bool along_y, const AxisScale& hs,
                             const AxisScale& zs, Vec3 lo, Vec3 hi, const std::string& colour);

}  // namespace sarbench
