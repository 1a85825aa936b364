#include "core/energy/power_model.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace sarbench {

namespace {
constexpr double kGravity = 9.80665;  // m/s^2, standard gravity
}

PowerModel::PowerModel(const VehicleProfile& p, Vec2 wind)
    : wind_(wind),
      mass_kg_(p.mass_kg),
      weight_n_(p.mass_kg * kGravity),
      two_rho_a_(2.0 * p.air_density_kg_m3 * p.rotor_disc_area_m2),
      profile0_w_(0.0),
      tip_term_(3.0 / (p.blade_tip_speed_m_s * p.blade_tip_speed_m_s)),
      half_rho_cda_(0.5 * p.air_density_kg_m3 * p.drag_area_m2),
      inv_efficiency_(1.0 / p.motor_esc_efficiency),
      ideal_hover_w_(weight_n_ * std::sqrt(weight_n_ / two_rho_a_)),
      usable_j_(p.battery_wh * 3600.0 * (1.0 - p.reserve_pct / 100.0)) {
  // The figure of merit is ideal over shaft power in hover: the rest is
  // blade-profile drag (non-ideal induced losses lumped with it).
  profile0_w_ = ideal_hover_w_ * (1.0 / p.figure_of_merit - 1.0);
  std::uint64_t h = 0x243F6A8885A308D3ULL;
  for (double c : {mass_kg_, weight_n_, two_rho_a_, profile0_w_, tip_term_, half_rho_cda_, inv_efficiency_}) {
    h = (h ^ std::bit_cast<std::uint64_t>(c)) * 0x9E3779B97F4A7C15ULL;
    h ^= h >> 31;
  }
  // Calm keeps the fingerprint it always had; a wind makes another model.
  if (!calm())
    for (double c : {wind_.x, wind_.y}) {
      h = (h ^ std::bit_cast<std::uint64_t>(c)) * 0x9E3779B97F4A7C15ULL;
      h ^= h >> 31;
    }
  fingerprint_ = h;
}

FlightState PowerModel::state_along(Vec3 dir, double v, double a) const {
  if (calm()) {
    const double h = std::sqrt(dir.x * dir.x + dir.y * dir.y);
    return {v * h, v * dir.z, a * h, a * dir.z};
  }
  // Airspeed = ground velocity - wind; the acceleration (the same in the
  // air's frame) split along and across its horizontal part.
  const double ax = v * dir.x - wind_.x, ay = v * dir.y - wind_.y;
  const double v_h = std::sqrt(ax * ax + ay * ay);
  const double gx = a * dir.x, gy = a * dir.y;
  double along = std::sqrt(gx * gx + gy * gy), across = 0.0;
  if (v_h > 0.0) {
    along = (gx * ax + gy * ay) / v_h;
    across = (gy * ax - gx * ay) / v_h;
  }
  return {v_h, v * dir.z, along, a * dir.z, across};
}

double PowerModel::power_w(const FlightState& s) const {
  const double v2 = s.v_h * s.v_h + s.v_z * s.v_z;
  const double v = std::sqrt(v2);
  const double drag = half_rho_cda_ * v2;  // N, along the velocity
  const double dh = v > 0.0 ? drag * s.v_h / v : 0.0, dz = v > 0.0 ? drag * s.v_z / v : 0.0;
  const double th = mass_kg_ * s.a_h + dh, tz = weight_n_ + mass_kg_ * s.a_z + dz;
  const double tc = mass_kg_ * s.a_across;
  const double thrust = std::sqrt(th * th + tc * tc + tz * tz);
  const double v0_sq = thrust / two_rho_a_;
  // Induced velocity: closed forms for level flight and axial motion, else
  // Newton on f(w) = w^2 (v_h^2 + (v_z + w)^2) - v0^4 from the level value.
  double w;
  if (s.v_z == 0.0) {
    const double vh2 = s.v_h * s.v_h;
    w = std::sqrt(0.5 * (std::sqrt(vh2 * vh2 + 4.0 * v0_sq * v0_sq) - vh2));
  } else if (s.v_h == 0.0) {
    w = -0.5 * s.v_z + std::sqrt(0.25 * s.v_z * s.v_z + v0_sq);
  } else {
    const double vh2 = s.v_h * s.v_h;
    w = std::sqrt(0.5 * (std::sqrt(vh2 * vh2 + 4.0 * v0_sq * v0_sq) - vh2));
    for (int i = 0; i < 8; ++i) {
      const double u = s.v_z + w;
      const double f = w * w * (vh2 + u * u) - v0_sq * v0_sq;
      const double df = 2.0 * w * (vh2 + u * u) + 2.0 * w * w * u;
      if (!(df > 0.0)) break;
      const double next = std::max(0.5 * w, w - f / df);
      if (std::fabs(next - w) <= 1e-12 * (1.0 + w)) {
        w = next;
        break;
      }
      w = next;
    }
  }
  const double kinetic = mass_kg_ * (s.a_h * s.v_h + s.a_z * s.v_z);
  const double shaft = thrust * w + profile0_w_ * (1.0 + tip_term_ * s.v_h * s.v_h) + weight_n_ * s.v_z + drag * v +
                       std::max(0.0, kinetic);
  return std::max(0.0, shaft) * inv_efficiency_;
}

}  // namespace sarbench
