#include "core/search/probability_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace sarbench {

double ProbabilityGrid::total() const { return std::accumulate(mass.begin(), mass.end(), 0.0); }

std::array<double, 4> isrid_quartiles_m(const std::string& terrain, const std::string& climate) {
  // ../shared/reference/FACTS.md 6.4 (Koester, hikers), km.
  if (climate == "temperate" && terrain == "mountainous") return {1100, 3100, 5800, 18300};
  if (climate == "temperate" && terrain == "flat") return {600, 1800, 3200, 9900};
  if (climate == "dry" && terrain == "mountainous") return {1600, 3200, 6500, 19300};
  if (climate == "dry" && terrain == "flat") return {1300, 2100, 6600, 13100};
  throw std::invalid_argument("no ISRID hiker quartiles for terrain \"" + terrain + "\", climate \"" + climate + "\"");
}

namespace {
constexpr std::array<double, 5> kLevels = {0.0, 0.25, 0.5, 0.75, 0.95};
}

double IsridRings::max_radius() const { return q[3] + 0.05 * (q[3] - q[2]) / 0.20; }

double IsridRings::cdf(double r) const {
  if (r <= 0.0) return 0.0;
  double lo = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    if (r <= q[i]) return kLevels[i] + (kLevels[i + 1] - kLevels[i]) * (r - lo) / (q[i] - lo);
    lo = q[i];
  }
  return std::min(1.0, 0.95 + 0.20 * (r - q[3]) / (q[3] - q[2]));
}

double IsridRings::density(double r) const {
  if (r < 0.0) return 0.0;
  double lo = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    if (r <= q[i]) return (kLevels[i + 1] - kLevels[i]) / (q[i] - lo);
    lo = q[i];
  }
  return r <= max_radius() ? 0.20 / (q[3] - q[2]) : 0.0;
}

double IsridRings::quantile(double u) const {
  double lo = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    if (u <= kLevels[i + 1]) return lo + (q[i] - lo) * (u - kLevels[i]) / (kLevels[i + 1] - kLevels[i]);
    lo = q[i];
  }
  return std::min(max_radius(), q[3] + (u - 0.95) / 0.20 * (q[3] - q[2]));
}

double TargetPrior::density(Vec2 p) const {
  switch (kind) {
    case Kind::gaussian: {
      const double a = rotation_deg * std::numbers::pi / 180.0;
      const Vec2 d = p - centre;
      const double u = std::cos(a) * d.x + std::sin(a) * d.y, v = -std::sin(a) * d.x + std::cos(a) * d.y;
      return std::exp(-0.5 * (u * u / (sigma_x_m * sigma_x_m) + v * v / (sigma_y_m * sigma_y_m))) /
             (2.0 * std::numbers::pi * sigma_x_m * sigma_y_m);
    }
    case Kind::isrid: {
      const double r = norm(p - centre);
      return r > 0.0 ? rings.density(r) / (2.0 * std::numbers::pi * r) : 0.0;
    }
    default:
      return 0.0;
  }
}

std::shared_ptr<const ProbabilityGrid> TargetPrior::grid_for(const SearchArea& area) const {
  if (kind == Kind::raster) return raster;
  auto g = std::make_shared<ProbabilityGrid>();
  const Box2 b = area.bounds();
  g->cell_m = grid_m;
  g->origin = b.min;
  g->cols = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(b.width() / grid_m - 1e-9)));
  g->rows = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(b.height() / grid_m - 1e-9)));
  g->mass.assign(g->cols * g->rows, 0.0);
  if (kind == Kind::uniform) {
    std::size_t inside = 0;
    for (std::size_t r = 0; r < g->rows; ++r)
      for (std::size_t c = 0; c < g->cols; ++c)
        if (parts_contain(area.searchable, g->centre(r, c), 0.0)) g->mass[r * g->cols + c] = 1.0, ++inside;
    if (inside == 0) throw std::invalid_argument("no grid cell centre lies in the searchable area (grid_m too large)");
    for (double& m : g->mass) m /= static_cast<double>(inside);
    return g;
  }
  // Continuous densities: the mean of 4 x 4 points per cell times its area
  // (the ISRID density is singular at the planning point; the sub-points
  // never fall on it).
  constexpr int k = 4;
  const double a = grid_m * grid_m / (k * k);
  for (std::size_t r = 0; r < g->rows; ++r)
    for (std::size_t c = 0; c < g->cols; ++c) {
      const Vec2 corner{g->origin.x + static_cast<double>(c) * grid_m, g->origin.y + static_cast<double>(r) * grid_m};
      double sum = 0.0;
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j)
          sum += density({corner.x + (j + 0.5) * grid_m / k, corner.y + (i + 0.5) * grid_m / k});
      g->mass[r * g->cols + c] = sum * a;
    }
  return g;
}

std::vector<Vec2> sample_targets(const TargetPrior& prior, const SearchArea& area, std::size_t n, Rng& rng) {
  std::vector<Vec2> out;
  out.reserve(n);
  switch (prior.kind) {
    case TargetPrior::Kind::uniform: {
      const Box2 b = area.bounds();
      while (out.size() < n) {
        const Vec2 p{rng.uniform(b.min.x, b.max.x), rng.uniform(b.min.y, b.max.y)};
        if (parts_contain(area.searchable, p, 0.0)) out.push_back(p);
      }
      break;
    }
    case TargetPrior::Kind::gaussian: {
      const double a = prior.rotation_deg * std::numbers::pi / 180.0;
      while (out.size() < n) {
        // Box-Muller from our own uniform stream (portable across libraries).
        const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
        const double rad = std::sqrt(-2.0 * std::log(u1));
        const double zu = rad * std::cos(2.0 * std::numbers::pi * u2) * prior.sigma_x_m;
        const double zv = rad * std::sin(2.0 * std::numbers::pi * u2) * prior.sigma_y_m;
        out.push_back({prior.centre.x + std::cos(a) * zu - std::sin(a) * zv,
                       prior.centre.y + std::sin(a) * zu + std::cos(a) * zv});
      }
      break;
    }
    case TargetPrior::Kind::isrid: {
      while (out.size() < n) {
        const double r = prior.rings.quantile(rng.uniform());
        const double b = 2.0 * std::numbers::pi * rng.uniform();
        out.push_back({prior.centre.x + r * std::cos(b), prior.centre.y + r * std::sin(b)});
      }
      break;
    }
    case TargetPrior::Kind::raster: {
      const ProbabilityGrid& grid = prior.raster_uncropped ? *prior.raster_uncropped : *prior.raster;
      std::vector<double> cdf(grid.mass.size());
      std::partial_sum(grid.mass.begin(), grid.mass.end(), cdf.begin());
      const double total = cdf.empty() ? 0.0 : cdf.back();
      if (!(total > 0.0)) break;
      while (out.size() < n) {
        const double u = rng.uniform() * total;
        std::size_t i = static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
        i = std::min(i, cdf.size() - 1);
        while (grid.mass[i] <= 0.0 && i > 0) --i;  // rounding at a zero run: the cell that holds u
        const std::size_t row = i / grid.cols, col = i % grid.cols;
        out.push_back({grid.origin.x + (static_cast<double>(col) + rng.uniform()) * grid.cell_m,
                       grid.origin.y + (static_cast<double>(row) + rng.uniform()) * grid.cell_m});
      }
      break;
    }
  }
  return out;
}

bool target_findable(const TargetPrior& prior, const SearchArea& area, const ProbabilityGrid& grid, Vec2 p) {
  if (!parts_contain(area.searchable, p, 0.0)) return false;
  if (prior.kind != TargetPrior::Kind::raster) return true;
  const double c = std::floor((p.x - grid.origin.x) / grid.cell_m), r = std::floor((p.y - grid.origin.y) / grid.cell_m);
  if (c < 0.0 || r < 0.0 || c >= static_cast<double>(grid.cols) || r >= static_cast<double>(grid.rows)) return false;
  return grid.at(static_cast<std::size_t>(r), static_cast<std::size_t>(c)) > 0.0;
}

std::vector<char> searchable_cells(const ProbabilityGrid& grid, const SearchArea& area) {
  std::vector<char> out(grid.mass.size(), 0);
  const Box2 b = area.bounds();
  const auto first = [&](double lo, double o) {
    return static_cast<std::size_t>(std::max(0.0, std::floor((lo - o) / grid.cell_m)));
  };
  const std::size_t r0 = first(b.min.y, grid.origin.y), c0 = first(b.min.x, grid.origin.x);
  for (std::size_t r = r0; r < grid.rows; ++r) {
    if (grid.centre(r, 0).y > b.max.y) break;
    for (std::size_t c = c0; c < grid.cols; ++c) {
      const Vec2 p = grid.centre(r, c);
      if (p.x > b.max.x) break;
      if (parts_contain(area.searchable, p, 0.0)) out[r * grid.cols + c] = 1;
    }
  }
  return out;
}

ProbabilityGrid restricted_to(const ProbabilityGrid& grid, const SearchArea& area) {
  ProbabilityGrid out = grid;
  const std::vector<char> in = searchable_cells(grid, area);
  for (std::size_t i = 0; i < out.mass.size(); ++i)
    if (!in[i]) out.mass[i] = 0.0;
  return out;
}

double probability_of_area(const ProbabilityGrid& grid, const SearchArea& area) {
  // The mass of the cells searchable_cells marks, the cells pos counts.
  const std::vector<char> in = searchable_cells(grid, area);
  double sum = 0.0;
  for (std::size_t i = 0; i < grid.mass.size(); ++i)
    if (in[i] && grid.mass[i] > 0.0) sum += grid.mass[i];
  return sum;
}

void crop_to_circle(ProbabilityGrid& grid, Vec2 centre, double radius_m) {
  for (std::size_t r = 0; r < grid.rows; ++r)
    for (std::size_t c = 0; c < grid.cols; ++c)
      if (norm(grid.centre(r, c) - centre) > radius_m) grid.mass[r * grid.cols + c] = 0.0;
}

}  // namespace sarbench
