#pragma once
// The lawnmowers' own directions over a polygon, to choose from by the
// length they fly: the axes (first, so they win ties), the frame in which
// the area needs the fewest tracks (its narrowest width across them, the
// fewest turns: Huang's minimum-altitude sweep; the narrowest width of a
// polygon lies across one of its convex hull's edges) and the frame along
// the outer rings' dominant edge direction (the most edge length within
// 1e-9 rad, modulo 90 degrees: the sides of a turned field, whose tracks
// then end square on them instead of running past slanted ends).
#include <vector>

#include "core/coverage/swaths.hpp"
#include "core/region/region.hpp"

namespace sarbench {

// Distinct frames, the axes first; legs along each frame's long extent
// (parallel track) or its short one (creeping line), tracks across the
// other.
std::vector<TrackFrame> own_track_frames(const std::vector<Region>& parts, double sweep_width, bool legs_along_long);

}  // namespace sarbench
