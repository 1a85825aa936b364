#include "core/flight/fixed_wing_sorties.hpp"

#include <cmath>
#include <sstream>

#include "core/energy/fixed_wing_power.hpp"
#include "core/flight/fixed_wing_flight.hpp"

namespace sarbench {

Vec2 nearest_base_straight(Vec2 p, const std::vector<Vec2>& bases, Vec2 home) {
  if (bases.empty()) return home;
  Vec2 best = bases.front();
  for (const Vec2& b : bases)
    if (norm(b - p) < norm(best - p)) best = b;
  return best;
}

std::vector<Vec3> fixed_wing_sortie_path(const Sortie& s) {
  std::vector<Vec3> out;
  const double z = s.waypoints.empty() ? 0.0 : s.waypoints.front().z;
  out.reserve(s.legs.outbound.size() + s.waypoints.size());
  for (const Vec2& c : s.legs.outbound) out.push_back({c.x, c.y, z});
  out.insert(out.end(), s.waypoints.begin(), s.waypoints.end());
  return out;
}

namespace {

class FixedWingSplitter {
 public:
  FixedWingSplitter(Vec2 home, const std::vector<Vec3>& flown, const std::vector<Vec2>& bases,
                    const VehicleProfile& p, double speed, Vec2 wind)
      : home_(home), flown_(flown), bases_(bases), p_(p), speed_(speed), wind_(wind),
        usable_j_(FixedWingPower(p).usable_j()) {
    along_.push_back(0.0);
    for (std::size_t i = 1; i < flown_.size(); ++i) along_.push_back(along_.back() + distance(flown_[i - 1], flown_[i]));
  }

  SortiePlan run() {
    SortiePlan plan;
    if (flown_.empty()) return plan;
    const double total = along_.back();
    Sortie whole = sortie(home_, 0.0, total);
    plan.whole_energy_j = whole.flight.energy_j();
    plan.whole_flight_time_s = whole.flight.timing.flight_time_s;
    Vec2 from = home_;
    double s0 = 0.0;
    for (;;) {
      Sortie next = sortie(from, s0, total);
      if (next.flight.energy_j() > usable_j_) {
        // The longest piece that fits: the energy grows along the path but
        // for the return's share, so bisection keeps a piece that fits.
        double lo = s0, hi = total;
        bool found = false;
        for (int it = 0; it < 60 && hi - lo > 1e-3; ++it) {
          const double mid = 0.5 * (lo + hi);
          Sortie s = sortie(from, s0, mid);
          if (s.flight.energy_j() <= usable_j_) {
            lo = mid, next = std::move(s), found = true;
          } else {
            hi = mid;
          }
        }
        if (!found || !(lo > s0 + 1e-3)) {
          const Vec3 q = point_at(s0);
          std::ostringstream msg;
          msg << "battery too small: " << p_.battery_wh << " Wh with a " << p_.reserve_pct
              << " % reserve cannot fly the "
              << (p_.type == VehicleType::vtol ? "VTOL" : "plane") << " from (" << from.x << ", " << from.y << ") to the path point (" << q.x
              << ", " << q.y << ") and return to a base";
          plan.complete = false;
          plan.problem = msg.str();
          break;
        }
      }
      const bool done = next.pattern_to_m >= total;
      plan.add(std::move(next));
      if (done) break;
      from = plan.sorties.back().landing;
      s0 = plan.sorties.back().pattern_to_m;
    }
    plan.close(p_.swap_time_s);
    return plan;
  }

 private:
  std::size_t vertex_before(double s) const {
    return static_cast<std::size_t>(std::upper_bound(along_.begin(), along_.end(), s) - along_.begin()) - 1;
  }
  Vec3 point_at(double s) const {
    if (s <= 0.0 || flown_.size() < 2) return flown_.front();
    if (s >= along_.back()) return flown_.back();
    const std::size_t i = vertex_before(s);
    return flown_[i] + ((s - along_[i]) / (along_[i + 1] - along_[i])) * (flown_[i + 1] - flown_[i]);
  }
  std::vector<Vec3> piece(double a, double b) const {
    std::vector<Vec3> out{point_at(a)};
    for (std::size_t i = a <= 0.0 ? 1 : vertex_before(a) + 1; i < flown_.size() && along_[i] < b; ++i)
      if (along_[i] > a) out.push_back(flown_[i]);
    const Vec3 end = point_at(b);
    if (distance(out.back(), end) > 1e-12) out.push_back(end);
    return out;
  }

  // The sortie from `from` flying the path between distances a and b.
  Sortie sortie(Vec2 from, double a, double b) const {
    Sortie s;
    s.takeoff = from;
    s.pattern_from_m = a;
    s.pattern_to_m = b;
    s.waypoints = piece(a, b);
    if (a > 0.0 && s.waypoints.size() >= 2) {
      // Climb out towards the resume point and turn onto the path there:
      // the plan of the piece's first two points ends with them.
      const FixedWingPlan join = fixed_wing_plan(from, {s.waypoints[0], s.waypoints[1]}, {}, p_, speed_, false, wind_);
      for (std::size_t i = 0; i + 2 < join.waypoints.size(); ++i) s.legs.outbound.push_back(xy(join.waypoints[i]));
    }
    s.landing = nearest_base_straight(xy(s.waypoints.back()), bases_, home_);
    s.flight = fly_fixed_wing(from, fixed_wing_sortie_path(s), s.landing, p_, speed_, wind_);
    return s;
  }

  Vec2 home_;
  const std::vector<Vec3>& flown_;
  const std::vector<Vec2>& bases_;
  const VehicleProfile& p_;
  double speed_;
  Vec2 wind_;
  double usable_j_;
  std::vector<double> along_;
};

}  // namespace

SortiePlan plan_fixed_wing_sorties(Vec2 home, const std::vector<Vec3>& flown, const std::vector<Vec2>& bases,
                                   const VehicleProfile& profile, double mission_speed, Vec2 wind) {
  return FixedWingSplitter(home, flown, bases, profile, mission_speed, wind).run();
}

}  // namespace sarbench
