#include "core/coverage/prior_planning.hpp"

#include <stdexcept>
#include <string>

#include "core/coverage/leg_clock.hpp"
#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/flight.hpp"
#include "core/flight/timed_path.hpp"
#include "core/path/inside_transit.hpp"
#include "core/path/transit.hpp"

namespace sarbench {

Vec2 planning_start(const CoverageRequest& request) {
  return request.home ? *request.home : request.area.centroid();
}

TimedPath distance_path(Vec2 start, const Waypoints& waypoints) {
  TimedPath p;
  p.xy.push_back(start);
  p.s.push_back(0.0);
  p.t.push_back(0.0);
  for (const Vec3& w : waypoints) {
    const Vec2 q = xy(w);
    const double len = norm(q - p.xy.back());
    if (!(len > 1e-12)) continue;
    SegmentTiming g;
    g.length = len;
    g.v_in = g.peak = g.v_out = 1.0;
    g.time_s = len;
    p.seg.push_back(g);
    p.xy.push_back(q);
    p.s.push_back(p.s.back() + len);
    p.t.push_back(p.t.back() + len);
  }
  return p;
}

double planning_score(const ProbabilityGrid& grid, Vec2 start, const Waypoints& waypoints, double sweep_width) {
  DetectionModel m;
  m.kind = DetectionModel::Kind::disc;
  m.radius_m = 0.5 * sweep_width;
  return evaluate_search(grid, distance_path(start, waypoints), m, 1.0).pos;
}

Waypoints finish_plan(const CoverageRequest& request, Waypoints waypoints) {
  // A fleet part's region is its pieces' bounding rectangle: the pieces
  // themselves are what it flies within.
  std::vector<Ring> rings;
  if (request.whole_area)
    for (const Region& piece : request.area.searchable) rings.push_back(piece.outer());
  else
    rings = outer_rings(request.area);
  waypoints = route_inside(waypoints, rings,
                           request.whole_area ? outer_rings(*request.whole_area) : std::vector<Ring>{},
                           request.area.keep_out);
  // The takeoff leg (from a home that may lie outside): around the zones.
  if (!request.area.keep_out.empty() && !waypoints.empty()) {
    const Vec2 s = planning_start(request);
    Waypoints with_start{{s.x, s.y, waypoints.front().z}};
    with_start.insert(with_start.end(), waypoints.begin(), waypoints.end());
    waypoints = route_around(with_start, request.area.keep_out);
    waypoints.erase(waypoints.begin());
  }
  if (request.budget_m > 0.0) {
    if (const std::optional<LegClock> clock = planning_clock(request))
      waypoints = cut_to_cost(planning_start(request), waypoints, request.budget_m, *clock);
    else
      waypoints = cut_to_length(planning_start(request), waypoints, request.budget_m);
  }
  return waypoints;
}

double planned_mission_time(const CoverageRequest& request, const Waypoints& waypoints) {
  const FlightConditions c = request.flight->timing_only();
  const Vec2 base = planning_start(request);
  std::vector<Vec3> path = waypoints;
  if (cruises_as_plane(*c.profile) && !path.empty())
    path = fixed_wing_plan(base, path, {}, *c.profile, c.speed_m_s, true, c.wind).waypoints;
  return fly(base, std::move(path), base, c).timing.mission_time_s;
}

namespace {

double score_of(const CoverageRequest& request, const Waypoints& w) {
  return request.prior ? planning_score(*request.prior, planning_start(request), w, request.sweep_width) : 0.0;
}

// `w` cut where its flight fits request.budget_s (bisection on its cost on
// the clock, to a millionth).
Waypoints cut_to_fit(const CoverageRequest& request, const Waypoints& w, const LegClock& clock) {
  const Vec2 start = planning_start(request);
  double lo = 0.0, hi = clock.cost(start, w);
  Waypoints kept;
  for (int i = 0; i < 60 && hi - lo > 1e-6 * (1.0 + hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    Waypoints cut = cut_to_cost(start, w, mid, clock);
    if (cut.empty() || planned_mission_time(request, cut) <= request.budget_s) lo = mid, kept = std::move(cut);
    else hi = mid;
  }
  return kept;
}

// plan_once's plan for `planned` (the request, or it without its flight)
// fitted to request.budget_s as flown: the better (by the prior mass it
// detects) of the first plan cut where it fits and a plan made again with
// budget_m shrunk by the overrun until it fits (a few times).
Waypoints fitted(const CoverageRequest& request, CoverageRequest planned, const LegClock& clock,
                 const std::function<Waypoints(const CoverageRequest&)>& plan_once) {
  constexpr int kPlans = 4;
  const Waypoints first = plan_once(planned);
  if (first.empty() || planned_mission_time(request, first) <= request.budget_s) return first;
  const Waypoints cut = cut_to_fit(request, first, clock);
  Waypoints w = first;
  for (int k = 1; k < kPlans; ++k) {
    // The corners' slow-downs (and a plane's turns) the clock leaves out:
    // the search part's overrun shrinks the distance planned.
    const double t = planned_mission_time(request, w), t0 = planned_mission_time(request, {w.front()});
    const double room = request.budget_s - t0, flown = t - t0;
    if (!(room > 0.0) || !(flown > 0.0)) break;
    planned.budget_m *= 0.99 * std::min(1.0, room / flown);
    w = plan_once(planned);
    if (w.empty()) break;
    if (planned_mission_time(request, w) <= request.budget_s)
      return score_of(request, w) > score_of(request, cut) ? w : cut;
  }
  return cut;
}

}  // namespace

Waypoints plan_within_flight_time(const CoverageRequest& request,
                                  const std::function<Waypoints(const CoverageRequest&)>& plan_once) {
  const std::optional<LegClock> clock = planning_clock(request);
  if (!clock || !(request.budget_s > 0.0) || !(request.budget_m > 0.0)) return plan_once(request);
  // The plan by the wind's clock, and the still-air plan, each fitted; the
  // one that detects more is kept (the clock leaves the corners out, and a
  // myopic planner that shuns the headwind legs can turn more).
  Waypoints by_wind = fitted(request, request, *clock, plan_once);
  CoverageRequest still = request;
  still.flight = nullptr;
  still.budget_s = 0.0;
  Waypoints by_length = fitted(request, still, *clock, plan_once);
  if (by_length.empty()) return by_wind;
  return score_of(request, by_wind) >= score_of(request, by_length) ? by_wind : by_length;
}

const ProbabilityGrid& require_prior(const CoverageRequest& request, const char* pattern) {
  if (!request.prior)
    throw std::invalid_argument(std::string("pattern ") + pattern + " plans from a target prior: the experiment has none");
  return *request.prior;
}

}  // namespace sarbench
