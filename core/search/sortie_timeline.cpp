#include "core/search/sortie_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/fixed_wing_sorties.hpp"

namespace sarbench {

double sortie_start_s(const SortiePlan& plan, std::size_t k, double swap_time_s) {
  double start = 0.0;
  for (std::size_t j = 0; j < k && j < plan.sorties.size(); ++j)
    start += plan.sorties[j].flight.timing.flight_time_s + swap_time_s;
  return start;
}

namespace {

// Appends segments [from, end) of `p` (and their end vertices) to `out`,
// their times shifted by `shift`.
void append(TimedPath& out, const TimedPath& p, std::size_t from, double shift) {
  for (std::size_t i = from; i < p.segments(); ++i) {
    if (out.xy.empty()) {
      out.xy.push_back(p.xy[i]);
      if (!p.z.empty()) out.z.push_back(p.z[i]);
      out.s.push_back(0.0);
      out.t.push_back(p.t[i] + shift);
    } else {
      // This segment's start is the last vertex: its time is this sortie's.
      out.t.back() = p.t[i] + shift;
    }
    out.seg.push_back(p.seg[i]);
    out.xy.push_back(p.xy[i + 1]);
    if (!p.z.empty()) out.z.push_back(p.z[i + 1]);
    out.s.push_back(out.s.back() + p.seg[i].length);
    out.t.push_back(p.t[i + 1] + shift);
  }
}

// The first vertex of `p` from `from` on at `resume` (a sortie's piece
// starts there); at height `z` too unless NaN (a terrain-following
// transit may end over the resume point at another height).
std::size_t resume_vertex(const TimedPath& p, Vec2 resume, std::size_t from,
                          double z = std::numeric_limits<double>::quiet_NaN()) {
  std::size_t j = std::min(from, p.xy.size());
  auto at_resume = [&](std::size_t i) {
    return norm(p.xy[i] - resume) <= 1e-6 && (std::isnan(z) || p.z.empty() || std::abs(p.z[i] - z) <= 0.5 * kResumeStep_m);
  };
  while (j < p.xy.size() && !at_resume(j)) ++j;
  if (j == p.xy.size()) throw std::logic_error("time_sortie_search: a sortie's path misses its resume point");
  return j;
}

// An empty timeline starts at vertex j of `p`.
void start_at(TimedPath& out, const TimedPath& p, std::size_t j, double shift) {
  if (out.xy.empty() && j < p.segments()) {
    out.xy.push_back(p.xy[j]);
    if (!p.z.empty()) out.z.push_back(p.z[j]);
    out.s.push_back(0.0);
    out.t.push_back(p.t[j] + shift);
  }
}

}  // namespace

TimedPath time_sortie_search(const Flight& single, const SortiePlan& plan, const FlightConditions& conditions) {
  if (plan.sorties.size() <= 1) return search_path(single, conditions);
  const double mission_speed = conditions.speed_m_s;
  const VehicleProfile& profile = *conditions.profile;
  TimedPath out;
  double start = 0.0;
  const bool plane = cruises_as_plane(profile);  // a plane's or a VTOL's flown path
  for (std::size_t k = 0; k < plan.sorties.size(); ++k) {
    const Sortie& s = plan.sorties[k];
    if (!s.waypoints.empty() && plane) {
      // The climb-out searches on the first sortie, as the single flight's;
      // later ones search from where they turn onto the path.
      const TimedPath p = fixed_wing_search_path(s.takeoff, fixed_wing_sortie_path(s), profile, mission_speed,
                                                 conditions.wind);
      const std::size_t j = k == 0 ? 0 : resume_vertex(p, xy(s.waypoints.front()), 1);
      if (k == 0) out.takeoff_s = p.takeoff_s;
      start_at(out, p, j, start);
      append(out, p, j, start);
    } else if (!s.waypoints.empty()) {
      if (k == 0) {
        // From home as the single flight flies it (its home leg searches).
        const TimedPath p = time_search_path(single.takeoff, s.waypoints, mission_speed, profile, s.legs);
        append(out, p, 0, start);
        out.takeoff_s = p.takeoff_s;
      } else {
        // Out from the base round the zones (not searching; over terrain
        // from its own ground, following it as the pattern does), then the piece.
        const TimedPath p = time_search_path(s.takeoff, s.waypoints, mission_speed, profile, s.legs);
        // The piece starts at the first vertex at its resume point.
        const std::size_t j = resume_vertex(p, xy(s.waypoints.front()), 0, s.waypoints.front().z);
        start_at(out, p, j, start);
        append(out, p, j, start);
      }
    }
    start += s.flight.timing.flight_time_s + profile.swap_time_s;
  }
  return out;
}

}  // namespace sarbench
