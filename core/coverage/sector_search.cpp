// IAMSAR sector search ("VS"): from the datum, legs of the search radius out
// and back through the datum with 120-degree turns. One pass is three
// sectors: equilateral triangles of side R sharing the datum, their apexes
// at bearings b, b+120, b+240 (60-degree wide each). A second pass is the
// first rotated by 30 degrees, as IAMSAR prescribes. The datum is the
// region's centroid; the default radius is the largest that keeps the
// pattern half a sweep width inside the region.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/coverage/canonical_frame.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/route.hpp"
#include "core/path/transit.hpp"

namespace sarbench {

namespace {

class SectorSearch final : public CoveragePattern {
 public:
  SectorSearch(double radius, int sectors, double orientation_deg)
      : radius_(radius), sectors_(sectors), orientation_deg_(orientation_deg) {}

  Waypoints plan(const CoverageRequest& request) const override {
    detail::check_sweep_width(request);
    // Of a multi-part area, the part that holds the datum.
    const Vec2 datum = request.datum ? *request.datum : default_datum(request.area);
    std::size_t part = 0;
    for (std::size_t k = 1; k < request.area.part_count(); ++k)
      if (request.area.part(k).contains(datum)) part = k;
    const Region& region = request.area.part(part);
    if (!region.contains(datum)) throw std::invalid_argument("the sector search datum lies outside the region");
    double r = radius_;
    if (r == 0.0) {
      r = region.boundary_distance(datum) - request.sweep_width / 2.0;
      if (!(r > 0.0)) throw std::invalid_argument("the region leaves no room for a sector search around its centroid");
    }
    const double alt = request.altitude;
    auto at = [&](double bearing_deg) {
      const double a = bearing_deg * std::numbers::pi / 180.0;
      return Vec3{datum.x + r * std::cos(a), datum.y + r * std::sin(a), alt};
    };
    Waypoints out;
    append_waypoint(out, {datum.x, datum.y, alt});
    for (int s = 0; s < sectors_; ++s) {
      const int pass = s / 3, j = s % 3;
      // Each sector: out along its first side, 120 degrees right along the
      // outer edge, 120 degrees right back through the datum, which runs
      // straight on into the next sector's first side.
      const double first = orientation_deg_ - 30.0 * pass + 120.0 * j;
      append_waypoint(out, at(first));
      append_waypoint(out, at(first - 60.0));
      if (j == 2 || s + 1 == sectors_) append_waypoint(out, {datum.x, datum.y, alt});
    }
    for (const Vec3& p : out)
      if (!region.contains(xy(p), 1e-6))
        throw std::invalid_argument("a sector search of radius " + std::to_string(r) + " m leaves the region");
    return route_around(out, request.area.keep_out);
  }

 private:
  double radius_;
  int sectors_;
  double orientation_deg_;
};

}  // namespace

PatternEntry sector_search_entry() {
  return {"sector_search",
          "IAMSAR sector search (VS): legs through the datum (region centroid) with 120-degree turns",
          {{"radius_m", 0.0, 0.0, 1e7, "leg length; 0: the largest radius that stays half a sweep inside the region"},
           {"sectors", 3.0, 1.0, 6.0, "sectors flown: 3 is one pass, 6 adds the second pass rotated by 30 degrees", true},
           {"orientation_deg", 90.0, -360.0, 360.0, "bearing of the first leg, degrees counter-clockwise from east"}},
          false,
          [](const ParamValues& v) -> std::unique_ptr<CoveragePattern> {
            return std::make_unique<SectorSearch>(v.at("radius_m"), static_cast<int>(v.at("sectors")),
                                                  v.at("orientation_deg"));
          }};
}

// Registered beside its code (core/coverage/pattern_registry.hpp).
static const BuiltInPattern kSectorSearch{60, sector_search_entry};

}  // namespace sarbench
