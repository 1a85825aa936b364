// Parallel line (Algorithm 1) and creeping line (Algorithm 2): back-and-forth
// legs along one axis, stepping one sweep width along the other. Parallel
// line flies its search legs along the long side of the region's bounding
// box, creeping line along the short side. On a rectangle both start at
// (sw/2, sw/2) next to corner A, as Appendix B does.
// Stages: swaths (region_swaths) -> order (boustrophedon_route) -> waypoints.
#include "core/coverage/canonical_frame.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/route.hpp"

namespace sarbench {

namespace {

class Lawnmower final : public CoveragePattern {
 public:
  explicit Lawnmower(bool legs_along_long) : legs_along_long_(legs_along_long) {}

  Waypoints plan(const CoverageRequest& request) const override {
    detail::check_sweep_width(request);
    const Box2 b = request.region.bounds();
    const bool long_along_x = b.width() >= b.height();
    // Legs along x when they should follow the long side and it runs along
    // x (or the short side and it does); otherwise along y.
    const bool legs_along_x = legs_along_long_ == long_along_x;
    const TrackFrame frame = legs_along_x ? TrackFrame{{1.0, 0.0}, {0.0, 1.0}} : TrackFrame{{0.0, 1.0}, {1.0, 0.0}};
    return boustrophedon_route(region_swaths(request.region, request.sweep_width, frame), request.altitude);
  }

 private:
  bool legs_along_long_;
};

}  // namespace

PatternEntry parallel_line_entry() {
  return {"parallel_line", "IAMSAR parallel track (Algorithm 1): legs along the long side, one sweep width apart", {},
          true, [](const ParamValues&) -> std::unique_ptr<CoveragePattern> { return std::make_unique<Lawnmower>(true); }};
}

PatternEntry creeping_line_entry() {
  return {"creeping_line", "IAMSAR creeping line (Algorithm 2): legs along the short side, advancing along the long side",
          {}, true,
          [](const ParamValues&) -> std::unique_ptr<CoveragePattern> { return std::make_unique<Lawnmower>(false); }};
}

}  // namespace sarbench
