#include "experiments/kinds/bases.hpp"

#include "experiments/areas/terrain_file.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "core/energy/flight_energy.hpp"
#include "core/flight/fixed_wing_flight.hpp"

namespace sarbench {

std::vector<std::vector<Vec2>> read_bases(const JsonReader& r,
                                          const std::vector<std::shared_ptr<const CoverageRegion>>& regions,
                                          const GeoContext& geo) {
  const std::size_t n = r.array_size();
  if (n == 0) r.fail("expected at least one base");
  std::vector<std::vector<Vec2>> out(regions.size());
  for (std::size_t i = 0; i < n; ++i) {
    const JsonReader b = r.at(i);
    b.expect_object();
    const bool geographic = b.has("lat_deg") || b.has("lon_deg");
    if (geographic) b.allow_keys({"lat_deg", "lon_deg"});
    else b.allow_keys({"x_m", "y_m"});
    for (std::size_t k = 0; k < regions.size(); ++k) {
      const CoverageRegion& region = *regions[k];
      Vec2 p;
      if (geographic) {
        const std::optional<GeoPoint> origin = region.origin ? region.origin : geo.origin;
        if (!origin) b.fail("a geographic base needs a geographic area or the scenario's origin");
        const GeoPoint g{b.at("lat_deg").as_number(), b.at("lon_deg").as_number(), 0.0};
        if (!(g.lat_deg >= -90 && g.lat_deg <= 90)) b.at("lat_deg").fail("latitude outside [-90, 90]");
        const Vec3 v = LocalFrame(*origin).to_local(g);
        p = {v.x, v.y};
      } else {
        p = {b.at("x_m").as_number(), b.at("y_m").as_number()};
      }
      const Box2 box = region.area.bounds();
      const double tol = 1e-9 * std::max({1.0, box.width(), box.height()});
      std::ostringstream at;
      at << "(" << p.x << ", " << p.y << ")";
      if (p.x < box.min.x - tol || p.x > box.max.x + tol || p.y < box.min.y - tol || p.y > box.max.y + tol)
        b.fail("base " + at.str() + " lies outside the bounds of region \"" + region.name + "\"");
      for (std::size_t z = 0; z < region.area.keep_out.size(); ++z)
        if (ring_contains(region.area.keep_out[z], p))
          b.fail("base " + at.str() + " lies inside no-fly zone " + std::to_string(z) + " of region \"" +
                 region.name + "\"");
      if (region.terrain) require_on_terrain(b, *region.terrain, p, "base");
      out[k].push_back(p);
    }
  }
  return out;
}

namespace {

// The point of the area's outlines nearest to p (p itself inside a part).
Vec2 nearest_point(const SearchArea& area, Vec2 p) {
  if (area.contains(p)) return p;
  Vec2 best = area.region.outer().front();
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < area.part_count(); ++k) {
    const Ring& ring = area.part(k).outer();
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 a = ring[i], d = ring[(i + 1) % ring.size()] - a;
      const double len2 = dot(d, d);
      const double t = len2 > 0.0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
      const Vec2 q = a + t * d;
      if (norm(q - p) < best_d) best_d = norm(q - p), best = q;
    }
  }
  return best;
}

// Every vehicle of the sweep (presets x overrides), up to `limit` of them.
std::vector<VehicleProfile> vehicles_of(const VehicleSpec& v, std::size_t limit) {
  std::vector<VehicleProfile> out = v.bases;
  for (const ProfileOverride& o : v.overrides) {
    std::vector<VehicleProfile> next;
    for (const VehicleProfile& p : out)
      for (double value : o.values) {
        if (next.size() >= limit) return out;  // a huge sweep: its trials report the problem
        VehicleProfile q = p;
        q.*(o.parameter->field) = value;
        next.push_back(q);
      }
    out = std::move(next);
  }
  return out;
}

}  // namespace

void check_battery_reach(const JsonReader& where, const VehicleSpec& vehicle,
                         const std::vector<std::shared_ptr<const CoverageRegion>>& regions,
                         const std::vector<std::vector<Vec2>>& bases, const std::vector<double>& altitudes,
                         const std::vector<double>& speeds) {
  const double altitude = *std::min_element(altitudes.begin(), altitudes.end());
  for (const VehicleProfile& p : vehicles_of(vehicle, 4096)) {
    const PowerModel model(p);
    for (std::size_t k = 0; k < regions.size(); ++k) {
      const CoverageRegion& region = *regions[k];
      const std::vector<Vec2> ground = bases[k].empty() ? std::vector<Vec2>{region.home} : bases[k];
      double cheapest = std::numeric_limits<double>::infinity();
      for (const Vec2& b : ground) {
        const Vec2 q = nearest_point(region.area, b);
        for (double speed : speeds) {
          const std::vector<Vec3> to{{q.x, q.y, altitude}};
          // A plane flies there with its climb-out, turns and approach.
          const double e = cruises_as_plane(p)
                               ? fly_fixed_wing(b, fixed_wing_plan(b, to, {}, p, speed).waypoints, b, p, speed).energy_j()
                               : fly_mission(model, b, to, b, speed, p).energy_j();
          cheapest = std::min(cheapest, e);
        }
      }
      if (cheapest > model.usable_j()) {
        std::ostringstream s;
        s << "battery too small: battery_wh " << p.battery_wh << " with reserve_pct " << p.reserve_pct
          << " cannot reach region \"" << region.name << "\" from its nearest base and return (needs at least "
          << cheapest / 3600.0 / (1.0 - p.reserve_pct / 100.0) << " Wh)";
        where.fail(s.str());
      }
    }
  }
}

}  // namespace sarbench
