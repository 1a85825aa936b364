#include "core/energy/flight_energy.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace sarbench {

namespace {

// 3-point Gauss-Legendre on [0, 1]: exact for polynomials of degree 5 (the
// kinetic term of a jerk phase is a cubic), and smooth power is close.
constexpr double kNodes[3] = {0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417};
constexpr double kWeights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

// A memo of the pure functions below, keyed on the power model's
// fingerprint and the arguments' bits: a sweep flies the same speed changes
// (up to mission speed and down, the takeoff, the return, the descent) in
// trial after trial. Two-way set associative, per thread; the whole key is
// compared, so a hit returns what computing would (unless two models'
// 64-bit fingerprints collide).
class Memo {
 public:
  struct Value;
  using Key = std::array<std::uint64_t, 11>;
  static Key key(const PowerModel& m, std::uint64_t tag, std::initializer_list<double> args) {
    Key k{};
    k[0] = m.fingerprint();
    k[1] = tag;
    std::size_t i = 2;
    for (double a : args) k[i++] = std::bit_cast<std::uint64_t>(a);
    return k;
  }
  template <class F>
  auto get(const Key& k, F&& compute) {
    // Round numbers have all-zero low mantissa bits: each word times its own
    // odd constant (independent multiplies), folded into the top bits,
    // which pick the set.
    std::uint64_t h = 0, c = 0x9E3779B97F4A7C15ULL;
    for (std::uint64_t x : k) {
      h += (x ^ (x >> 29)) * c;
      c += 0x632BE59BD9B4E019ULL;
    }
    h ^= h >> 32;
    Entry* set = &table_[((h * 0x9E3779B97F4A7C15ULL) >> 55) & ~std::uint64_t{1}];
    for (int w = 0; w < 2; ++w)
      if (set[w].used && set[w].key == k) return set[w].value;
    const Value v = compute();
    Entry& e = set[set[0].used ? (set[1].used ? (h >> 20) & 1 : 1) : 0];
    e = {k, v, true};
    return v;
  }

  struct Value {
    double a = 0.0, b = 0.0;
  };

  // In front of the table: the segment powers looked up last (a pattern's
  // few speed profiles, trial after trial), without the table's hashing of
  // every word: direct-mapped by the three speeds, the whole key compared;
  // all for one power model and jerk (`context`; another one empties them).
  static constexpr int kRecentBits = 7;
  struct Recent {
    std::array<std::uint64_t, 8> key{};  // peak, v_in, v_out, accel, h2, dz, dx, dy (bits; dx, dy 0 in calm)
    Value value;
    bool used = false;
  };
  std::array<Recent, 1 << kRecentBits> recent{};
  std::array<std::uint64_t, 2> context{};  // fingerprint, jerk (bits)
  static std::size_t recent_slot(std::uint64_t peak, std::uint64_t v_in, std::uint64_t v_out) {
    return static_cast<std::size_t>(((peak ^ (v_in * 0x9E3779B97F4A7C15ULL) ^ (v_out * 0xC2B2AE3D27D4EB4FULL)) *
                                     0x632BE59BD9B4E019ULL) >>
                                    (64 - kRecentBits));
  }
  void clear_recent() {
    for (Recent& r : recent) r.used = false;
  }

 private:
  struct Entry {
    Key key{};
    Value value;
    bool used = false;
  };
  std::array<Entry, 512> table_{};  // 256 sets of 2
};

// Everything a thread keeps, in one thread_local: in a shared library each
// thread_local reached costs a call (__tls_get_addr), so a flight fetches
// this once and hands it down.
struct VerticalParts {
  double takeoff_s, takeoff_j, climb_s, climb_j, descent_s, descent_j;
};
struct PerThread {
  Memo memo;
  struct {
    std::array<double, 16> key{};
    VerticalParts parts{};
    bool used = false;
  } vertical;
  std::vector<Vec3> flown, leg;
};
PerThread& per_thread() {
  thread_local PerThread t;
  return t;
}
Memo& memo() { return per_thread().memo; }

// One phase of a speed change: duration, speed and acceleration at its start
// and the jerk through it (v(t) = v + a t + j t^2 / 2). Split into pieces
// of at most kPieceDv of speed change, each integrated with the rule.
constexpr double kPieceDv = 1.0;  // m/s
double phase_energy(const PowerModel& m, Vec3 dir, double duration, double v, double a, double jerk) {
  if (!(duration > 0.0)) return 0.0;
  const double dv = std::fabs(a * duration + 0.5 * jerk * duration * duration);
  const int pieces = std::max(1, static_cast<int>(std::ceil(dv / kPieceDv)));
  const double h = duration / pieces;
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p)
    for (int k = 0; k < 3; ++k) {
      const double t = (p + kNodes[k]) * h;
      sum += kWeights[k] * m.power_w(m.state_along(dir, v + a * t + 0.5 * jerk * t * t, a + jerk * t));
    }
  return sum * h;
}

// Energy of a constant-speed stretch along `dir`.
double steady_energy(const PowerModel& m, Vec3 dir, double speed, double duration) {
  return duration > 0.0 ? m.power_w(m.state_along(dir, speed, 0.0)) * duration : 0.0;
}

double speed_change_energy(const PowerModel& m, double v0, double v1, double accel, double jerk, Vec3 dir);

}  // namespace

double speed_change_energy_j(const PowerModel& m, double v0, double v1, double accel, double jerk, Vec3 dir) {
  return speed_change_energy(m, v0, v1, accel, jerk, dir);
}

namespace {

double speed_change_energy(const PowerModel& m, double v0, double v1, double accel, double jerk, Vec3 dir) {
  const double dv = std::fabs(v1 - v0);
  if (dv == 0.0) return 0.0;
  const double sign = v1 > v0 ? 1.0 : -1.0;
  if (jerk <= 0.0) return phase_energy(m, dir, dv / accel, v0, sign * accel, 0.0);
  if (dv >= accel * accel / jerk) {
    // Jerk up to the acceleration limit, hold it, jerk down to zero.
    const double tj = accel / jerk, tc = dv / accel - tj;
    const double v_a = v0 + sign * 0.5 * accel * tj, v_b = v_a + sign * accel * tc;
    return phase_energy(m, dir, tj, v0, 0.0, sign * jerk) + phase_energy(m, dir, tc, v_a, sign * accel, 0.0) +
           phase_energy(m, dir, tj, v_b, sign * accel, -sign * jerk);
  }
  // Below the limit: jerk up for half the rise, down for the other half.
  const double tp = std::sqrt(dv / jerk);
  const double v_mid = 0.5 * (v0 + v1);
  return phase_energy(m, dir, tp, v0, 0.0, sign * jerk) + phase_energy(m, dir, tp, v_mid, sign * jerk * tp, -sign * jerk);
}

}  // namespace

namespace {

// The ramps' energy and the cruise power of a segment depend on its speeds,
// not on its length.
// In wind the heading matters too: dx, dy (0 in calm).
struct SegmentPowers {
  double v_in, peak, v_out, accel, jerk, h2, dz, dx, dy;
  bool operator==(const SegmentPowers&) const = default;
};
Memo::Value segment_powers(const PowerModel& m, const SegmentPowers& k, Vec3 dir) {
  return memo().get(Memo::key(m, 1, {k.v_in, k.peak, k.v_out, k.accel, k.jerk, k.h2, k.dz, k.dx, k.dy}), [&] {
    return Memo::Value{speed_change_energy(m, k.v_in, k.peak, k.accel, k.jerk, dir) +
                           speed_change_energy(m, k.peak, k.v_out, k.accel, k.jerk, dir),
                       m.power_w(m.state_along(dir, k.peak, 0.0))};
  });
}
SegmentPowers powers_key(const PowerModel& m, const FlownSegment& s) {
  const SegmentTiming& g = s.timing;
  const bool calm = m.calm();
  return {g.v_in, g.peak, g.v_out, s.accel, s.jerk, s.dir.x * s.dir.x + s.dir.y * s.dir.y, s.dir.z,
          calm ? 0.0 : s.dir.x, calm ? 0.0 : s.dir.y};
}
double energy_from(const Memo::Value& p, const SegmentTiming& g) {
  return p.a + p.b * std::max(0.0, g.time_s - g.t_up - g.t_down);
}

}  // namespace

double segment_energy_j(const PowerModel& m, const FlownSegment& s) {
  if (!(s.timing.time_s > 0.0)) return 0.0;
  return energy_from(segment_powers(m, powers_key(m, s), s.dir), s.timing);
}

namespace {

// Sums the segments' energy, looking each segment's powers up in the
// thread's memo (fetched once: a thread_local in a shared library costs a
// call each time it is reached).
class EnergySum final : public SegmentVisitor {
 public:
  // `jerk`: the traverse's (every segment's) jerk limit.
  EnergySum(const PowerModel& m, double jerk, Memo& memo) : model_(m), memo_(memo), calm_(m.calm()) {
    if (const std::array<std::uint64_t, 2> c{m.fingerprint(), bits(jerk)}; c != memo_.context)
      memo_.context = c, memo_.clear_recent();
  }
  void visit(const FlownSegment& s) override {
    const SegmentTiming& g = s.timing;
    length_m += g.length;
    if (!(g.time_s > 0.0)) return;
    const double h2 = s.dir.x * s.dir.x + s.dir.y * s.dir.y;
    const std::uint64_t peak = bits(g.peak), v_in = bits(g.v_in), v_out = bits(g.v_out);
    const Memo::Recent& r = memo_.recent[Memo::recent_slot(peak, v_in, v_out)];
    const std::array<std::uint64_t, 8>& k = r.key;
    if (r.used && k[0] == peak && k[1] == v_in && k[2] == v_out && k[3] == bits(s.accel) && k[4] == bits(h2) &&
        k[5] == bits(s.dir.z) && (calm_ || (k[6] == bits(s.dir.x) && k[7] == bits(s.dir.y)))) {
      energy_j += energy_from(r.value, g);
      return;
    }
    energy_j += energy_from(miss(s, h2), g);
  }
  double energy_j = 0.0, length_m = 0.0;

 private:
  static std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
  // Out of line: the hit path above stays a small leaf.
  [[gnu::noinline]] Memo::Value miss(const FlownSegment& s, double h2) {
    const SegmentTiming& g = s.timing;
    const double dx = calm_ ? 0.0 : s.dir.x, dy = calm_ ? 0.0 : s.dir.y;
    const Memo::Value v = segment_powers(model_, {g.v_in, g.peak, g.v_out, s.accel, s.jerk, h2, s.dir.z, dx, dy}, s.dir);
    const std::uint64_t peak = bits(g.peak), v_in = bits(g.v_in), v_out = bits(g.v_out);
    memo_.recent[Memo::recent_slot(peak, v_in, v_out)] = {
        {peak, v_in, v_out, bits(s.accel), bits(h2), bits(s.dir.z), bits(dx), bits(dy)}, v, true};
    return v;
  }
  const PowerModel& model_;
  Memo& memo_;
  bool calm_;
};

// A vertical move of `height` (up or down) from rest to rest.
double vertical_energy(const PowerModel& m, double height, double speed, double accel, double jerk, bool up) {
  if (height <= 0.0) return 0.0;
  const FlownSegment s{segment_timing(height, 0.0, 0.0, speed, accel, jerk), {0.0, 0.0, up ? 1.0 : -1.0}, accel, jerk,
                      speed};
  return segment_energy_j(m, s);
}

// descent_and_landing_time's descent with its energy: the ramp from hover to
// the first descent speed, the descent speed above the slowdown band, the
// linear blend through it (dt = dh / v(h), 3-point Gauss-Legendre in h), the
// land speed below it, then landing_time_s at hover power.
double descent_energy_uncached(const PowerModel& m, double altitude, const VehicleProfile& p);
double descent_energy(const PowerModel& m, double altitude, const VehicleProfile& p) {
  return memo()
      .get(Memo::key(m, 2,
                     {altitude, p.land_slowdown_alt_high_m, p.land_slowdown_alt_low_m, p.descent_speed_m_s,
                      p.land_speed_m_s, p.accel_down_m_s2, p.jerk_m_s3, p.landing_time_s}),
           [&] { return Memo::Value{descent_energy_uncached(m, altitude, p), 0.0}; })
      .a;
}
double descent_energy_uncached(const PowerModel& m, double altitude, const VehicleProfile& p) {
  const Vec3 down{0.0, 0.0, -1.0};
  double e = m.hover_w() * p.landing_time_s;
  if (altitude <= 0.0) return e;
  const DescentSchedule d(p);  // the same speeds as the flight-time model
  const double hi = d.hi, lo = d.lo, v_dn = d.v_dn, v_land = d.v_land;
  auto speed_at = [&](double h) { return d.speed_at(h); };
  if (altitude > hi) e += steady_energy(m, down, v_dn, (altitude - hi) / v_dn);
  const double top = std::min(altitude, hi), bottom = lo;
  if (top > bottom) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double h = bottom + kNodes[k] * (top - bottom), v = speed_at(h);
      sum += kWeights[k] * m.power_w(m.calm() ? FlightState{0.0, -v, 0.0, 0.0} : m.state_along(down, v, 0.0)) / v;
    }
    e += sum * (top - bottom);
  }
  e += steady_energy(m, down, v_land, std::min(altitude, lo) / v_land);
  // The ramp from hover replaces ramp_d of the first descent stretch.
  const double v0 = speed_at(altitude);
  const double ramp_d = speed_change_distance(0.0, v0, p.accel_down_m_s2, p.jerk_m_s3);
  e += speed_change_energy_j(m, 0.0, v0, p.accel_down_m_s2, p.jerk_m_s3, down) -
       steady_energy(m, down, v0, ramp_d / v0);
  return e;
}

double horizontal_length(Vec2 from, const std::vector<Vec2>& corners, Vec2 to) {
  double len = 0.0;
  Vec2 last = from;
  for (const Vec2& c : corners) len += norm(c - last), last = c;
  return len + norm(to - last);
}

}  // namespace

namespace {

// The vertical parts of a flight (takeoff, the return's climb, descent and
// landing): their times and energies depend on the altitudes and the
// profile only, the same in trial after trial of a sweep. The last one is
// kept per thread; the whole key is compared.
VerticalParts vertical_parts(PerThread& t, const PowerModel& m, double climb_m, double last_z, double rtl_alt,
                             double descent_m, const VehicleProfile& p) {
  const std::array<double, 16> key{std::bit_cast<double>(m.fingerprint()), climb_m, last_z, rtl_alt, descent_m,
                                   p.takeoff_speed_m_s, p.climb_speed_m_s, p.accel_up_m_s2, p.accel_down_m_s2,
                                   p.jerk_m_s3, p.descent_speed_m_s, p.land_speed_m_s, p.land_slowdown_alt_high_m,
                                   p.land_slowdown_alt_low_m, p.landing_time_s, p.rtl_altitude_m};
  auto& k = t.vertical;
  // Bitwise, so that a NaN or -0 key is never confused with another.
  if (k.used && std::memcmp(k.key.data(), key.data(), sizeof(key)) == 0) return k.parts;
  VerticalParts& parts = k.parts;
  parts.takeoff_s = vertical_move_time(climb_m, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
  parts.takeoff_j = takeoff_energy_j(m, climb_m, p);
  parts.climb_s = vertical_move_time(rtl_alt - last_z, p.climb_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3);
  parts.climb_j = vertical_energy(m, rtl_alt - last_z, p.climb_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3, true);
  parts.descent_s = descent_and_landing_time(descent_m, p);
  parts.descent_j = descent_energy(m, descent_m, p);
  k.key = key;
  k.used = true;
  return parts;
}

double traverse_energy(PerThread& t, const PowerModel& m, std::span<const Vec3> path, const PathLimits& limits,
                       double* time_s, double v_start, double v_end, double* length_m) {
  EnergySum sum(m, limits.jerk, t.memo);
  const double time = traverse_time(path, limits, sum, v_start, v_end);
  if (time_s) *time_s = time;
  if (length_m) *length_m = sum.length_m;
  return sum.energy_j;
}

double return_energy(PerThread& t, const PowerModel& m, Vec3 last, const std::vector<Vec2>& corners, Vec2 landing,
                     const VehicleProfile& p, MissionTiming* timing, double takeoff_climb_m, double landing_z) {
  const double rtl_alt = std::max(landing_z + p.rtl_altitude_m, last.z);  // HomeLegs::return_altitude
  const VerticalParts vertical = vertical_parts(t, m, takeoff_climb_m, last.z, rtl_alt, rtl_alt - landing_z, p);
  double e = vertical.climb_j;
  double cruise_t = 0.0;
  const PathLimits limits = path_limits(p, p.rtl_speed_m_s, m.wind());
  if (corners.empty()) {
    const Vec3 leg[2] = {{last.x, last.y, rtl_alt}, {landing.x, landing.y, rtl_alt}};
    e += traverse_energy(t, m, leg, limits, &cruise_t, 0.0, 0.0, nullptr);
  } else {
    std::vector<Vec3>& leg = t.leg;
    leg.clear();
    leg.push_back({last.x, last.y, rtl_alt});
    for (const Vec2& c : corners) leg.push_back({c.x, c.y, rtl_alt});
    leg.push_back({landing.x, landing.y, rtl_alt});
    e += traverse_energy(t, m, leg, limits, &cruise_t, 0.0, 0.0, nullptr);
  }
  e += vertical.descent_j;
  if (timing) {
    timing->rtl_climb_s = vertical.climb_s;
    timing->rtl_cruise_s = cruise_t;
    timing->rtl_descent_s = vertical.descent_s;
    timing->rtl_time_s = timing->rtl_climb_s + timing->rtl_cruise_s + timing->rtl_descent_s;
  }
  return e;
}

}  // namespace

double traverse_energy_j(const PowerModel& m, std::span<const Vec3> path, const PathLimits& limits, double* time_s,
                         double v_start, double v_end, double* length_m) {
  return traverse_energy(per_thread(), m, path, limits, time_s, v_start, v_end, length_m);
}

double takeoff_energy_j(const PowerModel& m, double altitude, const VehicleProfile& p) {
  return vertical_energy(m, altitude, p.takeoff_speed_m_s, p.accel_up_m_s2, p.jerk_m_s3, true);
}

double descent_energy_j(const PowerModel& m, double altitude, const VehicleProfile& p) {
  return descent_energy(m, altitude, p);
}

double return_energy_j(const PowerModel& m, Vec3 last, const std::vector<Vec2>& corners, Vec2 landing,
                       const VehicleProfile& p, MissionTiming* timing, double landing_z) {
  return return_energy(per_thread(), m, last, corners, landing, p, timing, last.z, landing_z);
}

FlightFigures fly_mission(Vec2 takeoff, const std::vector<Vec3>& waypoints, Vec2 landing, double mission_speed,
                          const VehicleProfile& p, const HomeLegs& legs) {
  return fly_mission(PowerModel(p), takeoff, waypoints, landing, mission_speed, p, legs);
}

FlightFigures fly_mission(const PowerModel& model, Vec2 takeoff, const std::vector<Vec3>& waypoints, Vec2 landing,
                          double mission_speed, const VehicleProfile& p, const HomeLegs& legs) {
  // The same pieces, in the same order, as time_mission.
  FlightFigures f;
  MissionTiming& m = f.timing;
  if (waypoints.empty()) return f;
  const double altitude = legs.takeoff_height(waypoints.front().z);
  const Vec3 last = waypoints.back();
  const double rtl_alt = legs.return_altitude(p.rtl_altitude_m, last.z);
  PerThread& scratch = per_thread();
  const VerticalParts vertical =
      vertical_parts(scratch, model, altitude - legs.ground_z, last.z, rtl_alt, rtl_alt - legs.landing_z, p);
  m.takeoff_s = vertical.takeoff_s;
  f.takeoff_j = vertical.takeoff_j;

  std::vector<Vec3>& flown = scratch.flown;
  flown.clear();
  flown.push_back({takeoff.x, takeoff.y, altitude});
  for (std::size_t i = 0; i < legs.outbound.size(); ++i)
    flown.push_back({legs.outbound[i].x, legs.outbound[i].y, legs.outbound_height(i, waypoints.front().z)});
  flown.insert(flown.end(), waypoints.begin(), waypoints.end());
  double flown_m = 0.0;
  f.pattern_j = traverse_energy(scratch, model, flown, path_limits(p, mission_speed, model.wind()), &m.pattern_s, 0.0, 0.0, &flown_m);
  if (flown.capacity() > (1u << 16)) std::vector<Vec3>().swap(flown);
  m.mission_time_s = m.takeoff_s + m.pattern_s;

  f.rtl_j = return_energy(scratch, model, last, legs.inbound, landing, p, &m, altitude - legs.ground_z, legs.landing_z);
  m.flight_time_s = m.mission_time_s + m.rtl_time_s;
  f.outbound_m = horizontal_length(takeoff, legs.outbound, xy(waypoints.front()));
  f.transit_m = f.outbound_m + horizontal_length(xy(last), legs.inbound, landing);
  f.pattern_m = std::max(0.0, flown_m - f.outbound_m);
  return f;
}

FlightFigures land_elsewhere(const PowerModel& model, const FlightFigures& flight, Vec3 last,
                             const std::vector<Vec2>& corners, Vec2 landing, const VehicleProfile& p,
                             double landing_z) {
  FlightFigures f = flight;
  MissionTiming& m = f.timing;
  f.rtl_j = return_energy_j(model, last, corners, landing, p, &m, landing_z);
  m.flight_time_s = m.mission_time_s + m.rtl_time_s;
  f.transit_m = f.outbound_m + horizontal_length(xy(last), corners, landing);
  return f;
}

}  // namespace sarbench
