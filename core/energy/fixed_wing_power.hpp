#pragma once
// Electrical power of a fixed-wing aircraft from its drag polar: parasitic
// drag plus induced drag, the load factor of a banked turn raising the
// induced part, the climb's potential-energy rate, all delivered through
// the propeller and motor with one efficiency:
//
//   P = ( 1/2 rho V^3 S CD0 + n^2 2 W^2 / (rho V S pi e AR) + W v_z ) / eta
//
// with AR = b^2 / S and n^2 = 1 / cos^2(bank) = 1 + tan^2(bank). A descent
// steep enough that gravity pays for the drag needs no power (no
// regeneration): P >= 0.
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

class FixedWingPower {
 public:
  explicit FixedWingPower(const VehicleProfile& profile);
  // At airspeed v (> 0), climb rate v_z (sink < 0) and a bank whose tangent is tan_bank.
  double power_w(double v, double v_z = 0.0, double tan_bank = 0.0) const;
  double level_w(double v) const { return power_w(v); }
  // Usable battery energy above the reserve, J (as the multirotor's).
  double usable_j() const { return usable_j_; }
  double weight_n() const { return weight_n_; }

 private:
  double half_rho_s_cd0_, induced_k_, weight_n_, inv_efficiency_, usable_j_;
};

}  // namespace sarbench
