#pragma once
// A nadir camera over flat ground: its ground footprint, sampling distance
// and the track and photo spacing that give the requested overlaps. The
// same quantities as QGroundControl's Survey (CameraCalc):
//   footprint across = altitude x sensor width / focal length
//   footprint along  = altitude x sensor height / focal length
//   GSD              = altitude x sensor width / (focal length x image width)
//   track spacing    = footprint across x (1 - side overlap)
//   trigger distance = footprint along x (1 - front overlap)
// The sweep width sarbench plans with is the track spacing.
#include <cstdint>
#include <string>
#include <vector>

#include "core/path/waypoints.hpp"

namespace sarbench {

struct CameraSpec {
  double sensor_width_mm = 0.0, sensor_height_mm = 0.0, focal_length_mm = 0.0;
  double image_width_px = 0.0;
  double side_overlap_pct = 0.0, front_overlap_pct = 0.0;
};

struct CameraFootprint {
  double across_m = 0.0, along_m = 0.0;
  double gsd_m_px = 0.0;
  double sweep_width_m = 0.0;      // the track spacing
  double trigger_distance_m = 0.0;
};

CameraFootprint camera_footprint(const CameraSpec& camera, double altitude_m);

// The photos a camera triggering every `trigger_distance_m` takes along a
// path. With its search tracks marked (`search`, one flag per segment, as
// TrackedPlan), only on the tracks, as QGroundControl's Survey triggers:
// one on entering each track (a run of marked segments), one every trigger
// distance along it and one on leaving it. Without (`search` empty): one at
// the start and one every trigger distance along the whole path.
std::int64_t photos_taken(const Waypoints& path, const std::vector<bool>& search, double trigger_distance_m);

// What is impossible about the camera ("focal_length_mm must be greater
// than 0", "side_overlap_pct must be in [0, 100)"), or empty.
std::string camera_problem(const CameraSpec& camera);

}  // namespace sarbench
