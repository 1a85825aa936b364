#pragma once
// Upper bounds on what any search of a given path length can score on a
// grid prior (docs/search.md, "Bounds"), one per evaluation:
//
// area: a path (or a fleet's k paths) of total length L sees at most the
//   area A = 2 rho L + k pi rho^2, rho the model's reach (disc: r;
//   footprint: half the square's diagonal, its corners). Proof: a polyline
//   of segments L_1..L_n has the rho-neighbourhood U = union of capsules
//   C_i; C_1 has area pi rho^2 + 2 rho L_1 and each C_i (i > 1) adds at
//   most area(C_i) - area(disc at its start) = 2 rho L_i, the start disc
//   lying in C_{i-1}; so area(U) <= 2 rho L + pi rho^2 (curves: the limit
//   of polylines). The area score is sum over cells of mass x (seen share)
//   <= sum of mass x (share of the cell inside U), with the shares'
//   areas summing to at most A: at most the fractional knapsack of the
//   cells' masses by area, densest first (every cell has area c^2, so
//   the floor(A / c^2) heaviest cells and a fraction of the next).
// centres: a centre scores only when it lies within rho of the path, i.e.
//   in U. The square of side c round such a centre lies within
//   rho + c / sqrt 2 of the path, in the neighbourhood U' of that radius,
//   and the squares of distinct centres are disjoint, so the number of
//   centres is N <= area(U') / c^2 <= (2 (rho + c/sqrt2) L + k pi (rho +
//   c/sqrt2)^2) / c^2; the score is at most the N heaviest cells.
// Both hold for pd = 1 and so for any pd <= 1; the path counted is all
// that detects (the transit from home included, as the budget counts it).
#include <cstddef>

#include "core/search/probability_grid.hpp"

namespace sarbench {

struct SearchBounds {
  double area = 0.0, centres = 0.0;  // the bounds of the two scores
  double swept_area_m2 = 0.0;        // A
  double centres_max = 0.0;          // N (not rounded down)
};

// For total path length `length_m` in `paths` pieces (vehicles) and reach
// `reach_m`.
SearchBounds search_bounds(const ProbabilityGrid& grid, double length_m, double reach_m, std::size_t paths = 1);

}  // namespace sarbench
