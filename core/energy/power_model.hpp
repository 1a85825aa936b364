#pragma once
// Electrical power of a multirotor in flight. Momentum theory gives the
// rotors' induced power for the thrust the motion needs; blade-profile drag
// and the airframe's parasitic drag add to it; the motors and ESCs deliver
// shaft power with a fixed efficiency. Every coefficient is a vehicle-profile
// parameter (mass, disc area, air density, figure of merit, efficiency, tip
// speed, drag area).
//
//   thrust T = |m (a + g z) + D|,  D = 1/2 rho CdA |V| V  (drag along V)
//   induced velocity v_i: v_i^2 (v_h^2 + (v_z + v_i)^2) = v_0^4,
//     v_0^2 = T / (2 rho A)      (Glauert; exact in hover, level flight
//     and axial climb; used for slow descent too)
//   shaft = T v_i + profile_0 (1 + 3 v_h^2 / tip^2) + m g v_z + D . V
//           + max(0, m a . V)    (kinetic energy is not recovered braking)
//   electrical = shaft / efficiency, profile_0 = ideal hover (1/FM - 1)
#include <cstdint>

#include "core/geometry/vec.hpp"
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

// The motion at one instant: horizontal and vertical speed (climb > 0) and
// the acceleration's horizontal component along the horizontal velocity and
// its vertical component.
struct FlightState {
  double v_h = 0.0, v_z = 0.0;
  double a_h = 0.0, a_z = 0.0;
  double a_across = 0.0;  // horizontal acceleration across the airspeed (in wind)
};

// The vehicle in a steady, uniform wind `wind` (the air's velocity over
// the ground, m/s, local east/north; zero: calm): it holds its ground
// speed, as PX4's position control does, and flies at the airspeed
// ground velocity - wind, which is what the power follows.
class PowerModel {
 public:
  explicit PowerModel(const VehicleProfile& profile, Vec2 wind = {});
  Vec2 wind() const { return wind_; }
  bool calm() const { return wind_.x == 0.0 && wind_.y == 0.0; }
  // The state in the air when flying at ground speed v with acceleration a
  // along the unit direction `dir`.
  FlightState state_along(Vec3 dir, double v, double a) const;
  // Momentum theory's ideal hover power (m g)^1.5 / sqrt(2 rho A), W.
  double ideal_hover_w() const { return ideal_hover_w_; }
  // Electrical power in hover: ideal / (figure of merit x efficiency).
  double hover_w() const { return (ideal_hover_w_ + profile0_w_) * inv_efficiency_; }
  double power_w(const FlightState& s) const;
  // Steady level flight at `speed`.
  double level_w(double speed) const { return power_w({speed, 0.0, 0.0, 0.0}); }
  // Usable battery energy above the reserve, J.
  double usable_j() const { return usable_j_; }
  // A 64-bit hash of every coefficient power_w depends on: models with
  // equal coefficients share it (the energy memo keys on it).
  std::uint64_t fingerprint() const { return fingerprint_; }

 private:
  Vec2 wind_;
  double mass_kg_, weight_n_, two_rho_a_, profile0_w_, tip_term_, half_rho_cda_, inv_efficiency_;
  double ideal_hover_w_, usable_j_;
  std::uint64_t fingerprint_ = 0;
};

}  // namespace sarbench
