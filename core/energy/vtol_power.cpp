#include "core/energy/vtol_power.hpp"

#include "core/energy/flight_energy.hpp"

namespace sarbench {

double hover_in_wind_w(const PowerModel& m) {
  if (m.calm()) return m.hover_w();
  return m.power_w(m.state_along(Vec3{1.0, 0.0, 0.0}, 0.0, 0.0));
}

double forward_transition_energy_j(const PowerModel& m, const VehicleProfile& p) {
  const ForwardTransition f = forward_transition(p);
  const double v = f.end_speed_m_s, T = f.time_s;
  const double kinetic = 0.5 * p.mass_kg * v * v;
  const double drag = 0.5 * p.air_density_kg_m3 * p.wing_area_m2 * p.cd0 * v * v * v * T / 4.0;
  return hover_in_wind_w(m) * T + (kinetic + drag) / p.propulsion_efficiency;
}

double back_transition_energy_j(const PowerModel& m, const VehicleProfile& p, double airspeed, Vec2 dir) {
  const BackTransition b = back_transition(p, airspeed);
  return hover_in_wind_w(m) * b.transition_s +
         speed_change_energy_j(m, b.handover_speed_m_s, 0.0, p.accel_xy_m_s2, p.jerk_m_s3, Vec3{dir.x, dir.y, 0.0});
}

}  // namespace sarbench
