#include "core/kinematics/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/path/path_metrics.hpp"

namespace sarbench {

double speed_change_time(double v0, double v1, double accel, double jerk) {
  const double dv = std::fabs(v1 - v0);
  if (dv == 0.0) return 0.0;
  if (jerk <= 0.0) return dv / accel;
  // Full S-curve reaches the acceleration limit only for dv >= a^2 / j.
  if (dv >= accel * accel / jerk) return dv / accel + accel / jerk;
  return 2.0 * std::sqrt(dv / jerk);
}

double speed_change_distance(double v0, double v1, double accel, double jerk) {
  // A symmetric S-curve (or a ramp) covers the mean speed times its duration.
  return 0.5 * (v0 + v1) * speed_change_time(v0, v1, accel, jerk);
}

double reachable_speed(double v0, double dist, double cap, double accel, double jerk) {
  if (dist <= 0.0) return std::min(v0, cap);
  if (v0 >= cap) return cap;
  if (speed_change_distance(v0, cap, accel, jerk) <= dist) return cap;
  double dv;
  if (jerk <= 0.0) {
    dv = std::sqrt(v0 * v0 + 2.0 * accel * dist) - v0;
  } else {
    const double dv_knee = accel * accel / jerk;
    if (speed_change_distance(v0, v0 + dv_knee, accel, jerk) <= dist) {
      // (2 v0 + dv)(dv / a + a / j) = 2 d, a quadratic in dv.
      const double qa = 1.0 / accel;
      const double qb = 2.0 * v0 / accel + accel / jerk;
      const double qc = 2.0 * v0 * accel / jerk - 2.0 * dist;
      dv = (-qb + std::sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
    } else {
      // (2 v0 + s^2) s / sqrt(j) = d with s = sqrt(dv): s^3 + 2 v0 s - d sqrt(j) = 0,
      // a depressed cubic with one real root (Cardano).
      const double p = 2.0 * v0;
      const double q = -dist * std::sqrt(jerk);
      const double disc = std::sqrt(q * q / 4.0 + p * p * p / 27.0);
      const double s = std::cbrt(-q / 2.0 + disc) + std::cbrt(-q / 2.0 - disc);
      dv = s * s;
    }
  }
  return std::min(cap, v0 + std::max(0.0, dv));
}

double segment_time(double length, double v_in, double v_out, double cap, double accel, double jerk) {
  if (length <= 0.0) return 0.0;
  auto ramps = [&](double vp) {
    return speed_change_distance(v_in, vp, accel, jerk) + speed_change_distance(vp, v_out, accel, jerk);
  };
  double peak = cap;
  if (ramps(cap) > length) {
    // Highest peak whose ramps fit: ramps() is increasing in the peak.
    double lo = std::max(v_in, v_out), hi = cap;
    for (int it = 0; it < 60 && hi - lo > 1e-12 * (1.0 + hi); ++it) {
      const double mid = 0.5 * (lo + hi);
      (ramps(mid) <= length ? lo : hi) = mid;
    }
    peak = lo;
  }
  const double cruise = std::max(0.0, length - ramps(peak));
  double t = speed_change_time(v_in, peak, accel, jerk) + speed_change_time(peak, v_out, accel, jerk);
  if (cruise > 0.0) t += peak > 0.0 ? cruise / peak : std::numeric_limits<double>::infinity();
  return t;
}

PathLimits path_limits(const VehicleProfile& p, double speed_xy) {
  PathLimits l;
  l.speed_xy = std::min(speed_xy, p.max_speed_xy_m_s);
  l.accel_xy = p.accel_xy_m_s2;
  l.jerk = p.jerk_m_s3;
  l.climb_speed = p.climb_speed_m_s;
  l.descent_speed = p.descent_speed_m_s;
  l.accel_up = p.accel_up_m_s2;
  l.accel_down = p.accel_down_m_s2;
  l.corner_model = p.corner_model;
  l.corner_accel = p.corner_accel_m_s2;
  l.acceptance_radius = p.acceptance_radius_m;
  return l;
}

double corner_speed(double theta, double leg_cap, const PathLimits& limits) {
  if (theta <= 1e-9) return leg_cap;
  switch (limits.corner_model) {
    case CornerModel::projection: return leg_cap * std::max(0.0, std::cos(theta));
    case CornerModel::stop: return 0.0;
    case CornerModel::acceptance_radius: {
      const double alpha = std::numbers::pi - theta;  // interior angle
      if (alpha <= 0.0) return 0.0;
      return std::min(leg_cap, std::sqrt(limits.corner_accel * limits.acceptance_radius * std::tan(alpha / 2.0)));
    }
  }
  return 0.0;
}

namespace {
struct SegmentLimits {
  double length, cap, accel, jerk;
};

SegmentLimits segment_limits(Vec3 a, Vec3 b, const PathLimits& l) {
  const Vec3 d = b - a;
  const double len = norm(d);
  const double h = std::hypot(d.x, d.y) / len;  // horizontal share of the direction
  const double vz = d.z / len;
  double cap = std::numeric_limits<double>::infinity();
  double accel = cap;
  if (h > 1e-12) {
    cap = l.speed_xy / h;
    accel = l.accel_xy / h;
  }
  if (vz > 1e-12) {
    cap = std::min(cap, l.climb_speed / vz);
    accel = std::min(accel, l.accel_up / vz);
  } else if (vz < -1e-12) {
    cap = std::min(cap, l.descent_speed / -vz);
    accel = std::min(accel, l.accel_down / -vz);
  }
  return {len, cap, accel, l.jerk};
}
}  // namespace

TraverseResult traverse(std::span<const Vec3> path, const PathLimits& limits, double v_start, double v_end) {
  TraverseResult result;
  std::vector<Vec3> pts;
  pts.reserve(path.size());
  for (const Vec3& p : path)
    if (pts.empty() || distance(pts.back(), p) > 1e-12) pts.push_back(p);
  if (pts.size() < 2) {
    result.vertex_speed.assign(pts.size(), 0.0);
    return result;
  }
  const std::size_t n = pts.size();
  std::vector<SegmentLimits> seg(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) seg[i] = segment_limits(pts[i], pts[i + 1], limits);

  std::vector<double>& v = result.vertex_speed;
  v.assign(n, 0.0);
  v[0] = std::min(v_start, seg[0].cap);
  v[n - 1] = std::min(v_end, seg[n - 2].cap);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double cap = std::min(seg[i - 1].cap, seg[i].cap);
    v[i] = corner_speed(turn_angle(pts[i - 1], pts[i], pts[i + 1]), cap, limits);
  }
  for (std::size_t i = 1; i < n; ++i)
    v[i] = std::min(v[i], reachable_speed(v[i - 1], seg[i - 1].length, seg[i - 1].cap, seg[i - 1].accel, seg[i - 1].jerk));
  for (std::size_t i = n - 1; i-- > 0;)
    v[i] = std::min(v[i], reachable_speed(v[i + 1], seg[i].length, seg[i].cap, seg[i].accel, seg[i].jerk));
  for (std::size_t i = 0; i + 1 < n; ++i)
    result.time_s += segment_time(seg[i].length, v[i], v[i + 1], seg[i].cap, seg[i].accel, seg[i].jerk);
  return result;
}

double traverse_time(std::span<const Vec3> path, const PathLimits& limits) {
  return traverse(path, limits).time_s;
}

}  // namespace sarbench
