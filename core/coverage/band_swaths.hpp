#pragma once
// Swaths that see everything under their track's band: the tracks lie on
// one lattice across the area (track_positions over its whole extent), and
// each track flies one swath over every connected piece of the area within
// its band (the footprint's width), from that piece's first point along
// the track to its last. A piece under the band may not meet the track's
// centre line at all (the strip along the foot of a bay, the strip below a
// hole's lower edge): its swath then runs over the bay or the hole too.
// The bands of the lattice cover the area's whole extent across, and each
// band's pieces are seen along their whole length, so nothing is left.
#include <vector>

#include "core/coverage/swaths.hpp"

namespace sarbench {

// Per track (in order across the area), its swaths in order along it,
// disjoint (swaths of pieces whose spans along overlap are one), each
// inset half a sweep width from both ends of its piece's span; a piece
// shorter than a sweep along the track gets a leg of a thousandth of a
// sweep at its middle. The parts are disjoint regions with holes.
// The tracks of the lattice placement, then those of the least-flight
// placement where its positions differ (a lawnmower flies the shorter).
std::vector<std::vector<std::vector<Swath>>> band_swath_choices(const std::vector<Region>& parts, double sweep_width,
                                                                 const TrackFrame& frame);

enum class TrackPlacement {
  lattice,       // track_positions across the area's whole extent
  least_flight,  // positions chosen to fly the least (band_swaths.cpp)
};
std::vector<std::vector<Swath>> band_swaths(const std::vector<Region>& parts, double sweep_width,
                                            const TrackFrame& frame, TrackPlacement placement);

}  // namespace sarbench
