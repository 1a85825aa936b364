#include "core/coverage/camera.hpp"

namespace sarbench {

CameraFootprint camera_footprint(const CameraSpec& c, double altitude_m) {
  CameraFootprint f;
  f.across_m = altitude_m * c.sensor_width_mm / c.focal_length_mm;
  f.along_m = altitude_m * c.sensor_height_mm / c.focal_length_mm;
  f.gsd_m_px = f.across_m / c.image_width_px;
  f.sweep_width_m = f.across_m * (1.0 - c.side_overlap_pct / 100.0);
  f.trigger_distance_m = f.along_m * (1.0 - c.front_overlap_pct / 100.0);
  return f;
}

std::string camera_problem(const CameraSpec& c) {
  if (!(c.sensor_width_mm > 0.0)) return "sensor_width_mm must be greater than 0";
  if (!(c.sensor_height_mm > 0.0)) return "sensor_height_mm must be greater than 0";
  if (!(c.focal_length_mm > 0.0)) return "focal_length_mm must be greater than 0";
  if (!(c.image_width_px >= 1.0)) return "image_width_px must be at least 1";
  if (!(c.side_overlap_pct >= 0.0 && c.side_overlap_pct < 100.0)) return "side_overlap_pct must be in [0, 100)";
  if (!(c.front_overlap_pct >= 0.0 && c.front_overlap_pct < 100.0)) return "front_overlap_pct must be in [0, 100)";
  return "";
}

}  // namespace sarbench
