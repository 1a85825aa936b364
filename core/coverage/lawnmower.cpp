// Parallel line (Algorithm 1) and creeping line (Algorithm 2): back-and-forth
// legs along one axis, stepping one sweep width along the other. Parallel
// line flies its search legs along the long side of the area, creeping line
// along the short side, in the shortest of the pattern's own frames (the
// axes, the fewest tracks, the dominant edge direction: sweep_frame.hpp).
// On a rectangle both start at (sw/2, sw/2) next to corner A, as Appendix B
// does.
// Stages: swaths (band_swaths) -> cells (boustrophedon_cells) -> order
// (cell_order) -> waypoints, each search track marked (TrackedPlan).
#include "core/coverage/canonical_frame.hpp"
#include "core/coverage/band_swaths.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/route.hpp"
#include "core/coverage/sweep_frame.hpp"
#include "core/coverage/swept_coverage.hpp"
#include "core/path/transit.hpp"
#include "core/coverage/zone_contours.hpp"
#include "core/geometry/path_metrics.hpp"

#include <optional>
#include <stdexcept>

namespace sarbench {

namespace {

// Waypoints with a flag per segment (TrackedPlan), appended one by one;
// a point that repeats the last one is dropped with its segment.
class TrackedPath {
 public:
  explicit TrackedPath(double altitude) : altitude_(altitude) {}
  void add(Vec2 p, bool search) {
    const std::size_t n = plan_.waypoints.size();
    append_waypoint(plan_.waypoints, {p.x, p.y, altitude_});
    if (n > 0 && plan_.waypoints.size() > n) plan_.search.push_back(search);
  }
  Vec2 last() const { return xy(plan_.waypoints.back()); }
  TrackedPlan take() { return std::move(plan_); }

 private:
  double altitude_;
  TrackedPlan plan_;
};

// The tracks in the order flown, each entered at speed from `turnaround`
// before its start and left as far past its end (straight on, stopping
// short of a zone); 0: none.
void fly_tracks(TrackedPath& out, const std::vector<Swath>& legs, double turnaround, const std::vector<Ring>& zones) {
  // Where a turnaround from p in direction d ends, short of any zone.
  auto beyond = [&](Vec2 p, Vec2 d) {
    const Vec2 q = p + turnaround * d;
    if (zones.empty()) return q;
    const auto clear = outside_zones(zones, p, q);
    return clear.empty() ? p : clear.front().second;
  };
  for (const Swath& leg : legs) {
    const double len = norm(leg.end - leg.start);
    if (turnaround > 0.0 && len > 0.0) {
      const Vec2 d = (1.0 / len) * (leg.end - leg.start);
      out.add(beyond(leg.start, -1.0 * d), false);
      out.add(leg.start, false);
      out.add(leg.end, true);
      out.add(beyond(leg.end, d), false);
    } else {
      out.add(leg.start, false);
      out.add(leg.end, true);
    }
  }
}

// The plan with every segment that would enter a zone replaced by its
// detour (route_around), the detours marked as transits.
TrackedPlan routed_around(TrackedPlan plan, const std::vector<Ring>& zones) {
  const Waypoints& w = plan.waypoints;
  if (zones.empty() || w.size() < 2) return plan;
  TrackedPlan out;
  out.waypoints.reserve(w.size());
  out.waypoints.push_back(w.front());
  auto add = [&](Vec3 p, bool search) {
    const std::size_t n = out.waypoints.size();
    append_waypoint(out.waypoints, p);
    if (out.waypoints.size() > n) out.search.push_back(search);
  };
  for (std::size_t i = 1; i < w.size(); ++i) {
    const std::vector<Vec2> corners = detour(xy(w[i - 1]), xy(w[i]), zones);
    for (const Vec2& c : corners) add({c.x, c.y, w[i - 1].z}, false);
    add(w[i], corners.empty() && plan.search[i - 1]);
  }
  return out;
}

class Lawnmower final : public CoveragePattern {
 public:
  explicit Lawnmower(bool legs_along_long) : legs_along_long_(legs_along_long) {}

  Waypoints plan(const CoverageRequest& request) const override { return plan_tracks(request).waypoints; }

  TrackedPlan plan_tracks(const CoverageRequest& request) const override {
    detail::check_sweep_width(request);
    if (!(request.turnaround_m >= 0.0)) throw std::invalid_argument("turnaround_m must be at least 0");
    // The legs of a creeping line cross those of a parallel track.
    if (request.direction_deg)
      return plan_in(request, TrackFrame::at_angle(*request.direction_deg + (legs_along_long_ ? 0.0 : 90.0)));
    // The thesis case (an axis-aligned rectangle, no zones) has the axes as
    // its only own frame: straight to it.
    if (request.area.keep_out.empty() && request.area.searchable.size() == 1) {
      const Box2 b = request.area.searchable.front().bounds();
      const bool legs_along_x = legs_along_long_ == (b.width() >= b.height());
      const TrackFrame axes = legs_along_x ? TrackFrame{{1.0, 0.0}, {0.0, 1.0}} : TrackFrame{{0.0, 1.0}, {1.0, 0.0}};
      if (box_tracks(request.area.searchable, request.sweep_width, axes)) return plan_in(request, axes);
    }
    // Its own frames (sweep_frame.hpp): the shortest flight of them, the
    // first of equals (the axes keep a tie).
    const std::vector<TrackFrame> frames = own_track_frames(request.area.searchable, request.sweep_width, legs_along_long_);
    TrackedPlan best = plan_in(request, frames.front());
    double shortest = path_length(best.waypoints);
    for (std::size_t k = 1; k < frames.size(); ++k) {
      TrackedPlan p = plan_in(request, frames[k]);
      if (const double len = path_length(p.waypoints); len < shortest) best = std::move(p), shortest = len;
    }
    return best;
  }

 private:
  TrackedPlan plan_in(const CoverageRequest& request, const TrackFrame& frame) const {
    const std::vector<Ring>& zones = request.area.keep_out;
    TrackedPath out(request.altitude);
    if (zones.empty()) {
      if (const auto box = box_tracks(request.area.searchable, request.sweep_width, frame)) {
        // The thesis case, straight to its legs (the same as the order of
        // its swaths below, without building them): tracks in order,
        // alternating direction.
        std::vector<Swath> legs;
        legs.reserve(box->positions.size());
        bool forward = true;
        for (double t : box->positions) {
          const Vec2 a = frame.point(forward ? box->first : box->leg_end, box->lo + t);
          const Vec2 b = frame.point(forward ? box->leg_end : box->first, box->lo + t);
          legs.push_back({a, b});
          forward = !forward;
        }
        fly_tracks(out, legs, request.turnaround_m, zones);
        return out.take();
      }
      // One rectangle in a turned frame: every track is one swath, one cell.
      if (request.area.searchable.size() == 1 && request.area.searchable.front().as_rectangle()) {
        const auto tracks = region_swaths(request.area.searchable, request.sweep_width, frame);
        fly_tracks(out, boustrophedon_order(tracks), request.turnaround_m, zones);
        return out.take();
      }
    }
    // Anything else: each track flies over every piece of the area under
    // its band (core/coverage/band_swaths.hpp), so that no strip along a
    // bay's foot or below a hole is left between two tracks; of the two
    // placements of the tracks, the shorter flight.
    std::optional<TrackedPlan> best;
    for (auto& tracks : band_swath_choices(request.area.searchable, request.sweep_width, frame)) {
      TrackedPlan p = plan_tracks_in(request, frame, std::move(tracks));
      // The lattice keeps a tie (within rounding: the same tracks a hair apart).
      if (!best || path_length(p.waypoints) < path_length(best->waypoints) * (1.0 - 1e-9)) best = std::move(p);
    }
    return std::move(*best);
  }

  TrackedPlan plan_tracks_in(const CoverageRequest& request, const TrackFrame& frame,
                             std::vector<std::vector<Swath>> tracks) const {
    const std::vector<Ring>& zones = request.area.keep_out;
    TrackedPath out(request.altitude);
    if (!zones.empty()) {
      // Legs stretched to the band's reach stop at the no-fly zones; the
      // contour pass sees what the zones' edges leave.
      for (auto& track : tracks) {
        std::vector<Swath> kept;
        for (const Swath& s : track)
          for (const auto& [a, b] : outside_zones(zones, s.start, s.end)) kept.push_back({a, b});
        track = std::move(kept);
      }
      std::erase_if(tracks, [](const auto& t) { return t.empty(); });
    }
    if (tracks.empty()) throw std::invalid_argument("no track fits the area at this sweep width");
    const std::vector<Swath> legs = cell_order(boustrophedon_cells(tracks, frame));
    fly_tracks(out, legs, request.turnaround_m, zones);
    // The contour passes round the zones, where the tracks leave the strip
    // along a zone unseen, search too; the way to each is a transit.
    std::vector<std::array<Vec2, 4>> seen;
    seen.reserve(legs.size());
    for (const Swath& leg : legs) seen.push_back(leg_footprint(leg.start, leg.end, request.sweep_width / 2.0));
    for (const std::vector<Vec2>& piece : zone_contour_pieces(request.area, request.sweep_width, out.last(), seen)) {
      out.add(piece.front(), false);
      for (std::size_t k = 1; k < piece.size(); ++k) out.add(piece[k], true);
    }
    return routed_around(out.take(), zones);
  }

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
