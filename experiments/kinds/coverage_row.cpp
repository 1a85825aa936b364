// A coverage trial's row: its identity, the flight, energy, sortie and
// coverage columns, and the search figures, each from the plan and flights
// core/ made (coverage_kind.cpp).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/flight/fixed_wing_flight.hpp"
#include "core/flight/flight_agl.hpp"
#include "core/random/rng.hpp"
#include "core/search/area_detection.hpp"
#include "core/search/detection.hpp"
#include "core/search/sortie_timeline.hpp"
#include "experiments/kinds/coverage_spec.hpp"

namespace sarbench {

void CoverageSpec::fill_identity(const Trial& t, ResultRow& row) const {
  const auto& r = static_cast<const CoverageRecipe&>(*t.recipe);
  if (r.camera) row.set_real(Column::gsd_cm_px, camera_footprint(*r.camera, r.above_home_m).gsd_m_px * 100.0);
  row.set_text(Column::region, r.region->name);
  row.set_text(Column::home, r.region->home_label);
  row.set_real(Column::length_m, r.region->length_m);
  row.set_real(Column::breadth_m, r.region->breadth_m);
  row.set_real(Column::sweep_width_m, r.sweep_width_m);
  row.set_real(Column::altitude_m, r.altitude_m);
  row.set_real(Column::speed_m_s, r.speed_m_s);
  // Calm air leaves them empty, as results from before winds were.
  if (r.wind_speed_m_s > 0.0) {
    row.set_real(Column::wind_speed_m_s, r.wind_speed_m_s);
    row.set_real(Column::wind_from_deg, r.wind_from_deg);
  }
}

// The flight, energy, sortie and coverage columns. A fleet's counts and
// lengths are totals; its times are those of the vehicle that lands last
// (one vehicle: its own).
void CoverageSpec::fill_flight_columns(const Trial& t, const CoverageRecipe& r, const CoveragePlan& plan,
                                       const FleetFigures& figures, ResultRow& row) const {
  const std::vector<VehicleFlight>& flights = plan.flights;
  std::vector<MissionTiming> timings;
  timings.reserve(flights.size());
  for (const VehicleFigures& v : figures) timings.push_back(v.timing);
  const FleetTimes fleet = fleet_times(timings);
  const MissionTiming& timing = timings[fleet.last];
  if (flights.front().angle_deg) row.set_real(Column::sweep_angle_deg, *flights.front().angle_deg);
  row.set_real(Column::plan_time_ms, plan.plan_ms);
  row.set_text(Column::status, "ok");
  std::size_t waypoints = 0;
  std::int64_t photos = 0;
  std::optional<CameraFootprint> foot;
  if (r.camera) foot = camera_footprint(*r.camera, r.above_home_m);
  for (std::size_t k = 0; k < flights.size(); ++k) {
    waypoints += flights[k].path().size();
    if (foot) photos += photos_taken(flights[k].path(), flights[k].search, foot->trigger_distance_m);
  }
  row.set_integer(Column::waypoints, static_cast<std::int64_t>(waypoints));
  row.set_real(Column::path_length_m, plan.length_m);
  row.set_real(Column::flown_speed_m_s, flown_speed(vehicle_profiles(t, r).front(), r.speed_m_s));
  row.set_integer(Column::turns, plan.turns);
  row.set_real(Column::mission_time_s, timing.mission_time_s);
  row.set_real(Column::rtl_time_s, timing.rtl_time_s);
  row.set_real(Column::flight_time_s, timing.flight_time_s);
  // Set with a fleet only: a parameter column groups rows, and rows of
  // experiments without one group as they did before fleets.
  if (fleet_) row.set_integer(Column::vehicles, static_cast<std::int64_t>(flights.size()));
  row.set_real(Column::makespan_s, fleet.makespan_s);
  row.set_real(Column::sum_flight_time_s, fleet.sum_flight_time_s);
  // Sorties: counts, energy and transits of the fleet added up; its total
  // time that of the vehicle that is done last. A vehicle whose battery
  // cannot split its flight (a pattern point beyond a round trip from
  // every base) fails the trial with the split's problem.
  double energy_j = 0.0, air_s = 0.0, total_s = 0.0, transit_m = 0.0;
  std::int64_t sortie_count = 0;
  for (std::size_t k = 0; k < flights.size(); ++k) {
    const VehicleFigures& v = figures[k];
    if (!v.fits && !v.split.complete)
      throw std::invalid_argument(flights.size() == 1 ? v.split.problem
                                                      : "vehicle " + std::to_string(k + 1) + " of " +
                                                            std::to_string(flights.size()) + ": " + v.split.problem);
    energy_j += v.energy_j();
    air_s += v.air_s();
    transit_m += v.transit_m();
    total_s = std::max(total_s, v.total_s());
    sortie_count += static_cast<std::int64_t>(v.sorties());
  }
  row.set_real(Column::energy_wh, energy_j / 3600.0);
  row.set_real(Column::mean_power_w, air_s > 0.0 ? energy_j / air_s : 0.0);
  row.set_integer(Column::sorties, sortie_count);
  row.set_real(Column::total_time_s, total_s);
  row.set_real(Column::transit_m, transit_m);
  const CoverageFigures& cover = plan.cover;
  row.set_real(Column::coverage_ratio, cover.coverage_ratio);
  row.set_real(Column::area_m2, cover.area_m2);
  row.set_real(Column::covered_area_m2, cover.covered_area_m2);
  row.set_real(Column::overlap_ratio, cover.overlap_ratio);
  if (foot) {
    // Over a terrain model the sampling distance follows the height above
    // the ground along the search tracks; flat: the nominal everywhere.
    double k_min = 1.0, k_mean = 1.0, k_max = 1.0;
    if (!plan.scales.empty()) {
      double length = 0.0, sum = 0.0;
      bool any = false;
      for (std::size_t k = 0; k < flights.size(); ++k) {
        const ScaleStats s = scale_stats(flights[k].path(), plan.scales[k], flights[k].search);
        if (!s.any) continue;
        k_min = any ? std::min(k_min, s.min) : s.min;
        k_max = any ? std::max(k_max, s.max) : s.max;
        if (!any) k_mean = s.mean;
        length += s.length_m, sum += s.length_m * s.mean;
        any = true;
      }
      if (length > 0.0) k_mean = sum / length;
    }
    const double gsd_min = k_min * foot->gsd_m_px, gsd_mean = k_mean * foot->gsd_m_px, gsd_max = k_max * foot->gsd_m_px;
    row.set_real(Column::gsd_cm_px, gsd_mean * 100.0);
    row.set_real(Column::gsd_min_cm_px, gsd_min * 100.0);
    row.set_real(Column::gsd_max_cm_px, gsd_max * 100.0);
    row.set_integer(Column::photos, photos);
  }
  if (r.region->terrain) fill_terrain_columns(t, r, flights, figures, row);
}

// Over a terrain model: the height above the ground along every vehicle's
// flight and, when it is split, along each of its battery sorties (their
// transits and returns), and status `terrain` (with where) below the
// profile's clearance.
void CoverageSpec::fill_terrain_columns(const Trial& t, const CoverageRecipe& r,
                                        const std::vector<VehicleFlight>& flights, const FleetFigures& figures,
                                        ResultRow& row) const {
  const std::vector<VehicleProfile> profiles = vehicle_profiles(t, r);
  AglRange all;
  std::size_t lowest_vehicle = 0;
  bool lowest_on_return = false;
  double rtl_alt = 0.0, ret_min = 0.0;
  auto add = [&](std::size_t k, const FlightAgl& a) {
    const AglRange whole = a.whole();
    if (whole.nodata) {
      std::ostringstream s;
      s << "the terrain model has no data under the flight at (" << whole.nodata_at.x << ", " << whole.nodata_at.y << ")";
      throw std::invalid_argument(s.str());
    }
    if (!whole.sampled) return;
    if (!all.sampled || whole.min_m < all.min_m) {
      lowest_vehicle = k;
      lowest_on_return = a.ret.sampled && (!a.mission.sampled || a.ret.min_m < a.mission.min_m);
      rtl_alt = a.rtl_altitude_m;
      ret_min = a.ret.min_m;
    }
    all.add(whole);
  };
  const TerrainGrid& grid = *r.region->terrain;
  for (std::size_t k = 0; k < flights.size(); ++k) {
    add(k, flight_agl(flights[k].flight, profiles[k], grid));
    // A plane's sorties are cut from its flown path (not over terrain yet).
    if (k < figures.size() && !figures[k].fits && !cruises_as_plane(profiles[k]) && !flights[k].flight.empty()) {
      const double ref = grid.height(flights[k].flight.takeoff);
      for (const Sortie& s : figures[k].split.sorties) add(k, sortie_agl(s, profiles[k], grid, ref));
    }
  }
  if (!all.sampled) return;
  row.set_real(Column::min_agl_m, all.min_m);
  row.set_real(Column::max_agl_m, all.max_m);
  const double clearance = profiles[lowest_vehicle].min_clearance_m;
  if (all.min_m >= clearance) return;
  std::ostringstream s;
  s.precision(4);
  if (flights.size() > 1) s << "vehicle " << lowest_vehicle + 1 << ": ";
  s << "the flight passes " << all.min_m << " m above the ground (min_clearance_m " << clearance << ") at ("
    << all.lowest.x << ", " << all.lowest.y << ")";
  if (lowest_on_return)
    s << " on the return at " << rtl_alt << " m above home: rtl_altitude_m does not clear the terrain on the way home "
      << "(it would need " << rtl_alt + clearance - ret_min << " m)";
  else
    s << (r.altitude_ref == AltitudeRef::terrain ? " on the mission (terrain following)"
                                                 : " on the mission: the terrain rises into the flight");
  row.set_text(Column::status, "terrain");
  row.set_text(Column::error, s.str());
}

namespace {

// The distance a path has flown by time t (the inverse of
// time_at_distance, by bisection: both grow together).
double distance_at_time(const TimedPath& p, double t) {
  if (p.t.empty() || t >= p.end_time()) return p.length();
  double lo = 0.0, hi = p.length();
  for (int i = 0; i < 60 && hi - lo > 1e-6; ++i) {
    const double mid = 0.5 * (lo + hi);
    (p.time_at_distance(mid) <= t ? lo : hi) = mid;
  }
  return lo;
}

// When the paths together have flown `d` metres (the last end if never).
double fleet_time_at_distance(const std::vector<const TimedPath*>& paths, double d) {
  double end = 0.0;
  for (const TimedPath* p : paths) end = std::max(end, p->end_time());
  auto flown = [&](double t) {
    double sum = 0.0;
    for (const TimedPath* p : paths) sum += distance_at_time(*p, t);
    return sum;
  };
  if (flown(end) <= d) return end;
  double lo = 0.0, hi = end;
  for (int i = 0; i < 60 && hi - lo > 1e-6; ++i) {
    const double mid = 0.5 * (lo + hi);
    (flown(mid) < d ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

// POS, its times and the detections on the mission clock: a vehicle
// searches what its single flight searches (the leg from its base and the
// pattern), each piece timed as the sortie that flies it, the returns,
// swaps and transits back between them (core/search/sortie_timeline.hpp).
// One sortie: the single flight as timed. A fleet merges every vehicle's.
void CoverageSpec::fill_search_figures(const Trial& t, const CoverageRecipe& r,
                                       const std::vector<VehicleFlight>& flights, const FleetFigures& figures,
                                       const RunFlags& flags, ResultRow& row) const {
  const RegionTarget& target = *r.target;
  std::vector<TimedPath> timed;
  const std::vector<VehicleProfile> profiles = vehicle_profiles(t, r);
  const SortiePlan one;  // a vehicle that needs one battery: its single flight
  timed.reserve(flights.size());
  // The search reads the flight's path and legs, flown at this trial's
  // speed by each vehicle.
  for (std::size_t k = 0; k < flights.size(); ++k) {
    timed.push_back(time_sortie_search(flights[k].flight, figures[k].fits ? one : figures[k].split,
                                       conditions(profiles[k], r)));
    if (r.region->terrain) timed.back().ground_ref_m = r.region->terrain->height(flights[k].flight.takeoff);
  }
  std::vector<const TimedPath*> paths;
  for (const TimedPath& p : timed) paths.push_back(&p);
  DetectionModel model = target.spec->detection.model(r.sweep_width_m, r.above_home_m);
  // The sensor's size follows the true height above the ground (the
  // nominal is the height the sweep width was planned for), and the
  // terrain may hide a target from it.
  if (r.region->terrain && (occlusion_ || !r.region->terrain->flat())) {
    model.terrain = r.region->terrain.get();
    model.nominal_agl_m = r.above_home_m;
    model.occlusion = occlusion_;
  }
  // POS after a quarter, half and three quarters of the budget: the
  // moments the fleet has flown that share of its whole budget (summed over
  // its vehicles, all on one clock), or of the mission time.
  PosMarks marks;
  marks.by_distance = false;
  if (r.budget && r.budget->any()) {
    const double vehicles = r.budget->per_vehicle ? static_cast<double>(paths.size()) : 1.0;
    for (double share : {0.25, 0.5, 0.75}) {
      if (r.budget->path_length_m) marks.at.push_back(fleet_time_at_distance(paths, share * vehicles * *r.budget->path_length_m));
      else marks.at.push_back(share * *r.budget->flight_time_s);
    }
  }
  const std::size_t curve = flags.keep_curve ? 500 : 0;
  const SearchFigures f =
      target.spec->evaluate_area
          ? evaluate_search_area(*target.grid, paths, model, target.poa, curve, &target.searchable, marks)
          : evaluate_search(*target.grid, paths, model, target.poa, curve, &target.searchable, marks);
  row.set_real(Column::poa, target.poa);
  row.set_real(Column::pos, f.pos);
  row.set_real(Column::pos_outside, f.pos_outside);
  if (f.t_pos50_s) row.set_real(Column::t_pos50_s, *f.t_pos50_s);
  if (f.t_pos90_s) row.set_real(Column::t_pos90_s, *f.t_pos90_s);
  if (f.etd_s) row.set_real(Column::etd_s, *f.etd_s);
  if (f.pos_at.size() == 3) {
    row.set_real(Column::pos_at25, f.pos_at[0]);
    row.set_real(Column::pos_at50, f.pos_at[1]);
    row.set_real(Column::pos_at75, f.pos_at[2]);
  }
  if (const std::size_t n = target.spec->targets_per_trial; n > 0) {
    // Drawn from the whole prior; those outside the searchable area or in
    // cropped-away cells are never found, so found_pct / 100 estimates pos.
    Rng rng(t.seed);
    std::vector<Vec2> targets = sample_targets(target.spec->prior, r.region->area, n, rng);
    std::erase_if(targets, [&](Vec2 p) { return !target_findable(target.spec->prior, r.region->area, *target.grid, p); });
    const TargetFigures found = find_targets(targets, paths, model, rng);
    row.set_real(Column::found_pct, 100.0 * static_cast<double>(found.found) / static_cast<double>(n));
    if (found.found > 0) {
      double sum = 0.0;
      for (double v : found.times_s) sum += v;
      row.set_real(Column::mean_time_to_find_s, sum / static_cast<double>(found.found));
      const std::size_t k = found.found;
      row.set_real(Column::median_time_to_find_s,
                   k % 2 == 1 ? found.times_s[k / 2] : 0.5 * (found.times_s[k / 2 - 1] + found.times_s[k / 2]));
    }
  }
  if (flags.keep_curve) {
    row.curve.reserve(f.curve.size());
    for (const CurvePoint& c : f.curve) row.curve.push_back({c.time_s, c.distance_m, c.pos});
  }
}

std::vector<Column> CoverageSpec::metric_columns() const {
  std::vector<Column> c = {Column::waypoints,      Column::path_length_m, Column::turns,
                           Column::mission_time_s, Column::rtl_time_s,    Column::flight_time_s,
                           Column::coverage_ratio, Column::area_m2,       Column::covered_area_m2,
                           Column::overlap_ratio,  Column::sweep_angle_deg, Column::vehicles,
                           Column::makespan_s,     Column::sum_flight_time_s, Column::energy_wh,
                           Column::mean_power_w,   Column::sorties,           Column::total_time_s,
                           Column::transit_m};
  if (target_) {
    c.insert(c.end(), {Column::poa, Column::pos, Column::t_pos50_s, Column::t_pos90_s, Column::etd_s,
                        Column::pos_outside});
    if (budget_) c.insert(c.end(), {Column::pos_at25, Column::pos_at50, Column::pos_at75});
    if (target_->targets_per_trial > 0)
      c.insert(c.end(), {Column::found_pct, Column::mean_time_to_find_s, Column::median_time_to_find_s});
  }
  for (const auto& region : regions_)
    if (region->terrain) {
      c.insert(c.end(), {Column::min_agl_m, Column::max_agl_m});
      break;
    }
  return c;
}

SummaryStyle CoverageSpec::summary() const {
  SummaryStyle s{{Column::experiment, Column::algorithm, Column::region},
                 {{Column::waypoints, 1},
                  {Column::turns, 1},
                  {Column::path_length_m, 1},
                  {Column::mission_time_s, 1},
                  {Column::rtl_time_s, 1},
                  {Column::flight_time_s, 1},
                  {Column::coverage_ratio, 4}},
                 SummaryStyle::Aggregate::mean};
  if (fleet_) {
    // Grouped by the trial's params ("vehicles=N;partition=..."): the
    // summary groups by text cells.
    s.group_by.push_back(Column::params);
    s.metrics.push_back({Column::makespan_s, 1});
  }
  if (target_) {
    s.metrics.push_back({Column::pos, 4});
    s.metrics.push_back({Column::t_pos50_s, 1});
    if (target_->targets_per_trial > 0) s.metrics.push_back({Column::found_pct, 1});
  }
  return s;
}

}  // namespace sarbench
