#pragma once
// Splitting a search area among a fleet of N vehicles: N parts side by side
// across the sweep direction (the cut lines run along the search legs, so
// every vehicle keeps full-length legs), vehicle k flying part k in order
// across. Two methods:
//   strips    equal searchable area per part (cut positions bisected on
//             the exact area below a cut line);
//   balanced  shares moved from slow parts to fast ones until the timed
//             flights (the caller's timer: pattern, kinematic model,
//             transits from each vehicle's base) are level; the makespan
//             returned is never above the strips one (it is the start).
// Each part keeps the area's no-fly zones (transits still avoid them).
#include <cstddef>
#include <functional>
#include <vector>

#include "core/region/search_area.hpp"

namespace sarbench {

enum class PartitionMethod { strips, balanced };

// The exact searchable area below a cut line, as a function of the line's
// across-coordinate (the sweep direction's left normal): every ring of the
// parts clipped to the half-plane, signed areas summed (holes count
// negative). O(vertices) per call.
class AcrossAreaProfile {
 public:
  AcrossAreaProfile(const std::vector<Region>& parts, double direction_deg);
  double area_below(double across) const;
  double total() const { return total_; }
  double min_across() const { return lo_; }
  double max_across() const { return hi_; }
  // The across-coordinate below which `area` of the searchable area lies
  // (bisection to 1e-9 of the extent).
  double cut_for_area(double area) const;

 private:
  std::vector<std::vector<Vec2>> rings_;  // (along, across) of every ring, orientation kept
  double lo_ = 0.0, hi_ = 0.0, total_ = 0.0;
};

struct Partition {
  double direction_deg = 0.0;       // the sweep direction the parts run along
  std::vector<double> cuts;         // N - 1 across-coordinates, ascending
  std::vector<SearchArea> parts;    // N, in order across
  std::vector<double> shares_m2;    // searchable area of each part
  std::vector<double> times_s;      // balanced: each part's timed flight (strips: empty)
  std::size_t timer_calls = 0;      // balanced: how many flights were timed
  double makespan_s() const;        // the largest of times_s (0 when untimed)
};

// A vehicle's timed flight over a part: vehicle index (0-based) and the
// part. std::invalid_argument (the pattern cannot fly the part) marks a
// candidate infeasible; for the strips start it propagates.
using PartTimer = std::function<double(std::size_t vehicle, const SearchArea& part)>;

// The parts for given searchable-area shares (they must sum to the area's
// searchable area; each > 0).
Partition partition_by_shares(const SearchArea& area, double direction_deg, const std::vector<double>& shares_m2);

// Equal shares. Throws std::invalid_argument for n < 1.
Partition strips_partition(const SearchArea& area, std::size_t n, double direction_deg);

struct BalanceOptions {
  std::size_t max_rounds = 16;     // timings of all N parts after the first
  double tolerance_s = 0.5;        // stop once slowest - fastest is below this
};

// Starts from the strips and moves area between parts by the time
// differences (a secant estimate of seconds per square metre); keeps the
// partition with the smallest makespan seen.
Partition balanced_partition(const SearchArea& area, std::size_t n, double direction_deg, const PartTimer& timer,
                             const BalanceOptions& options = {});

// Each of n vehicles' bases: the bases ordered across `direction_deg` (by
// the left normal, as the parts are), shared out in that order (vehicle k
// takes base floor(k * B / n)), so that neighbouring parts fly from
// neighbouring bases. No bases: every vehicle at `home`.
std::vector<Vec2> vehicle_bases(const std::vector<Vec2>& bases, std::size_t n, double direction_deg, Vec2 home);

// The sweep direction a fleet splits along when the experiment gives none:
// the long side of the region's bounding box (0 or 90 degrees), as a
// parallel track's default legs.
double default_partition_direction(const SearchArea& area);

}  // namespace sarbench
