#include "core/energy/fixed_wing_power.hpp"

#include <algorithm>
#include <numbers>

#include "core/kinematics/fixed_wing_limits.hpp"

namespace sarbench {

FixedWingPower::FixedWingPower(const VehicleProfile& p)
    : half_rho_s_cd0_(0.5 * p.air_density_kg_m3 * p.wing_area_m2 * p.cd0),
      induced_k_(0.0),
      weight_n_(p.mass_kg * kFixedWingGravity),
      inv_efficiency_(1.0 / p.propulsion_efficiency),
      usable_j_(p.battery_wh * 3600.0 * (1.0 - p.reserve_pct / 100.0)) {
  // 2 W^2 / (rho S pi e AR) with AR = b^2 / S: 2 W^2 / (rho pi e b^2).
  induced_k_ = 2.0 * weight_n_ * weight_n_ /
               (p.air_density_kg_m3 * std::numbers::pi * p.oswald_efficiency * p.wing_span_m * p.wing_span_m);
}

double FixedWingPower::power_w(double v, double v_z, double tan_bank) const {
  const double load2 = 1.0 + tan_bank * tan_bank;
  const double aero = half_rho_s_cd0_ * v * v * v + load2 * induced_k_ / v;
  return std::max(0.0, aero + weight_n_ * v_z) * inv_efficiency_;
}

}  // namespace sarbench
