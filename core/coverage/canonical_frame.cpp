#include "core/coverage/canonical_frame.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sarbench::detail {

void check_sweep_width(const CoverageRequest& request) {
  const Box2 b = request.area.bounds();
  const double short_side = std::min(b.width(), b.height());
  if (!(request.sweep_width > 0.0) || request.sweep_width > short_side * (1.0 + 1e-12))
    throw std::invalid_argument("sweep width must be positive and at most the short side");
}

const Rectangle& rectangle_of(const CoverageRequest& request, const char* pattern) {
  if (!request.area.more_parts.empty() || !request.area.region.as_rectangle() || !request.area.keep_out.empty() ||
      request.datum)
    throw std::invalid_argument(std::string(pattern) +
                                " needs a rectangular region (length_m x breadth_m) without no-fly zones and a centred datum");
  check_sweep_width(request);
  return *request.area.region.as_rectangle();
}

}  // namespace sarbench::detail
