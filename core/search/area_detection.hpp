#pragma once
// The `area` evaluation of a raster prior: each cell's mass spread
// uniformly over its square, scored by the share of the square that the
// sensor sweeps (disc: the path's r-neighbourhood; footprint: the union of
// the squares' sweeps along each segment).
//
// pd = 1: exact. The swept region U is the union of one convex shape per
// segment (a capsule, or a rectangle); the area of U inside each cell comes
// from Green's theorem, area = closed integral of (x - x_left) dy round
// U n cell: the parts of U's boundary inside the cell (pieces of the
// shapes' boundaries that lie in no other shape, clipped at the grid
// lines, arcs integrated in closed form) plus the cell's right edge where
// it lies in U (cell side x its covered length; the other edges add 0).
// Boundaries that coincide are owned once: the same direction by the
// earlier shape, opposite directions cancel. Shapes in flight order give
// the area each segment adds (its boundary pieces count until a later
// shape covers them), so the time of each share is the time the segment
// reaches the cell.
//
// pd < 1: a point the sensor passes n times is detected with
// 1 - (1 - pd)^n (the point model's passes, detection.hpp). Per cell the
// covered share stays exact and is weighted by the mean of 1 - (1 - pd)^n
// over the 5 x 5 sub-cell centres the sensor sees (pd when it sees none
// of them): exact for one pass, for passes that cover the same part or
// disjoint parts of the cell, otherwise within the sub-cell resolution.
// The inverse-cube model has no swept region: not supported (the reader
// refuses it).
//
// Over an elevation model that is not flat (DetectionModel::terrain) the
// sensor's size follows the true height above the ground, piecewise
// linear between the scale's stations (core/terrain/sensor_scale.hpp):
// each piece between two stations sweeps the convex hull of the sensor at
// its ends (footprint: a convex polygon of up to eight corners, the square
// sliding and growing along the piece; disc: the circles at the stations
// and the polygon through their outer tangent points), exact as above.
// The passes for pd < 1 are the centre evaluation's at the true size.
// With occlusion the covered share stays the sensor's, weighted per cell
// by the mean, over its 5 x 5 sub-cell centres that the sensor passes
// over, of 1 - (1 - pd)^n with n the passes during which the terrain
// leaves that centre in sight at some sampled moment (segment_sensing.hpp;
// 0 for a centre hidden from every pass); a cell whose covered share
// holds none of its sub-cell centres keeps the weight pd.
#include <cstddef>
#include <vector>

#include "core/flight/timed_path.hpp"
#include "core/search/detection.hpp"
#include "core/search/probability_grid.hpp"

namespace sarbench {

// As evaluate_search (detection.hpp), with the `area` score; `counted` as
// there (the cells whose mass counts in pos, the rest in pos_outside).
// Throws std::invalid_argument for the inverse-cube model.
SearchFigures evaluate_search_area(const ProbabilityGrid& grid, const std::vector<const TimedPath*>& paths,
                                   const DetectionModel& model, double poa, std::size_t curve_points = 0,
                                   const std::vector<char>* counted = nullptr, const PosMarks& marks = {});
SearchFigures evaluate_search_area(const ProbabilityGrid& grid, const TimedPath& path, const DetectionModel& model,
                                   double poa, std::size_t curve_points = 0);

// The swept share of each cell (rows x cols, 0..1) for pd = 1, for tests.
std::vector<double> swept_share(const ProbabilityGrid& grid, const std::vector<const TimedPath*>& paths,
                                const DetectionModel& model);

}  // namespace sarbench
