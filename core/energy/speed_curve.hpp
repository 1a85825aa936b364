#pragma once
// The optimum-speed curve: energy per metre of steady level flight against
// speed, P(v) / v. Hover-dominated at low speed (falls as 1 / v), drag-
// dominated at high speed (grows as v^2): one minimum, the speed that
// covers the most ground per battery.
#include <vector>

#include "core/energy/power_model.hpp"

namespace sarbench {

struct SpeedPoint {
  double speed_m_s = 0.0;
  double power_w = 0.0;
  double j_per_m = 0.0;  // power / speed
};

// From `step` to `max_speed` in steps of `step`.
std::vector<SpeedPoint> energy_per_metre(const PowerModel& model, double max_speed, double step);

// The speed of least energy per metre in (0, max_speed], to 1e-6 m/s
// (golden-section search on the unimodal curve).
SpeedPoint best_range_speed(const PowerModel& model, double max_speed);
// The speed of least power (longest time aloft), likewise.
SpeedPoint best_endurance_speed(const PowerModel& model, double max_speed);

}  // namespace sarbench

namespace sarbench {

// Di Franco & Buttazzo's measured steady-flight power of the 3DR Iris,
// W (v in m/s, fitted over about 0-15 m/s): the reference the Iris
// profile's coefficients are fitted to, shown beside the model.
inline double di_franco_iris_power_w(double v) {
  return (((0.003684 * v + 0.02254) * v - 0.6962) * v + 0.3298) * v + 221.28;
}

}  // namespace sarbench
