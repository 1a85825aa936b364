#include "core/coverage/canonical_frame.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sarbench::detail {

void check_sweep_width(const CoverageRequest& request) {
  if (!(request.sweep_width > 0.0) || !std::isfinite(request.sweep_width))
    throw std::invalid_argument("sweep width must be positive");
  // The thesis rectangles keep their check (their patterns are written for
  // sweeps no wider than the short side).
  const auto& r = request.area.region.as_rectangle();
  if (r && request.area.more_parts.empty() && request.sweep_width > r->short_side() * (1.0 + 1e-12))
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
