#pragma once
// The local east-north-up frame of a scenario: metres east (x), north (y)
// and up (z) of a geodetic origin on the WGS84 ellipsoid (GeographicLib's
// LocalCartesian). Round trips are exact to well below a millimetre.
#include <memory>
#include <vector>

#include "core/geometry/vec.hpp"

namespace sarbench {

struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;  // above the ellipsoid
};

class LocalFrame {
 public:
  explicit LocalFrame(GeoPoint origin);
  ~LocalFrame();
  LocalFrame(const LocalFrame& other);
  LocalFrame& operator=(const LocalFrame& other);

  const GeoPoint& origin() const { return origin_; }
  Vec3 to_local(const GeoPoint& p) const;
  GeoPoint to_geodetic(const Vec3& p) const;

 private:
  GeoPoint origin_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Geodesic area (m^2) of a ring of (lon, lat) degrees on WGS84, positive,
// whatever the winding (GeographicLib PolygonArea).
double geodesic_area_m2(const std::vector<GeoPoint>& ring);

}  // namespace sarbench
