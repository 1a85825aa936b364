#pragma once
// A data-to-pixel mapping along one axis (linear or base-10 logarithmic)
// with "nice" tick positions (1, 2, 5 times a power of ten).
#include <string>
#include <vector>

namespace sarbench {

class AxisScale {
 public:
  // Domain [lo, hi] onto pixels [p0, p1] (p1 < p0 for a y axis). A log
  // scale needs lo > 0. An empty domain (lo == hi) is widened.
  AxisScale(double lo, double hi, double p0, double p1, bool log = false);

  double operator()(double v) const;
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  bool log() const { return log_; }
  std::vector<double> ticks(int target = 6) const;
  // Tick label: as few decimals as the tick spacing needs.
  std::string label(double v) const;

  // Round the domain out to tick positions.
  AxisScale nice(int target = 6) const;

 private:
  double lo_, hi_, p0_, p1_;
  bool log_;
};

// The tick step for a range: 1, 2 or 5 times a power of ten, about `target` ticks.
double nice_step(double range, int target);

}  // namespace sarbench
