// Parallel line (Algorithm 1) and creeping line (Algorithm 2): back-and-forth
// legs along one axis, stepping one sweep width along the other. Parallel
// line flies its search legs along the long side of the region's bounding
// box, creeping line along the short side. On a rectangle both start at
// (sw/2, sw/2) next to corner A, as Appendix B does.
// Stages: swaths (region_swaths) -> order (boustrophedon_route) -> waypoints.
#include "core/coverage/canonical_frame.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/route.hpp"
#include "core/path/transit.hpp"
#include "core/coverage/zone_contours.hpp"

#include <stdexcept>

namespace sarbench {

namespace {

class Lawnmower final : public CoveragePattern {
 public:
  explicit Lawnmower(bool legs_along_long) : legs_along_long_(legs_along_long) {}

  Waypoints plan(const CoverageRequest& request) const override {
    detail::check_sweep_width(request);
    TrackFrame frame;
    if (request.direction_deg) {
      // The legs of a creeping line cross those of a parallel track.
      frame = TrackFrame::at_angle(*request.direction_deg + (legs_along_long_ ? 0.0 : 90.0));
    } else {
      const Box2 b = request.region().bounds();
      const bool long_along_x = b.width() >= b.height();
      // Legs along x when they should follow the long side and it runs
      // along x (or the short side and it does); otherwise along y.
      const bool legs_along_x = legs_along_long_ == long_along_x;
      frame = legs_along_x ? TrackFrame{{1.0, 0.0}, {0.0, 1.0}} : TrackFrame{{0.0, 1.0}, {1.0, 0.0}};
    }
    if (request.area.keep_out.empty()) {
      if (const auto box = box_tracks(request.area.searchable, request.sweep_width, frame)) {
        // The thesis case, straight to waypoints (the same as the route of
        // its swaths below, without building them): tracks in order,
        // alternating direction.
        Waypoints out;
        out.reserve(2 * box->positions.size());
        bool forward = true;
        for (double t : box->positions) {
          const Vec2 a = frame.point(forward ? box->first : box->leg_end, box->lo + t);
          const Vec2 b = frame.point(forward ? box->leg_end : box->first, box->lo + t);
          append_waypoint(out, {a.x, a.y, request.altitude});
          append_waypoint(out, {b.x, b.y, request.altitude});
          forward = !forward;
        }
        return out;
      }
    }
    auto tracks = region_swaths(request.area.searchable, request.sweep_width, frame);
    if (!request.area.keep_out.empty()) {
      // Legs stretched to the band's reach stop at the no-fly zones.
      for (auto& track : tracks) {
        std::vector<Swath> kept;
        for (const Swath& s : track)
          for (const auto& [a, b] : outside_zones(request.area.keep_out, s.start, s.end)) kept.push_back({a, b});
        track = std::move(kept);
      }
      std::erase_if(tracks, [](const auto& t) { return t.empty(); });
    }
    if (tracks.empty()) throw std::invalid_argument("no track fits the area at this sweep width");
    // One convex part: every track is one swath, one cell (the thesis case).
    const bool convex_box = request.area.searchable.size() == 1 && request.area.searchable.front().as_rectangle();
    if (convex_box && request.area.keep_out.empty()) return boustrophedon_route(tracks, request.altitude);
    Waypoints path = cell_route(boustrophedon_cells(tracks, frame), request.altitude);
    append_zone_contours(path, request.area, request.sweep_width, request.altitude);
    return route_around(path, request.area.keep_out);
  }

 private:
  bool legs_along_long_;
};

}  // namespace

PatternEntry parallel_line_entry() {
  return {"parallel_line", "IAMSAR parallel track (Algorithm 1): legs along the long side, one sweep width apart", {},
          true, [](const ParamValues&) -> std::unique_ptr<CoveragePattern> { return std::make_unique<Lawnmower>(true); },
          /*directional=*/true};
}

PatternEntry creeping_line_entry() {
  return {"creeping_line", "IAMSAR creeping line (Algorithm 2): legs along the short side, advancing along the long side",
          {}, true,
          [](const ParamValues&) -> std::unique_ptr<CoveragePattern> { return std::make_unique<Lawnmower>(false); },
          /*directional=*/true};
}

// Registered beside its code (core/coverage/pattern_registry.hpp).
static const BuiltInPattern kParallelLine{10, parallel_line_entry};
static const BuiltInPattern kCreepingLine{20, creeping_line_entry};

}  // namespace sarbench
