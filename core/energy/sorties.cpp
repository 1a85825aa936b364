#include "core/energy/sorties.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <sstream>

#include "core/path/transit.hpp"
#include "core/geometry/path_metrics.hpp"
#include "core/terrain/terrain_following.hpp"

namespace sarbench {

double ground_z_at(const TerrainGrid* ground, Vec2 home, Vec2 p) {
  if (!ground || ground->flat()) return 0.0;
  return ground->height(p) - ground->height(home);
}

BaseRoute nearest_base(Vec2 p, const std::vector<Vec2>& bases, const std::vector<Ring>& keep_out) {
  BaseRoute best;
  bool found = false;
  for (const Vec2& b : bases) {
    BaseRoute r{b, keep_out.empty() ? std::vector<Vec2>{} : detour(p, b, keep_out), 0.0};
    Vec2 last = p;
    for (const Vec2& c : r.corners) r.length_m += norm(c - last), last = c;
    r.length_m += norm(b - last);
    if (!found || r.length_m < best.length_m) best = std::move(r), found = true;
  }
  return best;
}

namespace {

// Records, per vertex of a traversed path, the energy so far and the speed,
// and per segment what braking along it needs (length, cap, acceleration).
class Recorder final : public SegmentVisitor {
 public:
  explicit Recorder(const PowerModel& m) : model_(m) {}
  void clear() { energy.clear(), speed.clear(), length.clear(), cap.clear(), accel.clear(); }
  void visit(const FlownSegment& s) override {
    if (energy.empty()) energy.push_back(0.0), speed.push_back(s.timing.v_in);
    energy.push_back(energy.back() + segment_energy_j(model_, s));
    speed.push_back(s.timing.v_out);
    length.push_back(s.timing.length);
    cap.push_back(s.cap);
    accel.push_back(s.accel);
    jerk = s.jerk;
  }
  std::vector<double> energy, speed;         // per vertex
  std::vector<double> length, cap, accel;    // per segment (vertex k to k + 1)
  double jerk = 0.0;

 private:
  const PowerModel& model_;
};

void append_distinct(std::vector<Vec3>& path, Vec3 p) {
  if (path.empty() || distance(path.back(), p) > 1e-12) path.push_back(p);
}

class Splitter {
 public:
  explicit Splitter(const SortieRequest& r)
      : r_(r), p_(*r.profile), model_(p_, r.wind), limits_(path_limits(p_, r.mission_speed, r.wind)), bases_(r.bases) {
    if (bases_.empty()) bases_.push_back(r.home);
    if (r.keep_out) zones_ = *r.keep_out;
    if (r.ground && !r.ground->flat()) grid_ = r.ground, ref_m_ = r.ground->height(r.home);
    for (const Vec3& w : *r.waypoints) append_distinct(pattern_, w);
    along_.push_back(0.0);
    for (std::size_t i = 1; i < pattern_.size(); ++i) along_.push_back(along_.back() + distance(pattern_[i - 1], pattern_[i]));
    // Braking from the top speed in one go: how far past a battery's reach
    // the integration goes at first (where a stop there stops mattering is
    // then found segment by segment: integrate()).
    const double v_top = std::hypot(limits_.speed_xy, std::max(limits_.climb_speed, limits_.descent_speed));
    brake_m_ = speed_change_distance(0.0, v_top, std::min({limits_.accel_xy, limits_.accel_up, limits_.accel_down}),
                                     limits_.jerk);
    // The level cruise's energy per metre: the first guess of how far a battery goes.
    const double v = flown_speed(p_, r.mission_speed);
    j_per_m_ = v > 0.0 ? model_.level_w(v) / v : 0.0;
  }

  SortiePlan run(const FlightFigures* single) {
    SortiePlan plan;
    if (pattern_.empty()) return plan;
    FlightFigures whole_flight;
    if (single) {
      whole_flight = *single;
    } else {
      Sortie whole = fly(r_.home, pattern_, 0.0, along_.back());
      whole_flight = whole.flight;
      if (whole.flight.energy_j() <= model_.usable_j()) {
        plan.whole_energy_j = whole_flight.energy_j(), plan.whole_flight_time_s = whole_flight.timing.flight_time_s;
        plan.add(std::move(whole));
        plan.total_time_s = plan.flight_time_s;
        return plan;
      }
    }
    plan.whole_energy_j = whole_flight.energy_j(), plan.whole_flight_time_s = whole_flight.timing.flight_time_s;
    // The last sortie flies the rest of the pattern and the whole flight's
    // return: when the whole flight's energy per metre says it will fit, it
    // is flown (and checked) before any search for a cut.
    const double flown_m = whole_flight.outbound_m + whole_flight.pattern_m;
    const double j_per_m = flown_m > 0.0 ? whole_flight.pattern_j / flown_m : 0.0;
    auto rest_likely_fits = [&](Vec2 from, double s0) {
      const double way = norm(xy(point_at(s0)) - from) + (along_.back() - s0);
      return whole_flight.takeoff_j + j_per_m * way + whole_flight.rtl_j <= 0.98 * model_.usable_j();
    };
    Vec2 from = r_.home;
    double s0 = 0.0;
    for (;;) {
      std::optional<Sortie> next;
      if (s0 > 0.0 && rest_likely_fits(from, s0)) {
        Sortie rest = fly(from, piece_from(s0, along_.back()), s0, along_.back());
        if (rest.flight.energy_j() <= model_.usable_j()) next = std::move(rest);
      }
      if (!next) next = longest_sortie(from, s0);
      if (!next) {
        const Vec3 q = point_at(s0);
        std::ostringstream msg;
        msg << "battery too small: " << p_.battery_wh << " Wh with a " << p_.reserve_pct
            << " % reserve cannot fly from (" << from.x << ", " << from.y << ") to the pattern point (" << q.x << ", "
            << q.y << ") and return to a base";
        // A climb that eats the battery: the altitude is the cause.
        if (whole_flight.takeoff_j > 0.25 * model_.usable_j())
          msg << "; the climb to " << q.z << " m alone takes " << whole_flight.takeoff_j / 3600.0 << " Wh of the "
              << model_.usable_j() / 3600.0 << " Wh usable: the altitude is the limit";
        plan.complete = false;
        plan.problem = msg.str();
        break;
      }
      const bool done = next->pattern_to_m >= along_.back();
      plan.add(std::move(*next));
      if (done) break;
      from = plan.sorties.back().landing;
      s0 = plan.sorties.back().pattern_to_m;
    }
    plan.close(p_.swap_time_s);
    return plan;
  }

 private:
  // Index of the last pattern vertex at or before distance s.
  std::size_t vertex_before(double s) const {
    return static_cast<std::size_t>(std::upper_bound(along_.begin(), along_.end(), s) - along_.begin()) - 1;
  }

  Vec3 point_at(double s) const {
    if (s <= 0.0 || pattern_.size() < 2) return pattern_.front();
    if (s >= along_.back()) return pattern_.back();
    const std::size_t i = vertex_before(s);
    const double len = along_[i + 1] - along_[i];
    return pattern_[i] + ((s - along_[i]) / len) * (pattern_[i + 1] - pattern_[i]);
  }

  // The pattern between distances a and b, cut points included.
  std::vector<Vec3> piece_from(double a, double b) const {
    std::vector<Vec3> out;
    append_distinct(out, point_at(a));
    const std::size_t first = a < 0.0 ? 0 : vertex_before(a) + 1;
    for (std::size_t i = first; i < pattern_.size() && along_[i] < b; ++i)
      if (along_[i] > a) append_distinct(out, pattern_[i]);
    append_distinct(out, point_at(b));
    return out;
  }

  // The ground at p in the pattern's heights.
  double ground_z(Vec2 p) const { return grid_ ? grid_->height(p) - ref_m_ : 0.0; }

  // The transit from the ground point `from` to the resume point: round the
  // zones, from `from`'s own ground; following the terrain at the
  // trial's height above it when the pattern does. The pattern's height at
  // the resume point is within the tolerance of that, not on it: the
  // transit then ends over the resume point at the trial's height and
  // climbs or descends to it there (flying straight at it would add the
  // two departures up).
  HomeLegs transit_from(Vec2 from, Vec3 resume) const {
    HomeLegs legs;
    if (!zones_.empty()) legs.outbound = detour(from, xy(resume), zones_);
    legs.ground_z = ground_z(from);
    if (grid_ && !std::isnan(r_.follow_agl_m)) {
      std::vector<Vec2> route = {from};
      route.insert(route.end(), legs.outbound.begin(), legs.outbound.end());
      route.push_back(xy(resume));
      const std::vector<Vec3> lifted = follow_terrain(route, *grid_, ref_m_, r_.follow_agl_m, r_.follow_tolerance_m);
      legs.takeoff_z = lifted.front().z;
      legs.outbound.clear();
      for (std::size_t i = 1; i + 1 < lifted.size(); ++i) {
        legs.outbound.push_back(xy(lifted[i]));
        legs.outbound_z.push_back(lifted[i].z);
      }
      if (lifted.size() > 1 && std::abs(lifted.back().z - resume.z) > kResumeStep_m) {
        legs.outbound.push_back(xy(resume));
        legs.outbound_z.push_back(lifted.back().z);
      }
    }
    return legs;
  }

  Sortie fly(Vec2 from, std::vector<Vec3> piece, double a, double b) const {
    Sortie s;
    s.takeoff = from;
    const BaseRoute land = nearest_base(xy(piece.back()), bases_, zones_);
    s.landing = land.base;
    s.legs = transit_from(from, piece.front());
    s.legs.inbound = land.corners;
    s.legs.landing_z = ground_z(land.base);
    s.flight = fly_mission(model_, from, piece, s.landing, r_.mission_speed, p_, s.legs);
    s.waypoints = std::move(piece);
    s.pattern_from_m = a;
    s.pattern_to_m = b;
    return s;
  }

  double return_j(Vec3 q) const {
    const BaseRoute land = nearest_base(xy(q), bases_, zones_);
    return return_energy_j(model_, q, land.corners, land.base, p_, nullptr, ground_z(land.base));
  }

  // The longest sortie that resumes the pattern at s0 (flying from `from`)
  // and lands with the reserve: it leaves the pattern at the furthest point
  // from which the energy flown so far (stopping there) plus the return
  // stays within the usable energy: the last such vertex, then within the
  // segment after it to 1 mm (false position); the sortie found is then
  // flown in full and checked. The through-flight's energies are
  // integrated over a prefix only, as far as a lower bound of that sum
  // allows. None when not even the resume point can be reached and left.
  std::optional<Sortie> longest_sortie(Vec2 from, double s0) const {
    const double altitude = pattern_.front().z;
    // What the sortie flies: takeoff point, the way round the zones, the
    // resume point, then the pattern's vertices, appended as far as needed.
    const HomeLegs transit = transit_from(from, point_at(s0));
    const double takeoff_height = transit.takeoff_height(altitude);
    std::vector<Vec3> flown;
    append_distinct(flown, {from.x, from.y, takeoff_height});
    for (std::size_t i = 0; i < transit.outbound.size(); ++i)
      append_distinct(flown, {transit.outbound[i].x, transit.outbound[i].y, transit.outbound_height(i, altitude)});
    append_distinct(flown, point_at(s0));
    const std::size_t k0 = flown.size() - 1;
    std::vector<double> pattern_s(flown.size(), s0);  // the pattern distance of each flown vertex from k0 on
    std::vector<double> dist(flown.size(), 0.0);
    for (std::size_t i = 1; i < flown.size(); ++i) dist[i] = dist[i - 1] + distance(flown[i - 1], flown[i]);
    std::size_t next = vertex_before(std::max(s0, 0.0)) + 1;  // the next pattern vertex to append
    auto grow_to = [&](double d) {  // appends vertices until the flown path is d long (or the pattern ends)
      for (; next < pattern_.size() && dist.back() < d; ++next) {
        const std::size_t before = flown.size();
        append_distinct(flown, pattern_[next]);
        if (flown.size() > before) {
          pattern_s.push_back(along_[next]);
          dist.push_back(dist.back() + distance(flown[before - 1], flown[before]));
        }
      }
    };
    auto at_end = [&](std::size_t m) { return next == pattern_.size() && m + 1 == flown.size(); };

    const double takeoff = takeoff_energy_j(model_, takeoff_height - transit.ground_z, p_);
    const double usable = model_.usable_j();
    Recorder rec(model_);
    std::size_t exact = 0;  // the last vertex whose through-flight energy and speed are the whole remainder's
    // Integrates flown[0..m] (all of it exact at the pattern's end). Else
    // the prefix ends in a stop, which only lowers speeds (the through
    // flight's are at least these). Walking back from its end, at the first
    // vertex whose backward limit (reachable from the next vertex's speed
    // here) is its segment's cap, nothing from the end binds: the speed is
    // the forward one, the through flight's too, and so is everything before.
    auto integrate = [&](std::size_t m) {
      rec.clear();
      traverse_time(std::span<const Vec3>(flown.data(), m + 1), limits_, rec);
      if (rec.energy.empty()) {
        rec.energy.assign(m + 1, 0.0), rec.speed.assign(m + 1, 0.0);
        rec.length.assign(m, 0.0), rec.cap.assign(m, 0.0), rec.accel.assign(m, 1.0);
      }
      exact = m;
      if (at_end(m)) return;
      while (exact > 0) {
        --exact;
        if (reachable_speed(rec.speed[exact + 1], rec.length[exact], rec.cap[exact], rec.accel[exact], rec.jerk) >=
            rec.cap[exact])
          break;
      }
    };
    // Where a stop at q (on the segment from flown[i], or flown[i] itself)
    // stops lowering the through-flight's speeds: walking back from q, the
    // stopping flight's speed is min(the through speed, reachable from the
    // next one); from the first vertex where that is the through speed, back
    // to the start, both flights are the same (i <= exact).
    auto window_start = [&](std::size_t i, Vec3 q) {
      const double d = distance(flown[i], q);
      double v = d > 0.0 ? std::min(rec.speed[i], reachable_speed(0.0, d, rec.cap[i], rec.accel[i], rec.jerk)) : 0.0;
      std::size_t j = i;
      while (j > 0 && v < rec.speed[j]) {
        --j;
        v = std::min(rec.speed[j], reachable_speed(v, rec.length[j], rec.cap[j], rec.accel[j], rec.jerk));
      }
      return j;
    };
    // Energy of stopping at q, reached along flown[0..i] then q; i <= exact.
    std::vector<Vec3> tail;
    auto stop_at = [&](std::size_t i, Vec3 q) {
      const std::size_t j = window_start(i, q);
      tail.assign(flown.begin() + static_cast<std::ptrdiff_t>(j), flown.begin() + static_cast<std::ptrdiff_t>(i) + 1);
      append_distinct(tail, q);
      return takeoff + rec.energy[j] + traverse_energy_j(model_, tail, limits_, nullptr, rec.speed[j], 0.0) + return_j(q);
    };
    // A lower bound of stop_at(i) that grows along the path: the takeoff,
    // the through-flight up to where a stop at i starts to change it, and
    // the cheapest return (its climb and descent, no cruise).
    // Over terrain the descent alone (at least rtl_altitude_m, whatever the
    // bases' ground and the point left from).
    const Vec2 b0 = bases_.front();
    const double r_min = grid_ ? descent_energy_j(model_, p_.rtl_altitude_m, p_)
                               : return_energy_j(model_, {b0.x, b0.y, altitude}, {}, b0, p_);
    auto lower = [&](std::size_t i) { return takeoff + rec.energy[window_start(i, flown[i])] + r_min; };
    // Integrate as far as a battery could go, further until the bound says no further.
    double reach_m = j_per_m_ > 0.0 ? usable / j_per_m_ : 1e300;
    for (;;) {
      grow_to(dist[k0] + reach_m + 2.0 * brake_m_);
      integrate(flown.size() - 1);
      if (exact >= k0 && (at_end(exact) || lower(exact) > usable)) break;
      reach_m *= 2.0;
    }
    if (lower(k0) > usable) return std::nullopt;
    // The last vertex the bound allows (it grows: bisection)...
    std::size_t last = exact;
    if (lower(exact) > usable) {
      std::size_t ok = k0, bad = exact;
      while (bad - ok > 1) {
        const std::size_t mid = ok + (bad - ok) / 2;
        (lower(mid) <= usable ? ok : bad) = mid;
      }
      last = ok;
    }
    // ...and from there back, the last from which the return fits: the
    // furthest point of the pattern the sortie can leave it at (the sum
    // need not grow everywhere: a leg towards the base lowers the return).
    std::size_t lo = last + 1;
    for (std::size_t i = last + 1; i-- > k0;)
      if (stop_at(i, flown[i]) <= usable) {
        lo = i;
        break;
      }
    if (lo > last) return std::nullopt;
    if (at_end(lo)) {  // the rest of the pattern
      Sortie rest = fly(from, piece_from(s0, along_.back()), s0, along_.back());
      if (rest.flight.energy_j() <= usable) return rest;
      if (lo == k0) return std::nullopt;
      --lo;  // rounding: the whole rest does not fit after all; cut in its last segment
    }
    const std::size_t hi = lo + 1;
    // Along the segment lo -> hi, by false position (the Illinois variant):
    // the energy is nearly linear in the distance along a segment.
    const Vec3 a = flown[lo], b = flown[hi];
    const double len = distance(a, b);
    double f_lo = 0.0, f_hi = 1.0;
    double g_lo = stop_at(lo, a) - usable, g_hi = stop_at(lo, b) - usable;  // <= 0 and > 0
    if (g_hi <= 0.0) f_lo = f_hi;  // rounding: b fits after all
    int side = 0;
    for (int it = 0; it < 100 && (f_hi - f_lo) * len > 1e-3; ++it) {
      double f = g_hi > g_lo ? f_lo + (f_hi - f_lo) * (-g_lo) / (g_hi - g_lo) : 0.5 * (f_lo + f_hi);
      // Keep the step inside and at least a tenth of a millimetre from either end.
      const double guard = std::min(0.5 * (f_hi - f_lo), 1e-4 / len);
      f = std::clamp(f, f_lo + guard, f_hi - guard);
      const double g = stop_at(lo, a + f * (b - a)) - usable;
      if (g <= 0.0) {
        f_lo = f, g_lo = g;
        if (side == -1) g_hi *= 0.5;
        side = -1;
      } else {
        f_hi = f, g_hi = g;
        if (side == 1) g_lo *= 0.5;
        side = 1;
      }
    }
    // The exact sortie must fit; step back if rounding says otherwise.
    const double s_a = pattern_s[lo];
    for (int tries = 0; tries < 30 && f_lo * len >= 1e-3; ++tries, f_lo *= 0.5) {
      const double s = s_a + f_lo * len;
      Sortie sortie = fly(from, piece_from(s0, s), s0, s);
      if (sortie.flight.energy_j() <= usable) return sortie;
    }
    if (!(s_a > s0 + 1e-3)) return std::nullopt;
    Sortie sortie = fly(from, piece_from(s0, s_a), s0, s_a);
    if (sortie.flight.energy_j() <= usable) return sortie;
    return std::nullopt;
  }

  const SortieRequest& r_;
  const VehicleProfile& p_;
  PowerModel model_;
  PathLimits limits_;
  std::vector<Vec2> bases_;
  std::vector<Ring> zones_;
  const TerrainGrid* grid_ = nullptr;  // a model that is not flat
  double ref_m_ = 0.0;                 // its ground at home: the pattern's z = 0
  std::vector<Vec3> pattern_;
  std::vector<double> along_;
  double brake_m_ = 0.0, j_per_m_ = 0.0;
};

}  // namespace

SortiePlan plan_sorties(const SortieRequest& request, const FlightFigures* single) {
  const VehicleProfile& p = *request.profile;
  // The common case, cheaply: the whole flight, already flown, fits.
  if (single && !request.waypoints->empty() && fits_one_battery(*single, p)) {
    SortiePlan plan;
    Sortie s;
    s.takeoff = request.home;
    s.landing = request.bases.size() <= 1 ? (request.bases.empty() ? request.home : request.bases.front())
                                          : nearest_base(xy(request.waypoints->back()), request.bases,
                                                         request.keep_out ? *request.keep_out : std::vector<Ring>{})
                                                .base;
    const std::vector<Ring> none;
    const std::vector<Ring>& zones = request.keep_out ? *request.keep_out : none;
    s.legs = request.home_legs ? *request.home_legs : home_legs(request.home, *request.waypoints, zones);
    if (s.landing != request.home && !zones.empty()) s.legs.inbound = detour(xy(request.waypoints->back()), s.landing, zones);
    s.legs.landing_z = ground_z_at(request.ground, request.home, s.landing);
    s.waypoints = *request.waypoints;
    s.pattern_to_m = single->pattern_m;
    s.flight = *single;
    plan.flight_time_s = plan.total_time_s = single->timing.flight_time_s;
    plan.transit_m = single->transit_m;
    plan.energy_j = plan.whole_energy_j = single->energy_j();
    plan.whole_flight_time_s = single->timing.flight_time_s;
    plan.sorties.push_back(std::move(s));
    return plan;
  }
  return Splitter(request).run(single);
}

}  // namespace sarbench
