#pragma once
// Electrical energy of a VTOL's transitions (docs/vtol.md). An assumption,
// stated so: through both transitions the lift rotors carry the whole
// weight (the wing's growing lift is ignored, which overstates the power),
// at the multirotor model's hover power in the wind (hovering in wind w
// costs the power of flying at w: power_model.hpp). The forward transition
// adds the pusher's thrust power for the acceleration and the airframe's
// parasitic drag, through the propulsion efficiency eta: with v = a t,
//
//   E_f = P_lift T + ( 1/2 m v_t^2 + 1/2 rho S CD0 v_t^3 T / 4 ) / eta.
//
// The back transition glides with the pusher off (drag decelerates it):
// P_lift t1; the multicopter's braking after it is the multirotor model's
// speed change (flight_energy.hpp: speed_change_energy_j) from v1 to rest.
#include "core/energy/power_model.hpp"
#include "core/geometry/vec.hpp"
#include "core/kinematics/vehicle_profile.hpp"
#include "core/kinematics/vtol_transitions.hpp"

namespace sarbench {

// Hovering in the model's wind: the power at airspeed |wind| (hover_w() in calm air).
double hover_in_wind_w(const PowerModel& model);

// The forward transition's energy, J (E_f above).
double forward_transition_energy_j(const PowerModel& model, const VehicleProfile& profile);

// The back transition's energy from `airspeed` along the horizontal unit
// direction `dir` (the braking's airspeed in wind follows it), J.
double back_transition_energy_j(const PowerModel& model, const VehicleProfile& profile, double airspeed, Vec2 dir);

}  // namespace sarbench
