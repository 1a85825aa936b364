#pragma once
// What a VTOL profile's transition parameters give the flight model: the
// forward transition from hover to the transition airspeed and the back
// transition from cruise to a stop, each straight and level at the
// mission height (docs/vtol.md).
#include <algorithm>

#include "core/kinematics/speed_profile.hpp"
#include "core/kinematics/vehicle_profile.hpp"

namespace sarbench {

// The forward transition: constant acceleration from hover to the
// transition airspeed v_t over T = max(transition_time_s,
// transition_min_time_s) (PX4 completes none sooner than its minimum
// time): a = v_t / T, distance v_t T / 2. The step from v_t to the cruise
// airspeed is not modelled (the plane's model holds one airspeed).
struct ForwardTransition {
  double time_s = 0.0;
  double accel_m_s2 = 0.0;
  double distance_m = 0.0;
  double end_speed_m_s = 0.0;
};
inline ForwardTransition forward_transition(const VehicleProfile& p) {
  ForwardTransition f;
  f.time_s = std::max(p.transition_time_s, p.transition_min_time_s);
  f.end_speed_m_s = p.transition_airspeed_m_s;
  f.accel_m_s2 = f.end_speed_m_s / f.time_s;
  f.distance_m = 0.5 * f.end_speed_m_s * f.time_s;
  return f;
}

// The back transition from the cruise airspeed v: the pusher off, it
// decelerates at back_transition_decel_m_s2 (a) until the multicopter
// cruise speed v_mc or for back_transition_time_s (T_b), whichever comes
// first (PX4's rule): t1 = min(T_b, max(0, v - v_mc) / a), v1 = v - a t1,
// s1 = (v + v1) t1 / 2. Then the multicopter brakes from v1 to a stop
// with its own horizontal model (accel_xy_m_s2, jerk_m_s3; the S-curve of
// speed_change_time): t2, s2. It stops over the landing point.
struct BackTransition {
  double transition_s = 0.0, transition_m = 0.0;  // the decelerating glide, t1 and s1
  double handover_speed_m_s = 0.0;                // v1
  double braking_s = 0.0, braking_m = 0.0;        // the multicopter's stop, t2 and s2
  double time_s() const { return transition_s + braking_s; }
  double distance_m() const { return transition_m + braking_m; }
};
inline BackTransition back_transition(const VehicleProfile& p, double airspeed) {
  BackTransition b;
  const double a = p.back_transition_decel_m_s2;
  b.transition_s = std::min(p.back_transition_time_s, std::max(0.0, airspeed - p.back_transition_end_speed_m_s) / a);
  b.handover_speed_m_s = airspeed - a * b.transition_s;
  b.transition_m = 0.5 * (airspeed + b.handover_speed_m_s) * b.transition_s;
  b.braking_s = speed_change_time(b.handover_speed_m_s, 0.0, p.accel_xy_m_s2, p.jerk_m_s3);
  b.braking_m = speed_change_distance(b.handover_speed_m_s, 0.0, p.accel_xy_m_s2, p.jerk_m_s3);
  return b;
}

}  // namespace sarbench
