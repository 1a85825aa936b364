#include "core/flight/flight.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/flight/fixed_wing_flight.hpp"
#include "core/path/transit.hpp"
#include "core/terrain/terrain_following.hpp"

namespace sarbench {

namespace {

const std::vector<Ring>& zones_of(const FlightConditions& c) {
  static const std::vector<Ring> none;
  return c.zones ? *c.zones : none;
}

// A plane, or a VTOL (whose cruise is a plane's: fixed_wing_flight.hpp).
bool fixed_wing(const FlightConditions& c) { return cruises_as_plane(*c.profile); }

void time_flight(Flight& f, const FlightConditions& c) {
  if (fixed_wing(c)) {
    const FlightFigures figures = fly_fixed_wing(f.takeoff, f.waypoints, f.landing, *c.profile, c.speed_m_s, c.wind);
    f.timing = figures.timing;
    if (c.power) f.energy = figures;
    else f.energy.reset();
    return;
  }
  if (c.power) {
    f.energy = fly_mission(*c.power, f.takeoff, f.waypoints, f.landing, c.speed_m_s, *c.profile, f.legs);
    f.timing = f.energy->timing;
  } else {
    f.energy.reset();
    f.timing = time_mission(f.takeoff, f.waypoints, f.landing, c.speed_m_s, *c.profile, f.legs, c.wind);
  }
}

// The flight cut to `kept`, the first points of its flown path after the
// takeoff point (the cut point last; `whole` of them kept whole): the
// outbound corners among them stay corners, the rest are its waypoints. The
// return is found anew from the new last point.
Flight from_prefix(const Flight& f, const std::vector<Vec3>& kept, std::size_t whole, const FlightConditions& c) {
  Flight out;
  out.takeoff = f.takeoff;
  out.landing = f.landing;
  const std::size_t corners = f.legs.outbound.size();
  if (kept.empty()) return out;
  // The pattern starts at the first kept point past the corners, or, when
  // the cut falls on the outbound leg, at the cut point itself.
  const std::size_t first = std::min(std::min(whole, corners), kept.size() - 1);
  out.legs.outbound.assign(f.legs.outbound.begin(), f.legs.outbound.begin() + static_cast<std::ptrdiff_t>(first));
  out.legs.takeoff_z = f.legs.takeoff_z;
  if (!f.legs.outbound_z.empty())
    out.legs.outbound_z.assign(f.legs.outbound_z.begin(), f.legs.outbound_z.begin() + static_cast<std::ptrdiff_t>(first));
  out.waypoints.assign(kept.begin() + static_cast<std::ptrdiff_t>(first), kept.end());
  if (!f.pattern_leg.empty() && first == corners)
    out.pattern_leg.assign(f.pattern_leg.begin(),
                           f.pattern_leg.begin() + static_cast<std::ptrdiff_t>(std::min(f.pattern_leg.size(), out.waypoints.size() - 1)));
  if (c.zones && !c.zones->empty() && !fixed_wing(c))
    out.legs.inbound = detour(xy(out.waypoints.back()), out.landing, *c.zones);
  time_flight(out, c);
  return out;
}

// The outbound leg and the pattern lifted over the ground: the added
// outbound points become outbound corners (with their heights), the rest
// the waypoints.
void follow_ground(Flight& f, const TerrainFollow& t) {
  if (f.waypoints.empty()) return;
  const double ref = t.grid->height(f.takeoff);
  if (std::isnan(ref)) {
    std::ostringstream s;
    s << "the terrain model has no data at the takeoff point (" << f.takeoff.x << ", " << f.takeoff.y << ")";
    throw std::invalid_argument(s.str());
  }
  std::vector<Vec2> route;
  route.reserve(f.waypoints.size() + f.legs.outbound.size() + 1);
  route.push_back(f.takeoff);
  route.insert(route.end(), f.legs.outbound.begin(), f.legs.outbound.end());
  for (const Vec3& w : f.waypoints) route.push_back(xy(w));
  std::vector<std::uint32_t> leg;
  const std::vector<Vec3> lifted = follow_terrain(route, *t.grid, ref, t.agl_m, t.tolerance_m, &leg);
  // Segments on legs 0..K (K outbound corners) are the outbound leg; the
  // point ending the last of them is the first waypoint.
  const std::uint32_t transit_legs = static_cast<std::uint32_t>(f.legs.outbound.size() + 1);
  std::size_t first = 0;
  while (first < leg.size() && leg[first] < transit_legs) ++first;
  f.legs.takeoff_z = lifted.front().z;
  f.legs.outbound.clear();
  f.legs.outbound_z.clear();
  for (std::size_t i = 1; i < first; ++i) {
    f.legs.outbound.push_back(xy(lifted[i]));
    f.legs.outbound_z.push_back(lifted[i].z);
  }
  f.waypoints.assign(lifted.begin() + static_cast<std::ptrdiff_t>(first), lifted.end());
  f.pattern_leg.clear();
  for (std::size_t j = first; j < leg.size(); ++j) f.pattern_leg.push_back(leg[j] - transit_legs);
}

}  // namespace

std::vector<Vec3> Flight::outbound_and_pattern() const {
  std::vector<Vec3> flown;
  if (waypoints.empty()) return flown;
  const double altitude = waypoints.front().z;
  flown.reserve(waypoints.size() + legs.outbound.size() + 1);
  flown.push_back({takeoff.x, takeoff.y, legs.takeoff_height(altitude)});
  for (std::size_t i = 0; i < legs.outbound.size(); ++i)
    flown.push_back({legs.outbound[i].x, legs.outbound[i].y, legs.outbound_height(i, altitude)});
  flown.insert(flown.end(), waypoints.begin(), waypoints.end());
  return flown;
}

Flight fly(Vec2 takeoff, std::vector<Vec3> waypoints, Vec2 landing, const FlightConditions& c, double takeoff_z) {
  Flight f;
  f.takeoff = takeoff;
  f.landing = landing;
  f.waypoints = std::move(waypoints);
  // A plane's climb-out and approach are straight (fixed_wing_flight.hpp).
  if (!fixed_wing(c)) {
    f.legs = home_legs(takeoff, f.waypoints, landing, zones_of(c));
    f.legs.takeoff_z = takeoff_z;
  }
  if (c.terrain && c.terrain->grid) follow_ground(f, *c.terrain);
  time_flight(f, c);
  return f;
}

Flight refly(const Flight& flight, const FlightConditions& c) {
  Flight f = flight;
  time_flight(f, c);
  return f;
}

FlightFigures flight_figures(const Flight& f, const PowerModel& model, const FlightConditions& c) {
  if (fixed_wing(c)) return fly_fixed_wing(f.takeoff, f.waypoints, f.landing, *c.profile, c.speed_m_s, c.wind);
  return fly_mission(model, f.takeoff, f.waypoints, f.landing, c.speed_m_s, *c.profile, f.legs);
}

Flight cut_to_length(const Flight& f, double max_length_m, const FlightConditions& c) {
  if (f.empty()) return f;
  const std::vector<Vec3> flown = f.outbound_and_pattern();
  std::size_t whole = 0;
  const std::vector<Vec3> kept =
      cut_polyline(flown.front(), std::span<const Vec3>(flown).subspan(1), max_length_m, &whole);
  if (whole == flown.size() - 1) return f;
  return from_prefix(f, kept, whole, c);
}

Flight cut_to_mission_time(const Flight& f, double max_time_s, const FlightConditions& c) {
  if (f.empty() || f.timing.mission_time_s <= max_time_s) return f;
  const std::vector<Vec3> flown = f.outbound_and_pattern();
  const std::span<const Vec3> rest = std::span<const Vec3>(flown).subspan(1);
  const PathLimits limits = path_limits(*c.profile, c.speed_m_s, c.wind);
  std::vector<Vec3> prefix;
  // The mission time of the flown path cut at `length`: the takeoff, then
  // the path from the takeoff point at altitude to a stop at the cut.
  auto mission_time = [&](double length) {
    prefix.assign(1, flown.front());
    for (const Vec3& p : cut_polyline(flown.front(), rest, length)) prefix.push_back(p);
    if (fixed_wing(c)) {
      // The climb-out (the first segment) is the takeoff's; the rest is flown.
      if (prefix.size() < 3) return f.timing.takeoff_s;
      prefix.erase(prefix.begin());
      return f.timing.takeoff_s + fixed_wing_path_time(prefix, *c.profile, c.speed_m_s, c.wind);
    }
    return f.timing.takeoff_s + traverse_time(prefix, limits);
  };
  if (mission_time(0.0) > max_time_s) {
    Flight none;
    none.takeoff = f.takeoff, none.landing = f.landing;
    return none;
  }
  // The mission time of a prefix grows with its length: bisection on it.
  double total = 0.0;
  for (std::size_t i = 1; i < flown.size(); ++i) total += distance(flown[i - 1], flown[i]);
  double lo = 0.0, hi = total;
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    if (mission_time(mid) <= max_time_s) lo = mid;
    else hi = mid;
  }
  std::size_t whole = 0;
  const std::vector<Vec3> kept = cut_polyline(flown.front(), rest, lo, &whole);
  return from_prefix(f, kept, whole, c);
}

TimedPath search_path(const Flight& f, const FlightConditions& c) {
  if (fixed_wing(c)) return fixed_wing_search_path(f.takeoff, f.waypoints, *c.profile, c.speed_m_s, c.wind);
  return time_search_path(f.takeoff, f.waypoints, c.speed_m_s, *c.profile, f.legs, c.wind);
}

}  // namespace sarbench
