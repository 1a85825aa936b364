#include "core/kinematics/speed_profile.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/geometry/path_metrics.hpp"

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

namespace {

// Distance of the ramps v_in -> vp -> v_out, increasing in vp.
double ramp_distance(double vp, double v_in, double v_out, double accel, double jerk) {
  return speed_change_distance(v_in, vp, accel, jerk) + speed_change_distance(vp, v_out, accel, jerk);
}

// d/dvp of one ramp's distance from v up to vp (vp > v).
double ramp_slope(double v, double vp, double accel, double jerk) {
  const double dv = vp - v;
  if (jerk <= 0.0) return vp / accel;
  if (dv >= accel * accel / jerk) return 0.5 * (dv / accel + accel / jerk) + 0.5 * (v + vp) / accel;
  const double s = std::sqrt(dv / jerk);
  return s > 0.0 ? s + (v + vp) / (2.0 * jerk * s) : std::numeric_limits<double>::infinity();
}

// Square root of the rise vp - v for ramps v -> vp -> v covering `length`
// below the acceleration limit: 2 (v + vp) sqrt((vp - v) / j) = length, so
// s = sqrt(vp - v) solves the depressed cubic s^3 + p s - c = 0. Cardano's
// root in the form s = A - p / (3 A), which avoids one cancellation, then a
// Newton step for the other (p large against c).
double equal_ends_rise(double v, double length, double jerk) {
  const double p = 2.0 * v;
  const double c = 0.5 * length * std::sqrt(jerk);
  const double big = std::cbrt(0.5 * c + std::sqrt(0.25 * c * c + p * p * p / 27.0));
  double s = big - p / (3.0 * big);
  s -= (s * s * s + p * s - c) / (3.0 * s * s + p);
  return s;
}

// Peak speed vp in [max(v_in, v_out), cap] whose ramps cover exactly
// `length`, given that the ramps to `cap` do not fit. The ramp distance is
// quadratic in vp once both ramps reach the acceleration limit, a cubic in
// sqrt(vp - v) for equal end speeds below it; otherwise it mixes square
// roots, solved by Newton steps kept inside a shrinking bracket.
double peak_speed(double length, double v_in, double v_out, double cap, double accel, double jerk) {
  const double lo = std::max(v_in, v_out);
  if (ramp_distance(lo, v_in, v_out, accel, jerk) >= length) return lo;
  if (jerk <= 0.0) return std::clamp(std::sqrt(accel * length + 0.5 * (v_in * v_in + v_out * v_out)), lo, cap);
  const double knee = lo + accel * accel / jerk;  // both ramps at the acceleration limit above this
  if (knee < cap && ramp_distance(knee, v_in, v_out, accel, jerk) <= length) {
    // vp^2 / a + vp a / j + c = 0 with c <= 0; the cancellation-free root.
    const double qb = accel / jerk;
    const double qc = -(v_in * v_in + v_out * v_out) / (2.0 * accel) + (v_in + v_out) * accel / (2.0 * jerk) - length;
    const double vp = -2.0 * qc / (qb + std::sqrt(qb * qb - 4.0 * qc / accel));
    return std::clamp(vp, knee, cap);
  }
  const double top = std::min(knee, cap);
  // With both ends at lo the peak has a closed form; otherwise it is an
  // upper bound and the start for Newton (the lower end's ramp is longer).
  const double u_equal = std::min(std::sqrt(top - lo), equal_ends_rise(lo, length, jerk));
  if (v_in == v_out) return std::clamp(lo + u_equal * u_equal, lo, top);
  // Newton steps in u = sqrt(vp - lo), kept inside the bracket [0, u_top]:
  // the ramp from lo grows like sqrt(vp - lo), which has an infinite slope
  // at lo, where the root often lies (the passes make a ramp use the whole
  // segment); in u it is a cubic with a finite slope.
  const double v_low = std::min(v_in, v_out);
  const double root_j = std::sqrt(jerk);
  auto f = [&](double u) { return ramp_distance(lo + u * u, v_in, v_out, accel, jerk) - length; };
  double a = 0.0, b = std::sqrt(top - lo), u = u_equal;
  double fa = f(a), fb = f(b);  // fa < 0 <= fb
  for (int it = 0; it < 100; ++it) {
    const double vp = lo + u * u;
    const double fu = f(u);
    if (fu == 0.0) return vp;
    if (fu < 0.0) {
      a = u;
      fa = fu;
    } else {
      b = u;
      fb = fu;
    }
    const double slope = (2.0 * lo + 3.0 * u * u) / root_j + 2.0 * u * ramp_slope(v_low, vp, accel, jerk);
    double next = u - fu / slope;
    // Outside the bracket: the secant through its ends, else bisection. The
    // upper end is allowed: the root is often there up to rounding.
    if (!(next > a && next <= b)) next = a - fa * (b - a) / (fb - fa);
    if (!(next > a && next <= b)) next = 0.5 * (a + b);
    if (std::fabs(next * next - u * u) <= 1e-15 * vp || (b - a) * (b + a) <= 1e-15 * vp) return lo + next * next;
    u = next;
  }
  return lo + u * u;
}

}  // namespace

namespace {

// segment_time, with the peak speed it settles on and the ramps' times.
double segment_time_peak(double length, double v_in, double v_out, double cap, double accel, double jerk,
                         double& peak_out, double* t_up_out = nullptr, double* t_down_out = nullptr) {
  peak_out = 0.0;
  if (length <= 0.0) return 0.0;
  double peak = cap;
  double t_up = speed_change_time(v_in, cap, accel, jerk), t_down = speed_change_time(cap, v_out, accel, jerk);
  // The same sum as ramp_distance(cap, ...), reusing the ramp times.
  double ramps = 0.5 * (v_in + cap) * t_up + 0.5 * (cap + v_out) * t_down;
  if (ramps > length) {
    peak = peak_speed(length, v_in, v_out, cap, accel, jerk);
    // Round down until the ramps fit: the cruise term then absorbs the
    // rounding of a tiny peak - v, which the ramp times alone would not.
    const double lo = std::max(v_in, v_out);
    for (double step = 0.0; peak > lo && ramp_distance(peak, v_in, v_out, accel, jerk) > length;) {
      step = step == 0.0 ? std::nextafter(peak, 0.0) - peak : 2.0 * step;
      peak = std::max(lo, peak + step);
    }
    t_up = speed_change_time(v_in, peak, accel, jerk);
    t_down = speed_change_time(peak, v_out, accel, jerk);
    ramps = 0.5 * (v_in + peak) * t_up + 0.5 * (peak + v_out) * t_down;
  }
  peak_out = peak;
  if (t_up_out) *t_up_out = t_up, *t_down_out = t_down;
  const double cruise = std::max(0.0, length - ramps);
  double t = t_up + t_down;
  if (cruise > 0.0) t += peak > 0.0 ? cruise / peak : std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace

double segment_time(double length, double v_in, double v_out, double cap, double accel, double jerk) {
  double peak;
  return segment_time_peak(length, v_in, v_out, cap, accel, jerk, peak);
}

double wind_speed_cap(Vec3 dir, Vec2 wind, double max_airspeed) {
  // |v d - w|^2 <= A^2 with d the horizontal part of dir (|d| = h):
  // v^2 h^2 - 2 v (d . w) + |w|^2 - A^2 <= 0, the larger root.
  const double h2 = dir.x * dir.x + dir.y * dir.y;
  const double dw = dir.x * wind.x + dir.y * wind.y;
  const double slack = max_airspeed * max_airspeed - (wind.x * wind.x + wind.y * wind.y);
  if (slack < 0.0) return 0.0;
  if (h2 <= 1e-24) return std::numeric_limits<double>::infinity();
  return std::max(0.0, (dw + std::sqrt(dw * dw + h2 * slack)) / h2);
}

PathLimits path_limits(const VehicleProfile& p, double speed_xy, Vec2 wind) {
  PathLimits l;
  l.wind = wind;
  l.max_airspeed = p.max_speed_xy_m_s;
  l.speed_xy = flown_speed(p, speed_xy);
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

// A straight piece of the path with its limits; `dir` is the unit direction.
struct Segment {
  Vec3 from, dir;
  double length, cap, accel;
};

// `len` is |b - a|, already known to the caller.
Segment make_segment(Vec3 a, Vec3 b, double len, const PathLimits& l) {
  const Vec3 d = b - a;
  const Vec3 dir = (1.0 / len) * d;
  if (l.wind.x != 0.0 || l.wind.y != 0.0) {
    PathLimits calm = l;
    calm.wind = {};
    Segment s = make_segment(a, b, len, calm);
    s.cap = std::min(s.cap, wind_speed_cap(dir, l.wind, l.max_airspeed));
    return s;
  }
  // Level segments, the bulk of a coverage pattern: h = 1, vz = 0.
  if (d.z == 0.0) return {a, dir, len, l.speed_xy, l.accel_xy};
  const double h = std::sqrt(d.x * d.x + d.y * d.y) / len;  // horizontal share of the direction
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
  return {a, dir, len, cap, accel};
}

// Speed limit at the vertex between `in` and `out` (which ends at `out_end`).
double vertex_limit(const Segment& in, const Segment& out, Vec3 out_end, const PathLimits& l) {
  const double cap = std::min(in.cap, out.cap);
  // The projection model needs only the turn's cosine: the dot product of
  // the unit directions, without the atan2 and cos of turn_angle.
  if (l.corner_model == CornerModel::projection) return cap * std::clamp(dot(in.dir, out.dir), 0.0, 1.0);
  return corner_speed(turn_angle(in.from, out.from, out_end), cap, l);
}

// The timings of recent segments, by the exact bits of their arguments: a
// pattern flies many legs alike (a lawnmower's tracks, its connectors), and
// segment_timing is a pure function, so a hit returns what computing would.
class TimingMemo {
 public:
  SegmentTiming get(double length, double v_in, double v_out, double cap, double accel, double jerk) {
    const std::uint64_t k[6] = {bits(length), bits(v_in), bits(v_out), bits(cap), bits(accel), bits(jerk)};
    // The speeds and length tell legs apart; one multiply mixes them.
    const std::uint64_t h = (k[0] ^ (k[1] >> 7) ^ (k[2] >> 13) ^ (k[3] >> 19)) * 0x9e3779b97f4a7c15ULL;
    Slot& slot = slots_[h >> 58];
    if (slot.used && std::equal(k, k + 6, slot.key)) return slot.value;
    slot.used = true;
    std::copy(k, k + 6, slot.key);
    slot.value = segment_timing(length, v_in, v_out, cap, accel, jerk);
    return slot.value;
  }

 private:
  static std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
  static constexpr std::size_t kSlots = 64;
  struct Slot {
    bool used = false;
    std::uint64_t key[6];
    SegmentTiming value;
  };
  std::array<Slot, kSlots> slots_{};
};

// Per-thread buffers: a coverage sweep times millions of paths, and fresh
// vectors for each would cost more than the arithmetic on short ones.
struct Scratch {
  std::vector<Segment> seg;
  std::vector<double> v;
  TimingMemo timings;
};

// Not inlined: callers hold a plain reference, which GCC would otherwise
// rebuild from the thread_local after every call they make (in a shared
// library a __tls_get_addr call each time).
[[gnu::noinline]] Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// Very long paths leave their buffers behind only up to this many elements.
constexpr std::size_t kKeepCapacity = 1 << 16;

template <class T>
void trim(std::vector<T>& buffer) {
  if (buffer.capacity() > kKeepCapacity) std::vector<T>().swap(buffer);
}

// The speeds along `path`: seg receives its segments, v the speed at each
// distinct vertex; returns the number of distinct vertices.
std::size_t solve_speeds(std::span<const Vec3> path, const PathLimits& limits, double v_start, double v_end,
                         std::vector<double>& v, std::vector<Segment>& seg) {
  seg.clear();
  // Zero-length segments are dropped: a vertex joins two real segments.
  std::size_t distinct = 0;
  Vec3 last{};
  for (const Vec3& p : path) {
    if (distinct > 0) {
      const double len = distance(last, p);
      if (!(len > 1e-12)) continue;
      seg.push_back(make_segment(last, p, len, limits));
    }
    last = p;
    ++distinct;
  }
  if (distinct < 2) {
    v.assign(distinct, 0.0);
    return distinct;
  }
  const std::size_t n = distinct;
  v.resize(n);
  v[0] = std::min(v_start, seg[0].cap);
  v[n - 1] = std::min(v_end, seg[n - 2].cap);
  for (std::size_t i = 1; i + 1 < n; ++i)
    v[i] = vertex_limit(seg[i - 1], seg[i], i + 1 < n - 1 ? seg[i + 1].from : last, limits);
  for (std::size_t i = 1; i < n; ++i) {
    const Segment& s = seg[i - 1];
    v[i] = std::min(v[i], reachable_speed(v[i - 1], s.length, s.cap, s.accel, limits.jerk));
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    const Segment& s = seg[i];
    v[i] = std::min(v[i], reachable_speed(v[i + 1], s.length, s.cap, s.accel, limits.jerk));
  }
  return n;
}

// The time along `path`; v receives the speed at each distinct vertex.
double solve(std::span<const Vec3> path, const PathLimits& limits, double v_start, double v_end,
             std::vector<double>& v, std::vector<Segment>& seg) {
  const std::size_t n = solve_speeds(path, limits, v_start, v_end, v, seg);
  TimingMemo& timings = scratch().timings;
  double time = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i)
    time += timings.get(seg[i].length, v[i], v[i + 1], seg[i].cap, seg[i].accel, limits.jerk).time_s;
  return time;
}

}  // namespace

TraverseResult traverse(std::span<const Vec3> path, const PathLimits& limits, double v_start, double v_end) {
  TraverseResult result;
  Scratch& s = scratch();
  result.time_s = solve(path, limits, v_start, v_end, result.vertex_speed, s.seg);
  trim(s.seg);
  return result;
}

SegmentTiming segment_timing(double length, double v_in, double v_out, double cap, double accel, double jerk) {
  SegmentTiming g;
  g.length = length;
  g.v_in = v_in;
  g.v_out = v_out;
  g.time_s = segment_time_peak(length, v_in, v_out, cap, accel, jerk, g.peak, &g.t_up, &g.t_down);
  if (length <= 0.0) return g;
  g.d_up = 0.5 * (v_in + g.peak) * g.t_up;
  g.d_down = 0.5 * (g.peak + v_out) * g.t_down;
  if (g.d_up + g.d_down > length) {  // rounding: scale the ramps into the segment
    const double k = length / (g.d_up + g.d_down);
    g.d_up *= k;
    g.d_down *= k;
  }
  return g;
}

namespace {
// Time to cover `s` of a ramp of distance d from speed v0 to v1 under
// constant acceleration (total 2 d / (v0 + v1)).
double ramp_time_at(double s, double d, double v0, double v1) {
  if (d <= 0.0 || s <= 0.0) return 0.0;
  const double a = (v1 * v1 - v0 * v0) / (2.0 * d);
  if (std::fabs(a) < 1e-12) return v0 > 0.0 ? s / v0 : 0.0;
  const double v = std::sqrt(std::max(0.0, v0 * v0 + 2.0 * a * std::min(s, d)));
  return (v - v0) / a;
}
}  // namespace

double SegmentTiming::time_at(double s) const {
  if (s <= 0.0) return 0.0;
  if (s >= length) return time_s;
  if (s <= d_up) return ramp_time_at(s, d_up, v_in, peak);
  const double cruise_len = std::max(0.0, length - d_up - d_down);
  const double t_ramp_up = d_up > 0.0 ? 2.0 * d_up / (v_in + peak) : 0.0;
  const double t_ramp_down = d_down > 0.0 ? 2.0 * d_down / (peak + v_out) : 0.0;
  const double t_cruise = std::max(0.0, time_s - t_ramp_up - t_ramp_down);
  if (s <= d_up + cruise_len) return t_ramp_up + (cruise_len > 0.0 ? (s - d_up) / cruise_len * t_cruise : 0.0);
  const double into = s - d_up - cruise_len;
  return std::min(time_s, t_ramp_up + t_cruise + ramp_time_at(into, d_down, peak, v_out));
}

TraverseProfile traverse_profile(std::span<const Vec3> path, const PathLimits& limits, double v_start, double v_end) {
  TraverseProfile out;
  std::vector<double> v;
  std::vector<Segment> seg;
  solve(path, limits, v_start, v_end, v, seg);
  if (seg.empty()) {
    if (!path.empty()) out.vertices.push_back(path.front());
    return out;
  }
  out.vertices.reserve(seg.size() + 1);
  out.segments.reserve(seg.size());
  for (std::size_t i = 0; i < seg.size(); ++i) {
    out.vertices.push_back(seg[i].from);
    out.segments.push_back(segment_timing(seg[i].length, v[i], v[i + 1], seg[i].cap, seg[i].accel, limits.jerk));
  }
  // The last distinct vertex as given (not rebuilt from the direction).
  for (std::size_t i = path.size(); i-- > 0;)
    if (distance(path[i], seg.back().from) > 1e-12) {
      out.vertices.push_back(path[i]);
      break;
    }
  return out;
}

double traverse_time(std::span<const Vec3> path, const PathLimits& limits, SegmentVisitor& visitor, double v_start,
                     double v_end) {
  Scratch& s = scratch();
  const std::size_t n = solve_speeds(path, limits, v_start, v_end, s.v, s.seg);
  // Plain pointers: through the thread_local the compiler would look its
  // address up again after every visit (a __tls_get_addr call a segment).
  // A visitor does not traverse, so the buffers stay put.
  const Segment* seg = s.seg.data();
  const double* v = s.v.data();
  TimingMemo& timings = s.timings;
  double time = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Segment& g = seg[i];
    const FlownSegment flown{timings.get(g.length, v[i], v[i + 1], g.cap, g.accel, limits.jerk), g.dir, g.accel,
                             limits.jerk, g.cap};
    time += flown.timing.time_s;
    visitor.visit(flown);
  }
  trim(s.seg);
  trim(s.v);
  return time;
}

double traverse_time(std::span<const Vec3> path, const PathLimits& limits) {
  Scratch& s = scratch();
  const double time = solve(path, limits, 0.0, 0.0, s.v, s.seg);
  trim(s.seg);
  trim(s.v);
  return time;
}

double hover_to_hover_time(Vec3 a, Vec3 b, const PathLimits& limits) {
  const double len = distance(a, b);
  if (!(len > 1e-12)) return 0.0;
  const Segment g = make_segment(a, b, len, limits);
  return segment_time(g.length, 0.0, 0.0, g.cap, g.accel, limits.jerk);
}

double top_speed(const PathLimits& limits) {
  const double vz = std::max(limits.climb_speed, limits.descent_speed);
  return std::sqrt(limits.speed_xy * limits.speed_xy + vz * vz);
}

}  // namespace sarbench
