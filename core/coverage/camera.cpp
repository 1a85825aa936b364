#include "core/coverage/camera.hpp"

#include <algorithm>
#include <cmath>

#include "core/geometry/path_metrics.hpp"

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

std::int64_t photos_taken(const Waypoints& path, const std::vector<bool>& search, double d) {
  auto every = [d](double length) { return static_cast<std::int64_t>(std::floor(length / d)); };
  if (search.empty()) return every(path_length(path)) + 1;
  std::int64_t photos = 0;
  double run = 0.0;
  bool on = false;
  // A track's photos: at its entry, every trigger distance, and at its
  // exit unless the last one fell there.
  auto close_track = [&] {
    if (!on) return;
    const std::int64_t n = every(run);
    photos += n + 1 + (run - static_cast<double>(n) * d > 1e-9 * std::max(1.0, run) ? 1 : 0);
    run = 0.0, on = false;
  };
  const std::size_t segments = std::min(search.size(), path.size() > 0 ? path.size() - 1 : 0);
  for (std::size_t k = 0; k < segments; ++k) {
    if (!search[k]) {
      close_track();
      continue;
    }
    on = true;
    run += norm(xy(path[k + 1]) - xy(path[k]));
  }
  close_track();
  return photos;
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
