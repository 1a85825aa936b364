#include "core/coverage/prior_planning.hpp"

#include <stdexcept>
#include <string>

#include "core/path/inside_transit.hpp"
#include "core/path/transit.hpp"
#include "core/flight/timed_path.hpp"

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
  if (request.budget_m > 0.0) waypoints = cut_to_length(planning_start(request), waypoints, request.budget_m);
  return waypoints;
}

const ProbabilityGrid& require_prior(const CoverageRequest& request, const char* pattern) {
  if (!request.prior)
    throw std::invalid_argument(std::string("pattern ") + pattern + " plans from a target prior: the experiment has none");
  return *request.prior;
}

}  // namespace sarbench
