#pragma once
// Where the lost person probably is: a probability mass per cell of a
// regular grid (x east, y north, row 0 the southern edge), evaluated at the
// cell centres. Every prior becomes one: a raster on its own cells (as
// SAREnv scores), continuous priors (uniform, gaussian, ISRID rings) on a
// grid over the region's bounding box whose cell size the scenario sets.
// Sampling draws targets from the prior itself (continuous priors exactly,
// rasters by cell then uniformly inside it).
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/random/rng.hpp"
#include "core/region/search_area.hpp"

namespace sarbench {

struct ProbabilityGrid {
  Vec2 origin;           // south-west corner of cell (row 0, col 0)
  double cell_m = 1.0;
  std::size_t cols = 0, rows = 0;
  std::vector<double> mass;  // rows x cols, row-major, row 0 south
  Vec2 centre(std::size_t row, std::size_t col) const {
    return {origin.x + (static_cast<double>(col) + 0.5) * cell_m, origin.y + (static_cast<double>(row) + 0.5) * cell_m};
  }
  double at(std::size_t row, std::size_t col) const { return mass[row * cols + col]; }
  double total() const;
  Box2 bounds() const {
    return {origin, {origin.x + static_cast<double>(cols) * cell_m, origin.y + static_cast<double>(rows) * cell_m}};
  }
};

// The ISRID lost-person distance quartiles (hikers, Koester): the 25, 50,
// 75 and 95 % distances from the initial planning point in metres, for
// terrain "flat" | "mountainous" and climate "temperate" | "dry". Throws
// std::invalid_argument for another category.
std::array<double, 4> isrid_quartiles_m(const std::string& terrain, const std::string& climate);

// The distance distribution ISRID's quartiles define: its CDF is piecewise
// linear through (0, 0), (q25, .25), (q50, .5), (q75, .75), (q95, .95) and
// continues with the last piece's slope to 1.
struct IsridRings {
  std::array<double, 4> q{};
  double cdf(double r) const;
  double density(double r) const;  // dF/dr
  double quantile(double u) const;
  double max_radius() const;
};

struct TargetPrior {
  enum class Kind { uniform, gaussian, isrid, raster } kind = Kind::uniform;
  // gaussian
  Vec2 centre;
  double sigma_x_m = 0.0, sigma_y_m = 0.0, rotation_deg = 0.0;
  // isrid
  IsridRings rings;
  // raster: the grid itself (normalised to total 1 before any crop), and
  // under a crop the whole raster targets are drawn from (null: no crop)
  std::shared_ptr<const ProbabilityGrid> raster;
  std::shared_ptr<const ProbabilityGrid> raster_uncropped;
  // cell size of the grid continuous priors are evaluated on
  double grid_m = 5.0;
  // Probability density at p (per m^2) for the continuous kinds.
  double density(Vec2 p) const;
  // The prior on a grid for `area` (the raster as it is; others over the
  // bounding box of all its parts, uniform restricted to the searchable
  // pieces).
  std::shared_ptr<const ProbabilityGrid> grid_for(const SearchArea& area) const;
};

// n targets drawn from the whole prior, the distribution `pos` is a share
// of (uniform: over the searchable parts; gaussian and ISRID: over the
// plane; raster: a cell of the uncropped raster by its mass, then uniformly
// inside it).
std::vector<Vec2> sample_targets(const TargetPrior& prior, const SearchArea& area, std::size_t n, Rng& rng);

// Whether a drawn target can be found at all: it lies in the searchable
// parts and, for a raster, in a cell the crop kept (mass > 0 on `grid`).
// The found share of targets drawn by sample_targets then estimates `pos`
// (which counts the same mass: the searchable cells of the cropped grid).
bool target_findable(const TargetPrior& prior, const SearchArea& area, const ProbabilityGrid& grid, Vec2 p);

// Per cell of `grid`, whether its centre lies in the searchable parts.
std::vector<char> searchable_cells(const ProbabilityGrid& grid, const SearchArea& area);

// The grid with the mass of cells whose centres lie outside the
// searchable parts set to zero (what a planner of `area` may count).
ProbabilityGrid restricted_to(const ProbabilityGrid& grid, const SearchArea& area);

// Prior mass of the cells whose centres lie in the searchable parts
// (probability of area).
double probability_of_area(const ProbabilityGrid& grid, const SearchArea& area);

// Sets to zero the cells whose centres lie farther than radius_m from
// `centre` (SAREnv's crop of its maps to an ISRID ring; not renormalised).
void crop_to_circle(ProbabilityGrid& grid, Vec2 centre, double radius_m);

}  // namespace sarbench
