#include "core/coverage/part_by_part.hpp"

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/path/transit.hpp"

namespace sarbench {

bool part_too_small(const Region& part, double sweep_width) { return part.area() < sweep_width * sweep_width; }

namespace {

// Part k as an area of its own: its searchable pieces, every zone (the
// transits within it still go round all of them).
SearchArea part_area(const SearchArea& area, std::size_t k) {
  SearchArea a;
  a.region = area.part(k);
  a.no_fly = area.no_fly;
  a.no_fly_margin_m = area.no_fly_margin_m;
  a.keep_out = area.keep_out;
  for (std::size_t i = 0; i < area.searchable.size(); ++i)
    if (area.part_of_piece(i) == k) {
      a.searchable.push_back(area.searchable[i]);
      a.searchable_area_m2 += area.searchable[i].area();
    }
  return a;
}

double distance_to(const Region& part, Vec2 p) { return part.contains(p) ? 0.0 : part.boundary_distance(p); }

class PartByPart final : public CoveragePattern {
 public:
  explicit PartByPart(std::unique_ptr<CoveragePattern> pattern) : pattern_(std::move(pattern)) {}

  Waypoints plan(const CoverageRequest& request) const override { return plan_tracks(request).waypoints; }

  // The parts' plans joined; the transits between parts are not search
  // tracks (the parts' own marks are kept, when the pattern makes them).
  TrackedPlan plan_tracks(const CoverageRequest& request) const override {
    const SearchArea& area = request.area;
    if (area.more_parts.empty()) return pattern_->plan_tracks(request);
    std::vector<SearchArea> parts;
    std::vector<bool> pending;
    for (std::size_t k = 0; k < area.part_count(); ++k) {
      parts.push_back(part_area(area, k));
      pending.push_back(!parts.back().searchable.empty() && !part_too_small(area.part(k), request.sweep_width));
    }
    // A datum belongs to the part whose outline holds it; the others
    // search round their own default datum.
    std::size_t datum_part = parts.size();
    if (request.datum) {
      for (std::size_t k = 0; k < parts.size() && datum_part == parts.size(); ++k)
        if (ring_contains(area.part(k).outer(), *request.datum)) datum_part = k;
      if (datum_part == parts.size()) throw std::invalid_argument("the datum lies in no part of the area");
    }
    Vec2 at = request.home ? *request.home : area.centroid();
    Waypoints out;
    std::vector<bool> search;
    bool marked = false;
    for (;;) {
      std::size_t next = parts.size();
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < parts.size(); ++k)
        if (pending[k] && distance_to(area.part(k), at) < nearest) nearest = distance_to(area.part(k), at), next = k;
      if (next == parts.size()) break;
      pending[next] = false;
      CoverageRequest sub{parts[next],    request.sweep_width, request.altitude,
                          request.direction_deg, next == datum_part ? request.datum : std::nullopt,
                          request.prior,  request.budget_m,    at};
      sub.turnaround_m = request.turnaround_m;
      Waypoints path;
      std::vector<bool> marks;
      try {
        TrackedPlan p = pattern_->plan_tracks(sub);
        path = std::move(p.waypoints);
        marks = std::move(p.search);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("part " + std::to_string(next) + " of the area: " + e.what());
      }
      if (path.empty()) continue;
      marked = marked || !marks.empty();
      marks.resize(path.size() > 0 ? path.size() - 1 : 0, false);
      if (!out.empty()) {
        const double z = out.back().z;
        for (const Vec2& c : detour(xy(out.back()), xy(path.front()), area.keep_out)) append_waypoint(out, {c.x, c.y, z});
      }
      append_waypoint(out, path.front());
      // The transit from the last part: the segments added so far.
      search.resize(out.size() > 0 ? out.size() - 1 : 0, false);
      out.insert(out.end(), path.begin() + 1, path.end());
      search.insert(search.end(), marks.begin(), marks.end());
      at = xy(out.back());
    }
    if (out.empty()) throw std::invalid_argument("every part of the area is smaller than one sweep-width square");
    if (!marked) search.clear();
    return {std::move(out), std::move(search)};
  }


 private:
  std::unique_ptr<CoveragePattern> pattern_;
};

}  // namespace

std::unique_ptr<CoveragePattern> part_by_part(std::unique_ptr<CoveragePattern> pattern) {
  return std::make_unique<PartByPart>(std::move(pattern));
}

}  // namespace sarbench
