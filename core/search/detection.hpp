#pragma once
// Search effectiveness of a flown trajectory against a prior: which prior
// mass is detected and when.
//
// Detection models (a target at lateral range x from a straight segment,
// at u metres along it):
//   footprint     the square sensor footprint of side `width` centred under
//                 the vehicle and aligned with the segment (the coverage
//                 model): inside while |x| <= w/2 and |s - u| <= w/2 (a
//                 point on a side, within 1e-9 m, is inside);
//   disc          a disc of radius r (SAREnv: altitude x tan(fov / 2)):
//                 inside while the distance is <= r.
//   Both detect with probability pd on each pass: a stretch of the path
//   during which the target stays inside, a pass that continues across a
//   waypoint being one pass, and so is one interrupted for less than one
//   footprint length (w, or 2 r) of path, as at a corner where the square
//   footprint turns; passes combine as 1 - prod(1 - pd).
//   inverse_cube  Koopman's law: detection rate c / range^3 per metre of
//                 path with c = W^2 / (8 pi), so that an infinite straight
//                 pass at lateral range x detects with 1 - exp(-W^2 /
//                 (4 pi x^2)) and sweep width W; exposures add along the
//                 path, P = 1 - exp(-sum), i.e. passes combine as
//                 1 - prod(1 - p_i). Contributions beyond 5 W of a
//                 segment are dropped (one infinite pass there: p < 0.0032).
// A detection's time is the kinematic time at which the pass starts (the
// inverse-cube model: the time of closest approach within the segment).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/random/rng.hpp"
#include "core/search/probability_grid.hpp"
#include "core/flight/timed_path.hpp"
#include "core/terrain/terrain_grid.hpp"

namespace sarbench {

struct DetectionModel {
  enum class Kind { footprint, disc, inverse_cube } kind = Kind::footprint;
  double pd = 1.0;       // footprint and disc
  double width_m = 0.0;  // footprint side, or the inverse-cube sweep width W
  double radius_m = 0.0; // disc
  // Over an elevation model that is not flat: the disc's radius and the
  // footprint's side are those at `nominal_agl_m` above the ground and
  // scale with the true height above the ground along each path (its
  // TimedPath::z over its ground_ref_m; core/terrain/sensor_scale.hpp),
  // piecewise linear between the model's samples; the inverse-cube rate is
  // Koopman's k h / r^3 with the true height h, c x agl / nominal_agl_m
  // (its reach 5 W sqrt(the segment's largest scale)). A path without
  // heights keeps the nominal size.
  const TerrainGrid* terrain = nullptr;
  double nominal_agl_m = 0.0;
  // With `terrain`: a target point is detected only at the moments the
  // terrain leaves the line of sight from the vehicle to it clear
  // (core/search/segment_sensing.hpp: a pass starts at its first position
  // in sight and ends at its last, sampled every quarter cell; inverse
  // cube: the exposure of the quarter-cell pieces in sight).
  bool occlusion = false;
  // How far from a segment a target can be detected.
  double reach_m() const;
  // A target that leaves the sensor and is back within this path distance
  // (one footprint length) is still on the same pass.
  double pass_gap_m() const;
};

struct CurvePoint {
  double time_s = 0.0, distance_m = 0.0, pos = 0.0;
};

struct SearchFigures {
  // Sum of mass x probability of detection over the cells counted (those
  // whose centres lie in the searchable area, the cells `poa` sums), so
  // pos <= poa; the times, etd and the curve follow it.
  double pos = 0.0;
  double pos_outside = 0.0;  // the same sum over the cells not counted
  std::optional<double> t_pos50_s, t_pos90_s;  // POS reaching 50 / 90 % of `poa`
  std::optional<double> etd_s;  // expected time to detection, given detection
  std::vector<CurvePoint> curve;  // POS against time (when asked for)
  std::vector<double> pos_at;     // POS at each of PosMarks::at
};

// Where to read POS part way (a budget's quarters): the detections made by
// each mark, on the path distance from each path's start or on the clock.
struct PosMarks {
  bool by_distance = true;
  std::vector<double> at;
};

// The prior on `grid` (cell centres) against the trajectory. `poa` is the
// reference for t_pos50_s and t_pos90_s. `curve_points`: at most about this
// many curve points (0: none), the first at the start of the search.
// `counted`: per cell, whether its detections count in `pos` (else in
// `pos_outside`); null: every cell counts.
SearchFigures evaluate_search(const ProbabilityGrid& grid, const TimedPath& path, const DetectionModel& model,
                              double poa, std::size_t curve_points = 0, const std::vector<char>* counted = nullptr,
                              const PosMarks& marks = {});

// A fleet's merged detections: the paths flown together on one clock (all
// take off at time 0). Passes never continue from one path onto another;
// each cell's passes are counted in time order over all paths (the n-th
// detects with pd (1 - pd)^n), inverse-cube exposures add up. One path
// gives the same figures as the overload above.
SearchFigures evaluate_search(const ProbabilityGrid& grid, const std::vector<const TimedPath*>& paths,
                              const DetectionModel& model, double poa, std::size_t curve_points = 0,
                              const std::vector<char>* counted = nullptr,
                              const PosMarks& marks = {});

struct TargetFigures {
  std::size_t found = 0, targets = 0;
  std::vector<double> times_s;  // detection times of the found targets, ascending
};

// Each target's first detection along the trajectory; the pd draws (and the
// inverse-cube threshold) come from `rng`, in target order.
TargetFigures find_targets(const std::vector<Vec2>& targets, const TimedPath& path, const DetectionModel& model,
                           Rng& rng);
// A fleet's paths on one clock: the same draws; each target's passes
// (exposures) from all paths counted in time order. Inverse cube: a
// segment's exposure counts at its closest approach (one path: the exact
// crossing time, as above).
TargetFigures find_targets(const std::vector<Vec2>& targets, const std::vector<const TimedPath*>& paths,
                           const DetectionModel& model, Rng& rng);

}  // namespace sarbench
