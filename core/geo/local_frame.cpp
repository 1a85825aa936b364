#include "core/geo/local_frame.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/PolygonArea.hpp>
#include <cmath>

namespace sarbench {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian lc;
};

LocalFrame::LocalFrame(GeoPoint origin)
    : origin_(origin),
      impl_(std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, origin.alt_m)})) {}
LocalFrame::~LocalFrame() = default;
LocalFrame::LocalFrame(const LocalFrame& other) : origin_(other.origin_), impl_(std::make_unique<Impl>(*other.impl_)) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  origin_ = other.origin_;
  impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

Vec3 LocalFrame::to_local(const GeoPoint& p) const {
  Vec3 v;
  impl_->lc.Forward(p.lat_deg, p.lon_deg, p.alt_m, v.x, v.y, v.z);
  return v;
}

GeoPoint LocalFrame::to_geodetic(const Vec3& p) const {
  GeoPoint g;
  impl_->lc.Reverse(p.x, p.y, p.z, g.lat_deg, g.lon_deg, g.alt_m);
  return g;
}

double geodesic_area_m2(const std::vector<GeoPoint>& ring) {
  GeographicLib::PolygonArea poly(GeographicLib::Geodesic::WGS84());
  for (const GeoPoint& p : ring) poly.AddPoint(p.lat_deg, p.lon_deg);
  double perimeter = 0.0, area = 0.0;
  poly.Compute(false, true, perimeter, area);
  return std::abs(area);
}

}  // namespace sarbench
