#include "core/energy/sorties.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/coverage/transit.hpp"
#include "core/path/path_metrics.hpp"

namespace sarbench {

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

// Records, per vertex of a traversed path, the energy so far and the speed.
class Recorder final : public SegmentVisitor {
 public:
  explicit Recorder(const PowerModel& m) : model_(m) {}
  void visit(const FlownSegment& s) override {
    if (energy.empty()) energy.push_back(0.0), speed.push_back(s.timing.v_in);
    energy.push_back(energy.back() + segment_energy_j(model_, s));
    speed.push_back(s.timing.v_out);
    top_speed = std::max(top_speed, s.timing.peak);
    min_accel = std::min(min_accel, s.accel);
    jerk = s.jerk;
  }
  std::vector<double> energy, speed;
  double top_speed = 0.0, min_accel = 1e300, jerk = 0.0;

 private:
  const PowerModel& model_;
};

void append_distinct(std::vector<Vec3>& path, Vec3 p) {
  if (path.empty() || distance(path.back(), p) > 1e-12) path.push_back(p);
}

class Splitter {
 public:
  explicit Splitter(const SortieRequest& r)
      : r_(r), p_(*r.profile), model_(p_), limits_(path_limits(p_, r.mission_speed)), bases_(r.bases) {
    if (bases_.empty()) bases_.push_back(r.home);
    if (r.keep_out) zones_ = *r.keep_out;
    for (const Vec3& w : *r.waypoints) append_distinct(pattern_, w);
    along_.push_back(0.0);
    for (std::size_t i = 1; i < pattern_.size(); ++i) along_.push_back(along_.back() + distance(pattern_[i - 1], pattern_[i]));
  }

  SortiePlan run(const FlightFigures* single) {
    SortiePlan plan;
    Vec2 from = r_.home;
    double s0 = 0.0;
    if (pattern_.empty()) return plan;
    for (bool first = true;; first = false) {
      std::vector<Vec3> piece = piece_from(s0, along_.back());
      Sortie whole = fly(from, piece, s0, along_.back(), first ? single : nullptr);
      if (first) plan.whole_energy_j = whole.flight.energy_j(), plan.whole_flight_time_s = whole.flight.timing.flight_time_s;
      if (whole.flight.energy_j() <= model_.usable_j()) {
        add(plan, std::move(whole));
        break;
      }
      const double s1 = cut(from, s0);
      if (!(s1 > s0 + 1e-3)) {
        const Vec3 q = point_at(s0);
        std::ostringstream msg;
        msg << "battery too small: " << p_.battery_wh << " Wh with a " << p_.reserve_pct
            << " % reserve cannot fly from (" << from.x << ", " << from.y << ") to the pattern point (" << q.x << ", "
            << q.y << ") and return to a base";
        plan.complete = false;
        plan.problem = msg.str();
        break;
      }
      add(plan, fly(from, piece_from(s0, s1), s0, s1, nullptr));
      from = plan.sorties.back().landing;
      s0 = s1;
    }
    if (!plan.sorties.empty())
      plan.total_time_s = plan.flight_time_s + p_.swap_time_s * static_cast<double>(plan.sorties.size() - 1);
    return plan;
  }

 private:
  void add(SortiePlan& plan, Sortie s) const {
    plan.flight_time_s += s.flight.timing.flight_time_s;
    plan.transit_m += s.flight.transit_m;
    plan.energy_j += s.flight.energy_j();
    plan.sorties.push_back(std::move(s));
  }

  Vec3 point_at(double s) const {
    if (s <= 0.0 || pattern_.size() < 2) return pattern_.front();
    if (s >= along_.back()) return pattern_.back();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(along_.begin(), along_.end(), s) - along_.begin()) - 1;
    const double len = along_[i + 1] - along_[i];
    return pattern_[i] + ((s - along_[i]) / len) * (pattern_[i + 1] - pattern_[i]);
  }

  // The pattern between distances a and b, cut points included.
  std::vector<Vec3> piece_from(double a, double b) const {
    std::vector<Vec3> out;
    append_distinct(out, point_at(a));
    for (std::size_t i = 0; i < pattern_.size(); ++i)
      if (along_[i] > a && along_[i] < b) append_distinct(out, pattern_[i]);
    append_distinct(out, point_at(b));
    return out;
  }

  Sortie fly(Vec2 from, std::vector<Vec3> piece, double a, double b, const FlightFigures* known) const {
    Sortie s;
    s.takeoff = from;
    const BaseRoute land = nearest_base(xy(piece.back()), bases_, zones_);
    s.landing = land.base;
    if (!zones_.empty()) s.legs.outbound = detour(from, xy(piece.front()), zones_);
    s.legs.inbound = land.corners;
    s.flight = known ? *known : fly_mission(model_, from, piece, s.landing, r_.mission_speed, p_, s.legs);
    s.waypoints = std::move(piece);
    s.pattern_from_m = a;
    s.pattern_to_m = b;
    return s;
  }

  double return_j(Vec3 q) const {
    const BaseRoute land = nearest_base(xy(q), bases_, zones_);
    return return_energy_j(model_, q, land.corners, land.base, p_);
  }

  // Where a sortie that resumes at s0 (flying from `from`) must leave the
  // pattern: the last point before the first at which the energy flown so
  // far (stopping there) plus the return would eat into the reserve.
  double cut(Vec2 from, double s0) const {
    const double altitude = pattern_.front().z;
    std::vector<Vec3> flown;
    append_distinct(flown, {from.x, from.y, altitude});
    if (!zones_.empty())
      for (const Vec2& c : detour(from, xy(point_at(s0)), zones_)) append_distinct(flown, {c.x, c.y, altitude});
    std::vector<double> pattern_s;           // the pattern distance of each flown vertex from `first` on
    append_distinct(flown, point_at(s0));
    const std::size_t k0 = flown.size() - 1;
    pattern_s.assign(flown.size(), s0);
    for (std::size_t i = 0; i < pattern_.size(); ++i)
      if (along_[i] > s0) {
        const std::size_t before = flown.size();
        append_distinct(flown, pattern_[i]);
        if (flown.size() > before) pattern_s.push_back(along_[i]);
      }
    Recorder rec(model_);
    traverse_time(flown, limits_, rec);
    if (rec.energy.empty()) rec.energy.assign(flown.size(), 0.0), rec.speed.assign(flown.size(), 0.0);
    std::vector<double> dist(flown.size(), 0.0);
    for (std::size_t i = 1; i < flown.size(); ++i) dist[i] = dist[i - 1] + distance(flown[i - 1], flown[i]);
    // A stop at a vertex changes the speeds only within braking distance
    // of it: up to there the through-flight's energy holds.
    const double brake = rec.min_accel < 1e300
                             ? speed_change_distance(0.0, rec.top_speed, rec.min_accel, rec.jerk) + 1e-6
                             : 0.0;
    const double takeoff = takeoff_energy_j(model_, altitude, p_);
    // Energy of stopping at q, reached along flown[0..i] then q (q == flown[i] allowed).
    auto stop_at = [&](std::size_t i, Vec3 q) {
      const double d_q = dist[i] + distance(flown[i], q);
      std::size_t j = i;
      while (j > 0 && d_q - dist[j] < brake) --j;
      std::vector<Vec3> tail(flown.begin() + static_cast<std::ptrdiff_t>(j), flown.begin() + static_cast<std::ptrdiff_t>(i) + 1);
      append_distinct(tail, q);
      return takeoff + rec.energy[j] + traverse_energy_j(model_, tail, limits_, nullptr, rec.speed[j], 0.0) + return_j(q);
    };
    const double usable = model_.usable_j();
    std::size_t bad = flown.size();
    for (std::size_t i = k0; i < flown.size(); ++i)
      if (stop_at(i, flown[i]) > usable) {
        bad = i;
        break;
      }
    if (bad == k0) return s0;
    if (bad == flown.size()) return along_.back();  // rounding: the whole piece fits
    // Bisection along the segment into the first vertex that fails.
    const Vec3 a = flown[bad - 1], b = flown[bad];
    double lo = 0.0, hi = 1.0;
    const double len = distance(a, b);
    while ((hi - lo) * len > 1e-3) {
      const double mid = 0.5 * (lo + hi);
      if (stop_at(bad - 1, a + mid * (b - a)) <= usable) lo = mid;
      else hi = mid;
    }
    // The exact sortie must fit; step back if rounding says otherwise.
    const double s_a = pattern_s[bad - 1];
    for (int tries = 0; tries < 30; ++tries) {
      const double s = s_a + lo * len;
      const std::vector<Vec3> piece = piece_from(s0, s);
      if (fly(from, piece, s0, s, nullptr).flight.energy_j() <= usable) return s;
      lo *= 0.5;
      if (lo * len < 1e-3) break;
    }
    return s_a;
  }

  const SortieRequest& r_;
  const VehicleProfile& p_;
  PowerModel model_;
  PathLimits limits_;
  std::vector<Vec2> bases_;
  std::vector<Ring> zones_;
  std::vector<Vec3> pattern_;
  std::vector<double> along_;
};

}  // namespace

SortiePlan plan_sorties(const SortieRequest& request, const FlightFigures* single) {
  const VehicleProfile& p = *request.profile;
  // The common case, cheaply: the whole flight, already flown, fits.
  if (single && !request.waypoints->empty() &&
      single->energy_j() <= p.battery_wh * 3600.0 * (1.0 - p.reserve_pct / 100.0)) {
    SortiePlan plan;
    Sortie s;
    s.takeoff = request.home;
    s.landing = request.bases.size() <= 1 ? (request.bases.empty() ? request.home : request.bases.front())
                                          : nearest_base(xy(request.waypoints->back()), request.bases,
                                                         request.keep_out ? *request.keep_out : std::vector<Ring>{})
                                                .base;
    const std::vector<Ring> none;
    const std::vector<Ring>& zones = request.keep_out ? *request.keep_out : none;
    s.legs = home_legs(request.home, *request.waypoints, zones);
    if (s.landing != request.home && !zones.empty()) s.legs.inbound = detour(xy(request.waypoints->back()), s.landing, zones);
    s.waypoints = *request.waypoints;
    s.pattern_to_m = path_length(*request.waypoints);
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
