#include "core/coverage/leg_clock.hpp"

#include <cmath>
#include <limits>

#include "core/coverage/coverage_pattern.hpp"
#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/flight.hpp"
#include "core/kinematics/speed_profile.hpp"

namespace sarbench {

LegClock::LegClock(Vec2 wind, double speed, bool plane, double max_airspeed)
    : wind_(wind), speed_(speed), max_airspeed_(max_airspeed), plane_(plane) {}

double LegClock::per_metre(Vec2 dir) const {
  const double ground = plane_ ? fixed_wing_ground_speed(speed_, dir, wind_)
                               : std::min(speed_, wind_speed_cap({dir.x, dir.y, 0.0}, wind_, max_airspeed_));
  return ground > 0.0 ? speed_ / ground : std::numeric_limits<double>::infinity();
}

double LegClock::cost(Vec2 a, Vec2 b) const {
  const Vec2 d = b - a;
  const double len = norm(d);
  if (!(len > 0.0)) return 0.0;
  return len * per_metre((1.0 / len) * d);
}

double LegClock::cost(Vec2 start, const Waypoints& points) const {
  double c = 0.0;
  Vec2 at = start;
  for (const Vec3& p : points) c += cost(at, xy(p)), at = xy(p);
  return c;
}

std::optional<LegClock> planning_clock(const CoverageRequest& request) {
  const FlightConditions* f = request.flight;
  if (!f || !f->profile || (f->wind.x == 0.0 && f->wind.y == 0.0)) return std::nullopt;
  if (request.budget_m > 0.0 && !(request.budget_s > 0.0)) return std::nullopt;  // a path-length budget
  const VehicleProfile& p = *f->profile;
  return LegClock(f->wind, flown_speed(p, f->speed_m_s), cruises_as_plane(p), p.max_speed_xy_m_s);
}

Waypoints cut_to_cost(Vec2 start, const Waypoints& points, double budget, const LegClock& clock) {
  Waypoints out;
  Vec2 at = start;
  double used = 0.0;
  for (const Vec3& p : points) {
    const double c = clock.cost(at, xy(p));
    if (used + c <= budget) {
      out.push_back(p);
      used += c;
      at = xy(p);
      continue;
    }
    const Vec3 from = out.empty() ? Vec3{start.x, start.y, p.z} : out.back();
    const double k = c > 0.0 && std::isfinite(c) ? (budget - used) / c : 0.0;
    const Vec3 cut = from + k * (p - from);
    if (out.empty() || distance(out.back(), cut) > 1e-9) out.push_back(cut);
    return out;
  }
  return out;
}

}  // namespace sarbench
