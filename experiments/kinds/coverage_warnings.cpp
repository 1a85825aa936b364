#include "experiments/kinds/coverage_warnings.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/geo/local_frame.hpp"

namespace sarbench {

namespace {

std::string where(const JsonReader& at) { return at.file() + ": " + at.pointer() + ": "; }

// Whether two rings share any point: a vertex of one inside the other, or
// crossing boundaries.
bool rings_meet(const Ring& a, const Ring& b) {
  return ring_contains(a, b.front()) || ring_contains(b, a.front()) || rings_touch(a, b);
}

}  // namespace

// The vehicle flies no faster than its profile's limit: a multirotor's
// max_speed_xy_m_s, a plane's or VTOL's airspeed_max_m_s (the highest
// over its swept presets and overrides of the one it reads): a speed above
// it is capped in flight, which is said here, with the likely slip.
void warn_speed_above_limit(const JsonReader& speeds, const VehicleSpec& vehicle, std::vector<std::string>& warnings) {
  double limit = 0.0;
  std::string name;
  auto raise = [&](double v, const char* parameter) {
    if (v > limit) limit = v, name = parameter;
  };
  for (const VehicleProfile& p : vehicle.bases) {
    const bool plane = cruises_as_plane(p);
    const char* parameter = plane ? "airspeed_max_m_s" : "max_speed_xy_m_s";
    raise(plane ? p.airspeed_max_m_s : p.max_speed_xy_m_s, parameter);
    for (const ProfileOverride& o : vehicle.overrides)
      if (o.parameter && o.parameter->name == std::string(parameter))
        for (double v : o.values) raise(v, parameter);
  }
  if (!(limit > 0.0)) return;
  for (double v : speeds.as_positive_list()) {
    if (v <= limit) continue;
    std::ostringstream s;
    s << where(speeds) << "speed_m_s " << v << " is above the vehicle's maximum " << limit << " m/s (" << name
      << "); it flies at " << limit << " m/s";
    if (v > 1.5 * limit && v / 3.6 <= limit) s << " (km/h typed as m/s? " << v << " km/h is " << std::setprecision(3) << v / 3.6 << " m/s)";
    warnings.push_back(s.str());
    return;  // one line per experiment
  }
}

void warn_altitude_above_ceiling(const JsonReader& altitudes, std::vector<std::string>& warnings) {
  for (double v : altitudes.as_positive_list()) {
    if (v <= kAltitudeCeilingM) continue;
    std::ostringstream s;
    s << where(altitudes) << "altitude_m " << v << " is above " << kAltitudeCeilingM
      << " m, the ceiling for drones without a special permit in most countries (EU Open category; FAA Part 107: 400 ft)";
    if (v / 3.2808 <= kAltitudeCeilingM) s << " (feet typed as metres? " << v << " ft is " << std::setprecision(3) << v / 3.2808 << " m)";
    warnings.push_back(s.str());
    return;
  }
}

void warn_about_region(const JsonReader& at, const CoverageRegion& region, std::vector<std::string>& warnings) {
  const Ring& outer = region.area.region.outer();
  for (std::size_t z = 0; z < region.area.no_fly.size(); ++z) {
    if (rings_meet(outer, region.area.no_fly[z])) continue;
    std::ostringstream s;
    s << where(at) << "no-fly zone " << z << " lies wholly outside region \"" << region.name
      << "\" and changes nothing (a zone of another area, or coordinates in another frame?)";
    warnings.push_back(s.str());
  }
  if (!region.origin) return;
  const Vec2 c = region.area.region.centroid();
  const double far = std::hypot(c.x, c.y);
  if (far <= kFarFromOriginM) return;
  std::ostringstream s;
  s << std::fixed << std::setprecision(0) << where(at) << "region \"" << region.name << "\" lies " << far / 1000.0
    << " km from the origin of its frame (" << std::setprecision(6) << region.origin->lat_deg << ", "
    << region.origin->lon_deg << "); distances there are distorted";
  // Latitude and longitude swapped: the area lies near the swapped origin
  // (mapped into the same frame, so both are distorted alike).
  const GeoPoint& o = *region.origin;
  if (std::abs(o.lon_deg) <= 90.0) {
    const Vec3 swapped = LocalFrame(o).to_local(GeoPoint{o.lon_deg, o.lat_deg, o.alt_m});
    if (std::hypot(swapped.x - c.x, swapped.y - c.y) < 0.1 * far)
      s << " (its latitude and longitude swapped? the area lies near " << std::setprecision(6) << o.lon_deg << ", "
        << o.lat_deg << ")";
  }
  warnings.push_back(s.str());
}

std::string degrees_hint(const CoverageRegion& region) {
  if (region.origin) return "";
  const Box2 b = region.area.region.bounds();
  if (!(b.width() < 1.0 && b.height() < 1.0)) return "";
  if (!(std::abs(b.min.x) <= 180.0 && std::abs(b.max.x) <= 180.0 && std::abs(b.min.y) <= 90.0 && std::abs(b.max.y) <= 90.0))
    return "";
  std::ostringstream s;
  s << std::setprecision(8) << "; its coordinates (x " << b.min.x << ".." << b.max.x << ", y " << b.min.y << ".."
    << b.max.y << ") look like degrees in a metre field: give the area as a file, or points as {\"lat_deg\", \"lon_deg\"}";
  return s.str();
}

}  // namespace sarbench
