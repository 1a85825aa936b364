#include "experiments/areas/raster_placement.hpp"

namespace sarbench {

std::array<Vec2, 4> raster_corners_local(const RasterData& data, const LocalFrame& frame) {
  std::array<Vec2, 4> out;
  for (int i = 0; i < 4; ++i) {
    const Vec3 v = frame.to_local({data.corners_lon_lat[2 * i + 1], data.corners_lon_lat[2 * i], 0.0});
    out[static_cast<std::size_t>(i)] = {v.x, v.y};
  }
  return out;
}

}  // namespace sarbench
