#include "core/energy/speed_curve.hpp"

#include <cmath>

namespace sarbench {

namespace {
SpeedPoint at(const PowerModel& m, double v) {
  const double p = m.level_w(v);
  return {v, p, p / v};
}
}  // namespace

std::vector<SpeedPoint> energy_per_metre(const PowerModel& m, double max_speed, double step) {
  std::vector<SpeedPoint> out;
  for (int i = 1; i * step <= max_speed + 1e-9; ++i) out.push_back(at(m, i * step));
  return out;
}

namespace {
// Golden-section search for the minimum of a unimodal f on (0, max_speed].
template <class F>
SpeedPoint minimum(const PowerModel& m, double max_speed, F f) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = 1e-3, b = max_speed;
  double c = b - g * (b - a), d = a + g * (b - a);
  while (b - a > 1e-6) {
    if (f(at(m, c)) < f(at(m, d))) b = d;
    else a = c;
    c = b - g * (b - a), d = a + g * (b - a);
  }
  return at(m, 0.5 * (a + b));
}
}  // namespace

SpeedPoint best_range_speed(const PowerModel& m, double max_speed) {
  return minimum(m, max_speed, [](const SpeedPoint& p) { return p.j_per_m; });
}

SpeedPoint best_endurance_speed(const PowerModel& m, double max_speed) {
  return minimum(m, max_speed, [](const SpeedPoint& p) { return p.power_w; });
}

}  // namespace sarbench
