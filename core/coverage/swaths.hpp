#pragma once
// The first stage of a sweep pattern (as Fields2Cover's swath generation):
// straight tracks one sweep width apart across the region, each clipped to
// the region. Legs run along `along`; tracks are stacked along `across`.
// The frame is orthonormal and may be a reflection (swapped axes).
#include <optional>
#include <vector>

#include "core/region/region.hpp"

namespace sarbench {

struct TrackFrame {
  Vec2 along{1.0, 0.0};
  Vec2 across{0.0, 1.0};
  Vec2 point(double u, double v) const { return {u * along.x + v * across.x, u * along.y + v * across.y}; }
  // Legs along `degrees` (counter-clockwise from east), tracks stacked to
  // its left. Multiples of 90 degrees are exact (no rounding of cos/sin).
  static TrackFrame at_angle(double degrees);
};

// One part of a track inside the region, from start to end (increasing
// along-coordinate), inset half a sweep width from the region's boundary
// at both ends (a single point when the part is narrower than a sweep).
struct Swath {
  Vec2 start, end;
};

// Positions of parallel tracks across a side of `extent` metres: the first
// half a sweep width inside the edge, then one sweep width apart, the last
// moved inward so it is half a sweep width from the far edge (the thesis's
// shortened final cross leg). Always at least one track.
std::vector<double> track_positions(double extent, double sweep_width);

// An axis-aligned rectangle swept along a side (the thesis case): every
// track crosses it whole, one swath from `first` to `leg_end` along the
// legs, at `lo + positions[k]` across. Empty for any other area or frame.
struct BoxTracks {
  double first = 0.0, leg_end = 0.0, lo = 0.0;
  std::vector<double> positions;
};
std::optional<BoxTracks> box_tracks(const std::vector<Region>& parts, double sweep_width, const TrackFrame& frame);

// Per track (in order across the region), its swaths in order along it.
// Holes split a track into several swaths.
std::vector<std::vector<Swath>> region_swaths(const Region& region, double sweep_width, const TrackFrame& frame);
// The same over several disjoint parts (a region cut by no-fly zones).
std::vector<std::vector<Swath>> region_swaths(const std::vector<Region>& parts, double sweep_width,
                                              const TrackFrame& frame);

// The parts of segment a-b inside the parts, as (start, end) points in
// order from a.
std::vector<Swath> clip_segment(const std::vector<Region>& parts, Vec2 a, Vec2 b);

// Boustrophedon cells: runs of consecutive tracks whose swaths continue one
// another (a swath overlapping, along the legs, exactly one swath of the
// previous track, which overlaps only it). Where a hole or a bay of the
// boundary begins or ends, a swath splits or merges and new cells start.
// Each cell lists its swaths in track order.
std::vector<std::vector<Swath>> boustrophedon_cells(const std::vector<std::vector<Swath>>& tracks,
                                                    const TrackFrame& frame);

}  // namespace sarbench
