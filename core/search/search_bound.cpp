#include "core/search/search_bound.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

namespace sarbench {

SearchBounds search_bounds(const ProbabilityGrid& grid, double length_m, double reach_m, std::size_t paths) {
  SearchBounds b;
  const double k = static_cast<double>(std::max<std::size_t>(paths, 1)), c = grid.cell_m;
  b.swept_area_m2 = 2.0 * reach_m * length_m + k * std::numbers::pi * reach_m * reach_m;
  const double big = reach_m + c / std::numbers::sqrt2;
  b.centres_max = (2.0 * big * length_m + k * std::numbers::pi * big * big) / (c * c);
  std::vector<double> m(grid.mass.begin(), grid.mass.end());
  std::sort(m.begin(), m.end(), std::greater<>());
  // The heaviest `cells` cells, the last one fractional.
  auto heaviest = [&](double cells) {
    double sum = 0.0;
    for (std::size_t i = 0; i < m.size() && cells > 0.0; ++i, cells -= 1.0) sum += std::min(1.0, cells) * m[i];
    return sum;
  };
  b.area = heaviest(b.swept_area_m2 / (c * c));
  b.centres = heaviest(std::floor(b.centres_max));
  return b;
}

}  // namespace sarbench
