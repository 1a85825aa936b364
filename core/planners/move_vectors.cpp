#include "core/planners/move_vectors.hpp"

#include <cmath>
#include <numbers>

namespace sarbench {

namespace {

constexpr int kLongitudes = 10;
constexpr int kBands = 4;

Vec3 on_unit_sphere(double lat, double lon) {
  return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
}

Vec3 normalized(Vec3 v) { return (1.0 / norm(v)) * v; }

std::array<Vec3, kMoveVectorCount> compute() {
  std::array<Vec3, kMoveVectorCount> out{};
  int n = 0;
  const double pi = std::numbers::pi;
  for (int band = 0; band < kBands; ++band) {
    const double lat_hi = pi / 2 - band * pi / kBands;
    const double lat_lo = lat_hi - pi / kBands;
    for (int k = 0; k < kLongitudes; ++k) {
      const double lon0 = 2 * pi * k / kLongitudes;
      const double lon1 = 2 * pi * (k + 1) / kLongitudes;
      // Two non-degenerate edges of the face: at a pole the top (or bottom)
      // edge collapses to a point, so use the band's other edge there.
      const Vec3 a_hi = on_unit_sphere(lat_hi, lon0), b_hi = on_unit_sphere(lat_hi, lon1);
      const Vec3 a_lo = on_unit_sphere(lat_lo, lon0), b_lo = on_unit_sphere(lat_lo, lon1);
      const Vec3 along = band == 0 ? b_lo - a_lo : b_hi - a_hi;
      const Vec3 down = a_lo - a_hi;
      Vec3 normal = normalized(cross(along, down));
      const Vec3 centroid = a_hi + b_hi + a_lo + b_lo;
      if (dot(normal, centroid) < 0.0) normal = -1.0 * normal;
      out[n++] = normal;
    }
  }
  const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& a : axes) out[n++] = a;
  return out;
}

}  // namespace

const std::array<Vec3, kMoveVectorCount>& thesis_move_vectors() {
  static const std::array<Vec3, kMoveVectorCount> vectors = compute();  // immutable after init
  return vectors;
}

}  // namespace sarbench
