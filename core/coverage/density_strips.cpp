// Prior-aware pattern: boustrophedon strips over the most probable part of
// the area. The area is cut into tiles one sweep width square along
// parallel tracks; the tiles of highest prior mass are selected, the
// selection's connected cells (runs of tiles on adjacent tracks that
// overlap) are each flown boustrophedon, one after another (next: the most
// mass per metre of transit and flying). The size of the selection is the
// largest whose flight fits the budget (more when a longer plan cut to the
// budget holds more mass); every direction tried, the best kept. In wind
// the transits and legs cost their ground time (leg_clock.hpp), so each
// cell is flown from the corner whose legs are cheap in the wind.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <queue>

#include "core/coverage/leg_clock.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/route.hpp"
#include "core/coverage/prior_planning.hpp"
#include "core/flight/timed_path.hpp"

namespace sarbench {

namespace {

struct Frame {  // u along the tracks, v across
  double c, s;
  Vec2 to(Vec2 p) const { return {c * p.x + s * p.y, -s * p.x + c * p.y}; }
  Vec2 from(Vec2 q) const { return {c * q.x - s * q.y, s * q.x + c * q.y}; }
};

struct Tiles {
  Frame f;
  double w = 0.0, len = 0.0, u0 = 0.0, v0 = 0.0;  // track spacing, tile length along the track
  std::size_t tracks = 0, per_track = 0;
  std::vector<double> value;  // tracks x per_track
  std::vector<char> valid;    // tile centre in the searchable area
  Vec2 centre(std::size_t k, std::size_t j) const {
    return f.from({u0 + (static_cast<double>(j) + 0.5) * len, v0 + (static_cast<double>(k) + 0.5) * w});
  }
};

Tiles make_tiles(const CoverageRequest& req, const ProbabilityGrid& grid, double angle_deg, int split, double phase) {
  Tiles t;
  const double a = angle_deg * std::numbers::pi / 180.0;
  t.f = {std::cos(a), std::sin(a)};
  t.w = req.sweep_width;
  t.len = t.w / split;
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (std::size_t k = 0; k < req.area.part_count(); ++k)
    for (const Vec2& p : req.area.part(k).outer()) {
      const Vec2 q = t.f.to(p);
      umin = std::min(umin, q.x), umax = std::max(umax, q.x), vmin = std::min(vmin, q.y), vmax = std::max(vmax, q.y);
    }
  t.u0 = umin;
  t.v0 = vmin - phase * t.w;  // the tracks shifted across by a fraction of the spacing
  t.per_track = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((umax - umin) / t.len - 1e-9)));
  t.tracks = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((vmax - t.v0) / t.w - 1e-9)));
  t.value.assign(t.tracks * t.per_track, 0.0);
  t.valid.assign(t.tracks * t.per_track, 0);
  for (std::size_t k = 0; k < t.tracks; ++k)
    for (std::size_t j = 0; j < t.per_track; ++j)
      t.valid[k * t.per_track + j] = parts_contain(req.area.searchable, t.centre(k, j), 0.0) ? 1 : 0;
  // Prior mass into tiles, over the cells near the region.
  const Box2 b = req.area.bounds();
  const double pad = t.w;
  const auto clamp_index = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n)));
  };
  const std::size_t r0 = clamp_index(std::floor((b.min.y - pad - grid.origin.y) / grid.cell_m), grid.rows);
  const std::size_t r1 = clamp_index(std::ceil((b.max.y + pad - grid.origin.y) / grid.cell_m), grid.rows);
  const std::size_t c0 = clamp_index(std::floor((b.min.x - pad - grid.origin.x) / grid.cell_m), grid.cols);
  const std::size_t c1 = clamp_index(std::ceil((b.max.x + pad - grid.origin.x) / grid.cell_m), grid.cols);
  for (std::size_t r = r0; r < r1; ++r)
    for (std::size_t c = c0; c < c1; ++c) {
      const double m = grid.at(r, c);
      if (!(m > 0.0)) continue;
      const Vec2 q = t.f.to(grid.centre(r, c));
      const double jf = std::floor((q.x - t.u0) / t.len), kf = std::floor((q.y - t.v0) / t.w);
      if (jf < 0 || kf < 0 || jf >= static_cast<double>(t.per_track) || kf >= static_cast<double>(t.tracks)) continue;
      t.value[static_cast<std::size_t>(kf) * t.per_track + static_cast<std::size_t>(jf)] += m;
    }
  return t;
}

struct Run {
  std::size_t track, j0, j1;  // tiles j0..j1 inclusive
  double value;
};

struct Plan {
  Waypoints waypoints;
  double score = -1.0;  // tile mass flown within the budget
  double length = 0.0;  // before the cut
};

// The cost of flying from a to b: its length, or on the wind's clock.
double leg_cost(const LegClock* clock, Vec2 a, Vec2 b) { return clock ? clock->cost(a, b) : norm(b - a); }

// The route over the selected tiles; `score` counts each run's tile mass
// pro rata of the part flown within the budget; lengths are costs on
// `clock` when there is one.
Plan route_selection(const Tiles& t, const std::vector<char>& selected, std::size_t bridge, Vec2 start, double alt,
                     double budget, const LegClock* clock) {
  std::vector<Run> runs;
  for (std::size_t k = 0; k < t.tracks; ++k) {
    std::size_t j = 0;
    while (j < t.per_track) {
      if (!selected[k * t.per_track + j]) {
        ++j;
        continue;
      }
      Run r{k, j, j, 0.0};
      std::size_t last = j;
      // Extend over gaps of at most `bridge` unselected tiles.
      for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t i = last + 1; i < t.per_track && i <= last + bridge + 1; ++i)
          if (selected[k * t.per_track + i]) {
            last = i;
            grew = true;
            break;
          }
      }
      r.j1 = last;
      for (std::size_t i = r.j0; i <= r.j1; ++i) r.value += t.value[k * t.per_track + i];
      runs.push_back(r);
      j = last + 1;
    }
  }
  std::vector<std::size_t> parent(runs.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  // Boustrophedon cells: a run joins the run on the next track it overlaps
  // only when each is the other's only overlap there (a split or a merge
  // of runs starts new cells), so every cell has one run per track.
  const auto overlap = [&](const Run& a, const Run& b) {
    return b.track == a.track + 1 && b.j0 <= a.j1 && a.j0 <= b.j1;
  };
  std::vector<std::size_t> down(runs.size(), 0), up(runs.size(), 0);
  for (std::size_t a = 0; a < runs.size(); ++a)
    for (std::size_t b = a + 1; b < runs.size() && runs[b].track <= runs[a].track + 1; ++b)
      if (overlap(runs[a], runs[b])) ++down[a], ++up[b];
  for (std::size_t a = 0; a < runs.size(); ++a)
    for (std::size_t b = a + 1; b < runs.size() && runs[b].track <= runs[a].track + 1; ++b)
      if (overlap(runs[a], runs[b]) && down[a] == 1 && up[b] == 1) parent[find(a)] = find(b);
  std::vector<std::vector<std::size_t>> cells;
  {
    std::vector<std::size_t> id(runs.size(), std::numeric_limits<std::size_t>::max());
    for (std::size_t a = 0; a < runs.size(); ++a) {
      const std::size_t r = find(a);
      if (id[r] == std::numeric_limits<std::size_t>::max()) id[r] = cells.size(), cells.emplace_back();
      cells[id[r]].push_back(a);  // in track order
    }
  }
  const auto leg_ends = [&](const Run& r, bool forward) {
    const double v = t.v0 + (static_cast<double>(r.track) + 0.5) * t.w;
    // From half a sweep inside the first tile's start to as much inside the
    // last's end (the disc then reaches the tiles' ends), at least the
    // tiles' centres.
    const double inset = std::min(0.5 * t.w, 0.5 * t.len * static_cast<double>(r.j1 - r.j0 + 1));
    const double ua = t.u0 + static_cast<double>(r.j0) * t.len + inset;
    const double ub = std::max(ua, t.u0 + static_cast<double>(r.j1 + 1) * t.len - inset);
    const Vec2 a = t.f.from({ua, v});
    const Vec2 b = t.f.from({ub, v});
    return forward ? std::pair{a, b} : std::pair{b, a};
  };
  // One cell flown boustrophedon from one of its four corners.
  struct CellRoute {
    std::vector<Vec2> points;
    std::vector<double> run_value;  // mass of the leg ending at points[2 i + 1]
    double length = 0.0, value = 0.0;
  };
  const auto fly_cell = [&](const std::vector<std::size_t>& cell, bool from_top, bool forward) {
    CellRoute c;
    bool fw = forward;
    for (std::size_t n = 0; n < cell.size(); ++n) {
      const Run& r = runs[cell[from_top ? cell.size() - 1 - n : n]];
      const auto [a, b] = leg_ends(r, fw);
      if (!c.points.empty()) c.length += leg_cost(clock, c.points.back(), a);
      c.points.push_back(a);
      c.points.push_back(b);
      c.length += leg_cost(clock, a, b);
      c.run_value.push_back(r.value);
      c.value += r.value;
      fw = !fw;
    }
    return c;
  };
  Plan plan;
  plan.score = 0.0;
  // Each cell's four routes (from each corner), made once.
  std::vector<std::array<CellRoute, 4>> routes(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (int corner = 0; corner < 4; ++corner) routes[i][corner] = fly_cell(cells[i], corner & 1, corner & 2);
  std::vector<char> done(cells.size(), 0);
  Vec2 at = start;
  double used = 0.0;
  for (std::size_t left = cells.size(); left > 0; --left) {
    if (budget > 0.0 && used >= budget) break;  // the rest would be cut anyway
    double best_rate = -1.0;
    std::size_t best = 0;
    int best_corner = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (done[i]) continue;
      for (int corner = 0; corner < 4; ++corner) {
        const CellRoute& c = routes[i][corner];
        const double cost = leg_cost(clock, at, c.points.front()) + c.length;
        const double rate = c.value / std::max(cost, 1e-9);
        if (rate > best_rate) best_rate = rate, best = i, best_corner = corner;
      }
    }
    done[best] = 1;
    const CellRoute& best_route = routes[best][best_corner];
    // Score: the legs' mass, pro rata of the part flown within the budget.
    Vec2 p = at;
    for (std::size_t n = 0; n < best_route.points.size(); n += 2) {
      const double transit = leg_cost(clock, p, best_route.points[n]);
      const double leg = leg_cost(clock, best_route.points[n], best_route.points[n + 1]);
      if (budget <= 0.0 || used + transit + leg <= budget) plan.score += best_route.run_value[n / 2];
      else if (used + transit < budget && leg > 0.0)
        plan.score += best_route.run_value[n / 2] * (budget - used - transit) / leg;
      used += transit + leg;
      p = best_route.points[n + 1];
      append_waypoint(plan.waypoints, {best_route.points[n].x, best_route.points[n].y, alt});
      append_waypoint(plan.waypoints, {p.x, p.y, alt});
    }
    at = p;
  }
  plan.length = used;
  return plan;
}

// Valid tiles in the order a region grown from the tile nearest to `start`
// takes them: next the most probable tile sharing a side with the selection.
// Each tile's mass averaged over its 3 x 3 neighbourhood of tiles.
std::vector<double> smoothed(const Tiles& t) {
  std::vector<double> out(t.value.size(), 0.0);
  for (std::size_t k = 0; k < t.tracks; ++k)
    for (std::size_t j = 0; j < t.per_track; ++j) {
      double sum = 0.0;
      int n = 0;
      for (std::size_t kk = k > 0 ? k - 1 : 0; kk <= std::min(t.tracks - 1, k + 1); ++kk)
        for (std::size_t jj = j > 0 ? j - 1 : 0; jj <= std::min(t.per_track - 1, j + 1); ++jj)
          sum += t.value[kk * t.per_track + jj], ++n;
      out[k * t.per_track + j] = t.value[k * t.per_track + j] > 0.0 ? sum / n : 0.0;
    }
  return out;
}

std::vector<std::size_t> growth_order(const Tiles& t, const std::vector<double>& key, Vec2 start) {
  std::vector<std::size_t> out;
  std::size_t seed = t.value.size();
  double nearest = 1e300;
  for (std::size_t i = 0; i < t.value.size(); ++i)
    if (t.valid[i]) {
      const double d = norm(t.centre(i / t.per_track, i % t.per_track) - start);
      if (d < nearest) nearest = d, seed = i;
    }
  if (seed == t.value.size()) return out;
  std::vector<char> queued(t.value.size(), 0);
  // (value, -index): the most probable first, then the lower index.
  std::priority_queue<std::pair<double, long long>> frontier;
  frontier.push({key[seed], -static_cast<long long>(seed)});
  queued[seed] = 1;
  while (!frontier.empty()) {
    const std::size_t i = static_cast<std::size_t>(-frontier.top().second);
    frontier.pop();
    out.push_back(i);
    const std::size_t k = i / t.per_track, j = i % t.per_track;
    const std::size_t next[4] = {k > 0 ? i - t.per_track : i, k + 1 < t.tracks ? i + t.per_track : i,
                                 j > 0 ? i - 1 : i, j + 1 < t.per_track ? i + 1 : i};
    for (std::size_t n : next)
      if (!queued[n] && t.valid[n]) {
        queued[n] = 1;
        frontier.push({key[n], -static_cast<long long>(n)});
      }
  }
  return out;
}

class DensityStrips final : public CoveragePattern {
 public:
  DensityStrips(int directions, int bridge, int split, int phases)
      : directions_(directions), bridge_(static_cast<std::size_t>(bridge)), split_(split), phases_(phases) {}

  Waypoints plan(const CoverageRequest& req) const override {
    return plan_within_flight_time(req, [this](const CoverageRequest& r) { return plan_once(r); });
  }

 private:
  Waypoints plan_once(const CoverageRequest& req) const {
    const ProbabilityGrid& grid = require_prior(req, "density_strips");
    const std::optional<LegClock> clock = planning_clock(req);
    const Vec2 start = planning_start(req);
    std::vector<double> angles;
    if (req.direction_deg) angles.push_back(*req.direction_deg);
    else
      for (int i = 0; i < directions_; ++i) angles.push_back(180.0 * i / directions_);
    // The few best plans by tile mass; the one kept is the best by the
    // prior mass its finished flight detects (transits and turns included).
    std::vector<Plan> kept;
    const auto keep = [&](Plan p) {
      kept.push_back(std::move(p));
      std::stable_sort(kept.begin(), kept.end(), [](const Plan& a, const Plan& b) { return a.score > b.score; });
      if (kept.size() > 4) kept.pop_back();
    };
    std::vector<std::pair<double, double>> frames;
    for (double angle : angles)
      for (int ph = 0; ph < phases_; ++ph) frames.push_back({angle, static_cast<double>(ph) / phases_});
    for (const auto& [angle, phase] : frames) {
      const Tiles t = make_tiles(req, grid, angle, split_, phase);
      // Selection orders: tiles by mass; by mass smoothed over their 3 x 3
      // neighbourhood (compact blobs); grown from the start's tile by either.
      const std::vector<double> smooth = smoothed(t);
      std::vector<std::vector<std::size_t>> orders;
      for (const std::vector<double>* key : {&t.value, &smooth}) {
        std::vector<std::size_t> order;
        for (std::size_t i = 0; i < t.value.size(); ++i)
          if (t.valid[i] && (*key)[i] > 0.0) order.push_back(i);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return (*key)[x] > (*key)[y]; });
        orders.push_back(std::move(order));
        orders.push_back(growth_order(t, *key, start));
      }
      for (const std::vector<std::size_t>& order : orders) {
        if (order.empty()) continue;
        const auto plan_top = [&](std::size_t m) {
          std::vector<char> sel(t.value.size(), 0);
          for (std::size_t i = 0; i < m; ++i) sel[order[i]] = 1;
          return route_selection(t, sel, bridge_, start, req.altitude, req.budget_m, clock ? &*clock : nullptr);
        };
        std::size_t fit = order.size();
        if (req.budget_m > 0.0) {
          // The largest selection whose route fits (route length grows with it).
          std::size_t lo = 1, hi = order.size();
          if (plan_top(1).length > req.budget_m) hi = 1;
          while (lo < hi) {
            const std::size_t mid = (lo + hi + 1) / 2;
            if (plan_top(mid).length <= req.budget_m) lo = mid;
            else hi = mid - 1;
          }
          fit = lo;
        }
        // A longer plan cut at the budget may hold more: a few larger sizes.
        for (double k : {1.0, 1.04, 1.08, 1.15, 1.25}) {
          const std::size_t m = std::min(order.size(), static_cast<std::size_t>(std::ceil(k * static_cast<double>(fit))));
          Plan p = plan_top(m);
          keep(std::move(p));
          if (m == order.size()) break;
        }
      }
    }
    Waypoints best;
    double best_pos = -1.0;
    for (Plan& p : kept) {
      if (p.waypoints.empty()) continue;
      Waypoints w = finish_plan(req, std::move(p.waypoints));
      const double pos = planning_score(grid, start, w, req.sweep_width);
      if (pos > best_pos) best_pos = pos, best = std::move(w);
    }
    if (best.empty()) throw std::invalid_argument("density_strips: the prior puts no mass in the area");
    return best;
  }

  int directions_;
  std::size_t bridge_;
  int split_, phases_;
};

}  // namespace

PatternEntry density_strips_entry() {
  PatternEntry e{"density_strips",
                 "prior-aware: boustrophedon strips over the most probable tiles (one sweep width square), cell by "
                 "cell, as many as the budget allows; the best of several directions",
                 {{"directions", 8.0, 1.0, 180.0, "track directions tried, evenly over 180 degrees (a given sweep_angle_deg: that one)", true},
                  {"bridge_tiles", 4.0, 0.0, 100.0, "gaps of at most this many unselected tiles along a track are flown over", true},
                  {"tile_split", 1.0, 1.0, 10.0, "tiles per sweep width along the track (finer selections)", true},
                  {"phases", 1.0, 1.0, 8.0, "track offsets tried per direction (fractions of the spacing)", true}},
                 false,
                 [](const ParamValues& v) -> std::unique_ptr<CoveragePattern> {
                   return std::make_unique<DensityStrips>(
                       static_cast<int>(v.at("directions")), static_cast<int>(v.at("bridge_tiles")),
                       static_cast<int>(v.at("tile_split")), static_cast<int>(v.at("phases")));
                 },
                 /*directional=*/true};
  e.needs_prior = true;
  return e;
}

// Registered beside its code (core/coverage/pattern_registry.hpp).
static const BuiltInPattern kDensityStrips{70, density_strips_entry};

}  // namespace sarbench
