#include "analysis/svg/axis_scale.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/number_format.hpp"

namespace sarbench {

double nice_step(double range, int target) {
  if (!(range > 0.0)) return 1.0;
  const double raw = range / std::max(1, target);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

AxisScale::AxisScale(double lo, double hi, double p0, double p1, bool log)
    : lo_(lo), hi_(hi), p0_(p0), p1_(p1), log_(log) {
  if (log_) {
    if (!(lo_ > 0.0)) lo_ = 1.0;
    if (!(hi_ > lo_)) hi_ = lo_ * 10.0;
  } else if (!(hi_ > lo_)) {
    const double pad = lo_ == 0.0 ? 1.0 : std::abs(lo_) * 0.1;
    lo_ -= pad;
    hi_ += pad;
  }
}

double AxisScale::operator()(double v) const {
  const double t = log_ ? (std::log10(std::max(v, lo_ * 1e-3)) - std::log10(lo_)) / (std::log10(hi_) - std::log10(lo_))
                        : (v - lo_) / (hi_ - lo_);
  return p0_ + t * (p1_ - p0_);
}

std::vector<double> AxisScale::ticks(int target) const {
  std::vector<double> out;
  if (log_) {
    const int e0 = static_cast<int>(std::floor(std::log10(lo_) + 1e-9));
    const int e1 = static_cast<int>(std::ceil(std::log10(hi_) - 1e-9));
    const bool dense = e1 - e0 <= 2;
    for (int e = e0; e <= e1; ++e)
      for (double m : dense ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        const double v = m * std::pow(10.0, e);
        if (v >= lo_ * (1 - 1e-9) && v <= hi_ * (1 + 1e-9)) out.push_back(v);
      }
    return out;
  }
  const double step = nice_step(hi_ - lo_, target);
  for (double v = std::ceil(lo_ / step - 1e-9) * step; v <= hi_ + step * 1e-9; v += step)
    out.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return out;
}

std::string AxisScale::label(double v) const {
  double step = log_ ? v : nice_step(hi_ - lo_, 6);
  int decimals = 0;
  while (decimals < 6 && std::abs(step - std::round(step)) > 1e-9 * std::max(1.0, std::abs(step))) {
    step *= 10.0;
    ++decimals;
  }
  return fixed_number(v, decimals);
}

AxisScale AxisScale::nice(int target) const {
  if (log_) {
    return AxisScale(std::pow(10.0, std::floor(std::log10(lo_) + 1e-9)),
                     std::pow(10.0, std::ceil(std::log10(hi_) - 1e-9)), p0_, p1_, true);
  }
  const double step = nice_step(hi_ - lo_, target);
  return AxisScale(std::floor(lo_ / step + 1e-9) * step, std::ceil(hi_ / step - 1e-9) * step, p0_, p1_, false);
}

}  // namespace sarbench
