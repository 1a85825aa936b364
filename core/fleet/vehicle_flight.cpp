#include "core/fleet/vehicle_flight.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/fixed_wing_sorties.hpp"

namespace sarbench {

std::vector<double> candidate_directions(const SearchArea& area) {
  std::vector<double> out;
  auto add = [&](double deg) {
    deg = std::fmod(deg, 360.0);
    if (deg < 0.0) deg += 360.0;
    if (deg >= 360.0 - 1e-12) deg = 0.0;
    for (double d : out)
      if (std::abs(d - deg) < 1e-9) return;
    out.push_back(deg);
  };
  auto edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2 d = ring[(i + 1) % ring.size()] - ring[i];
      if (norm(d) > 0.0) {
        const double deg = std::atan2(d.y, d.x) * 180.0 / std::numbers::pi;
        add(deg);
        add(deg + 180.0);
      }
    }
  };
  for (std::size_t k = 0; k < area.part_count(); ++k) {
    edges(area.part(k).outer());
    for (const Ring& h : area.part(k).holes()) edges(h);
  }
  for (const Ring& z : area.keep_out) edges(z);
  for (int deg = 0; deg < 360; ++deg) add(deg);
  return out;
}

namespace {

// A fixed-wing flies its pattern's corners as Dubins turns, its tracks in a
// skip order: the path it flies replaces the pattern's waypoints (and its
// search marks follow it); a multirotor flies the waypoints as they are.
void as_flown(std::vector<Vec3>& path, std::vector<bool>& search, Vec2 base, const FlightConditions& c,
              int* turns) {
  if (!cruises_as_plane(*c.profile) || path.empty()) return;
  FixedWingPlan p = fixed_wing_plan(base, path, search, *c.profile, c.speed_m_s, true, c.wind);
  path = std::move(p.waypoints);
  search = std::move(p.search);
  if (turns) *turns = p.turns;
}

}  // namespace

VehicleFlight plan_vehicle_flight(const VehiclePlanRequest& plan, CoverageRequest request, Vec2 base,
                                  const FlightConditions& conditions) {
  VehicleFlight out;
  int turns = -1;
  request.home = base;
  // The prior-aware patterns plan for this flight (in wind by their legs'
  // ground time) and fit a flight-time budget as it flies.
  const FlightConditions planned_for = conditions.timing_only();
  request.flight = &planned_for;
  if (plan.budget.flight_time_s && !plan.budget.path_length_m) request.budget_s = *plan.budget.flight_time_s;
  std::vector<Vec3> path;
  std::vector<bool> search;
  std::optional<Flight> flown;  // the flight of `path`, when the objective flew it
  if (plan.best && plan.pattern) {
    double best = 0.0;
    bool found = false;
    std::string last_error;
    for (double angle : candidate_directions(request.area)) {
      request.direction_deg = angle;
      TrackedPlan p;
      try {
        p = plan.pattern->plan_tracks(request);
      } catch (const std::invalid_argument& e) {
        last_error = e.what();
        continue;
      }
      int candidate_turns = -1;
      as_flown(p.waypoints, p.search, base, conditions, &candidate_turns);
      const FlightConditions timing = conditions.timing_only();
      const DirectionCandidate candidate(p.waypoints, base, timing);
      const double score = plan.best->score(candidate);
      if (!found || score < best) {
        found = true, best = score, out.angle_deg = angle;
        if (candidate.flown()) flown = candidate.flight();
        else flown.reset();
        path = std::move(p.waypoints);
        search = std::move(p.search);
        turns = candidate_turns;
      }
    }
    if (!found) throw std::invalid_argument(last_error);
  } else {
    if (plan.pattern) {
      TrackedPlan p = plan.pattern->plan_tracks(request);
      path = std::move(p.waypoints);
      search = std::move(p.search);
    } else {
      path = *plan.route;
    }
    as_flown(path, search, base, conditions, &turns);
    out.angle_deg = request.direction_deg;
  }
  // Flown with its energy when it is final; a budget's cut is flown so.
  const bool cut = plan.budget.path_length_m || plan.budget.flight_time_s;
  Flight f = flown ? std::move(*flown)
                   : fly(base, std::move(path), base, cut ? conditions.timing_only() : conditions,
                         plan.route ? plan.route_takeoff_z : std::numeric_limits<double>::quiet_NaN());
  // The budget: the search stops there (return and landing follow).
  if (plan.budget.path_length_m) {
    f = cut_to_length(f, *plan.budget.path_length_m, conditions);
  } else if (plan.budget.flight_time_s) {
    f = cut_to_mission_time(f, *plan.budget.flight_time_s, conditions);
    if (f.empty()) throw std::invalid_argument("the flight_time_s budget does not even cover the takeoff");
  }
  // Terrain following added vertices: each new segment is a search track
  // when the planned segment it lies on is.
  if (!f.pattern_leg.empty() && !search.empty()) {
    std::vector<bool> lifted(f.pattern_leg.size(), false);
    for (std::size_t j = 0; j < lifted.size(); ++j)
      lifted[j] = f.pattern_leg[j] < search.size() && search[f.pattern_leg[j]];
    search = std::move(lifted);
  }
  out.flight = std::move(f);
  out.search = std::move(search);
  out.turns = turns;
  return out;
}

VehicleFigures vehicle_figures(const Flight& flight, const std::vector<Vec2>& bases,
                               const FlightConditions& conditions) {
  VehicleFigures out;
  out.timing = flight.timing;
  const VehicleProfile& profile = *conditions.profile;
  const std::optional<PowerModel> own = conditions.power ? std::nullopt : std::optional<PowerModel>(PowerModel(profile, conditions.wind));
  const PowerModel& model = conditions.power ? *conditions.power : *own;
  const FlightFigures home = flight.energy ? *flight.energy : flight_figures(flight, model, conditions);
  out.single = home;
  if (cruises_as_plane(profile)) {
    // A plane or VTOL lands at the base nearest to where it stops, in a
    // straight line; its sorties are cut from its flown path
    // (fixed_wing_sorties.hpp), each flown by its own model (a VTOL's
    // vertical takeoff, transitions and vertical landing at the bases).
    if (flight.empty()) return out;
    const Vec2 landing = nearest_base_straight(xy(flight.waypoints.back()), bases, flight.takeoff);
    if (landing != flight.landing)
      out.single = fly_fixed_wing(flight.takeoff, flight.waypoints, landing, profile, conditions.speed_m_s,
                                  conditions.wind);
    out.fits = fits_one_battery(out.single, profile);
    if (!out.fits)
      out.split = plan_fixed_wing_sorties(flight.takeoff, flight.waypoints, bases, profile, conditions.speed_m_s,
                                          conditions.wind);
    return out;
  }
  static const std::vector<Ring> no_zones;
  const std::vector<Ring>& zones = conditions.zones ? *conditions.zones : no_zones;
  if (!bases.empty() && !flight.empty()) {
    const BaseRoute land = nearest_base(xy(flight.waypoints.back()), bases, zones);
    out.single = land_elsewhere(model, home, flight.waypoints.back(), land.corners, land.base, profile,
                                ground_z_at(conditions.ground, flight.takeoff, land.base));
  }
  // No waypoints: no sortie (split stays the empty plan).
  out.fits = !flight.empty() && fits_one_battery(out.single, profile);
  if (!out.fits && !flight.empty()) {
    SortieRequest request{flight.takeoff, &flight.waypoints, conditions.speed_m_s, &profile, bases, &zones,
                          &flight.legs, conditions.wind};
    request.ground = conditions.ground;
    if (conditions.ground && conditions.terrain && conditions.terrain->grid) {
      request.follow_agl_m = conditions.terrain->agl_m;
      request.follow_tolerance_m = conditions.terrain->tolerance_m;
    }
    out.split = plan_sorties(request, &out.single);
  }
  return out;
}

FleetTimes fleet_times(const std::vector<MissionTiming>& timings) {
  FleetTimes f;
  for (std::size_t k = 0; k < timings.size(); ++k) {
    const double t = timings[k].flight_time_s;
    f.sum_flight_time_s += t;
    if (k == 0 || t > f.makespan_s) f.makespan_s = t, f.last = k;
  }
  return f;
}

}  // namespace sarbench
