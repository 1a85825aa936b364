#include "core/search/detection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/search/event_figures.hpp"
#include "core/search/segment_sensing.hpp"
#include "core/terrain/sensor_scale.hpp"

namespace sarbench {

double DetectionModel::reach_m() const {
  switch (kind) {
    case Kind::footprint: return 0.5 * width_m * std::numbers::sqrt2;  // the square's corners
    case Kind::disc: return radius_m;
    case Kind::inverse_cube: return 5.0 * width_m;
  }
  return 0.0;
}

double DetectionModel::pass_gap_m() const {
  return kind == Kind::disc ? 2.0 * radius_m : width_m;
}

namespace {

// Calls f(row, col_lo, col_hi) for the rows of a grid (origin o, cell size
// `cell`, rows x cols) whose cells' centres may lie within `reach` of the
// segment: per row, the segment's part within reach in y, widened by reach.
template <class F>
void for_each_candidate_row(const Segment2& s, double reach, Vec2 o, double cell, std::size_t rows, std::size_t cols,
                            F&& f) {
  reach += 1e-6;  // rounding never drops a cell exactly at the reach
  const double ymin = std::min(s.a.y, s.b.y) - reach, ymax = std::max(s.a.y, s.b.y) + reach;
  const double r_lo = std::ceil((ymin - o.y) / cell - 0.5), r_hi = std::floor((ymax - o.y) / cell - 0.5);
  if (r_hi < 0.0 || r_lo > static_cast<double>(rows) - 1.0) return;
  const std::size_t r0 = static_cast<std::size_t>(std::max(0.0, r_lo));
  const std::size_t r1 = static_cast<std::size_t>(std::min(static_cast<double>(rows) - 1.0, r_hi));
  const double dy = s.b.y - s.a.y;
  for (std::size_t r = r0; r <= r1; ++r) {
    const double yc = o.y + (static_cast<double>(r) + 0.5) * cell;
    double t0 = 0.0, t1 = 1.0;
    if (std::fabs(dy) > 1e-12) {
      double ta = (yc - reach - s.a.y) / dy, tb = (yc + reach - s.a.y) / dy;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(0.0, ta);
      t1 = std::min(1.0, tb);
      if (t0 > t1) continue;
    } else if (std::fabs(yc - s.a.y) > reach) {
      continue;
    }
    const double xa = s.a.x + t0 * (s.b.x - s.a.x), xb = s.a.x + t1 * (s.b.x - s.a.x);
    const double xmin = std::min(xa, xb) - reach, xmax = std::max(xa, xb) + reach;
    const double c_lo = std::ceil((xmin - o.x) / cell - 0.5), c_hi = std::floor((xmax - o.x) / cell - 0.5);
    if (c_hi < 0.0 || c_lo > static_cast<double>(cols) - 1.0) continue;
    f(r, static_cast<std::size_t>(std::max(0.0, c_lo)),
      static_cast<std::size_t>(std::min(static_cast<double>(cols) - 1.0, c_hi)));
  }
}

// How far from segment i a target can be detected: the nominal reach, the
// sensor's size scaled by the segment's largest scale (inverse cube: the
// rate is, so the reach by its square root).
double segment_reach(const DetectionModel& m, const SensorScale* sc, std::size_t i) {
  if (!sc) return m.reach_m();
  const double k = max_scale(sc, i);
  return m.reach_m() * (m.kind == DetectionModel::Kind::inverse_cube ? std::sqrt(k) : k);
}

// Occlusion over a flat model hides nothing.
bool occludes(const DetectionModel& m) { return m.occlusion && m.terrain && !m.terrain->flat(); }

// Per-cell (or per-target) state of one evaluation, reused by the thread:
// a generation stamp marks which entries belong to the current evaluation.
struct State {
  std::vector<std::uint32_t> stamp;
  std::vector<double> last_exit;  // path distance where the current pass ended
  std::vector<double> exposure;   // inverse cube
  std::vector<std::uint32_t> passes;
  std::vector<char> seen;  // with occlusion: the current pass has been in sight
  std::uint32_t generation = 0;
  void begin(std::size_t n) {
    if (stamp.size() < n) {
      stamp.resize(n, 0);
      last_exit.resize(n);
      exposure.resize(n);
      passes.resize(n);
      seen.resize(n);
    }
    if (++generation == 0) {
      std::fill(stamp.begin(), stamp.end(), 0);
      generation = 1;
    }
  }
  void touch(std::size_t i) {
    if (stamp[i] != generation) {
      stamp[i] = generation;
      last_exit[i] = -std::numeric_limits<double>::infinity();
      exposure[i] = 0.0;
      passes[i] = 0;
      seen[i] = 0;
    }
  }
};

State& scratch_state() {
  thread_local State s;
  return s;
}

// A pass over a cell (footprint, disc) or an exposure to it (inverse
// cube), found along one path; its share of POS follows once the passes of
// all paths are in time order.
struct Event {
  double t, s, value;  // value: the exposure added (inverse cube), else unused, then the POS added
  std::size_t cell;
};

}  // namespace

SearchFigures evaluate_search(const ProbabilityGrid& grid, const TimedPath& path, const DetectionModel& model,
                              double poa, std::size_t curve_points, const std::vector<char>* counted, const PosMarks& marks) {
  return evaluate_search(grid, std::vector<const TimedPath*>{&path}, model, poa, curve_points, counted, marks);
}

SearchFigures evaluate_search(const ProbabilityGrid& grid, const std::vector<const TimedPath*>& paths,
                              const DetectionModel& model, double poa, std::size_t curve_points,
                              const std::vector<char>* counted, const PosMarks& marks) {
  SearchFigures out;
  State& st = scratch_state();
  thread_local std::vector<Event> events;
  events.clear();
  const bool cube = model.kind == DetectionModel::Kind::inverse_cube;
  const double miss = 1.0 - model.pd;
  const double gap = model.pass_gap_m();
  const std::vector<SensorScale> scales = path_scales(paths, model);
  const bool occlude = occludes(model);
  // Passes and exposures, path by path (a pass never continues from one
  // vehicle's path onto another's).
  for (std::size_t pi = 0; pi < paths.size(); ++pi) {
    const TimedPath& path = *paths[pi];
    const SensorScale* sc = scales.empty() || scales[pi].segments() == 0 ? nullptr : &scales[pi];
    st.begin(grid.mass.size());
    for (std::size_t i = 0; i < path.segments(); ++i) {
      const Segment2 s = segment(path, i);
      const double seg_reach = segment_reach(model, sc, i);
      for_each_candidate_row(s, seg_reach, grid.origin, grid.cell_m, grid.rows, grid.cols,
                             [&](std::size_t r, std::size_t c0, std::size_t c1) {
        const std::size_t base = r * grid.cols;
        for (std::size_t c = c0; c <= c1; ++c) {
          const double m = grid.mass[base + c];
          if (!(m > 0.0)) continue;
          const Vec2 p = grid.centre(r, c);
          const std::size_t k = base + c;
          if (cube) {
            if (!within_reach(s, p, seg_reach)) continue;
            double add;
            if (occlude) {
              add = occluded_exposure(path, i, s, p, model, sc, *model.terrain);
            } else if (sc) {
              add = scaled_exposure_upto(s, p, model, *sc, i, s.length);
            } else {
              const Exposure e = exposure_of(s, p, model);
              add = e.upto(s.length);
            }
            if (!(add > 0.0)) continue;
            const double along = std::clamp(dot(p - s.a, s.d), 0.0, s.length);
            events.push_back({path.time_at(i, along), path.s[i] + along, add, k});
            continue;
          }
          double lo, hi;
          if (!(sc ? scaled_interval(s, p, model, *sc, i, lo, hi) : inside_interval(s, p, model, lo, hi))) continue;
          st.touch(k);
          const double g_lo = path.s[i] + lo, g_hi = path.s[i] + hi;
          if (occlude) {
            // Passes are the sensor's, in sight or not; one detects (once)
            // from its first position in sight.
            const bool same = g_lo <= st.last_exit[k] + gap;
            st.last_exit[k] = same ? std::max(st.last_exit[k], g_hi) : g_hi;
            if (!same) st.seen[k] = 0;
            if (st.seen[k] || !visible_stretch(path, i, s, p, *model.terrain, lo, hi)) continue;
            st.seen[k] = 1;
            if (st.passes[k]++ > 0 && miss <= 0.0) continue;
            events.push_back({path.time_at(i, lo), path.s[i] + lo, 0.0, k});
            continue;
          }
          if (g_lo <= st.last_exit[k] + gap) {  // the same pass (across a waypoint, a corner)
            st.last_exit[k] = std::max(st.last_exit[k], g_hi);
            continue;
          }
          st.last_exit[k] = g_hi;
          // A certain detection: this path's later passes add nothing.
          if (st.passes[k]++ > 0 && miss <= 0.0) continue;
          events.push_back({path.time_at(i, lo), g_lo, 0.0, k});
        }
      });
    }
  }
  // On the common clock (every vehicle takes off at time 0), each cell's
  // n-th pass in time detects with pd (1 - pd)^n; exposures add up.
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.t < b.t; });
  st.begin(grid.mass.size());
  std::size_t kept = 0;
  for (const Event& ev : events) {
    const double m = grid.mass[ev.cell];
    st.touch(ev.cell);
    double dpos;
    if (cube) {
      const double before = st.exposure[ev.cell];
      st.exposure[ev.cell] += ev.value;
      dpos = m * (std::exp(-before) - std::exp(-st.exposure[ev.cell]));
    } else {
      const std::uint32_t n = st.passes[ev.cell]++;
      dpos = m * model.pd * (n == 0 ? 1.0 : std::pow(miss, static_cast<double>(n)));
    }
    if (!(dpos > 0.0)) continue;
    // Detections outside the searchable area are reported apart, never in pos.
    if (counted && !(*counted)[ev.cell]) out.pos_outside += dpos;
    else events[kept++] = {ev.t, ev.s, dpos, ev.cell};
  }
  events.resize(kept);
  const bool moves = std::any_of(paths.begin(), paths.end(), [](const TimedPath* p) { return p->segments() > 0; });
  fill_event_figures(out, events, paths, poa, curve_points, moves, marks);
  if (events.capacity() > (1u << 20)) std::vector<Event>().swap(events);
  return out;
}

TargetFigures find_targets(const std::vector<Vec2>& targets, const TimedPath& path, const DetectionModel& model,
                           Rng& rng) {
  return find_targets(targets, std::vector<const TimedPath*>{&path}, model, rng);
}

TargetFigures find_targets(const std::vector<Vec2>& targets, const std::vector<const TimedPath*>& paths,
                           const DetectionModel& model, Rng& rng) {
  TargetFigures out;
  out.targets = targets.size();
  const std::size_t n = targets.size();
  if (n == 0) return out;
  const bool cube = model.kind == DetectionModel::Kind::inverse_cube;
  // Per target, drawn up front in target order: the pass that detects it
  // (geometric in pd) or the exposure it takes (inverse cube).
  std::vector<double> need(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = rng.uniform();
    if (cube) need[i] = -std::log1p(-u);
    else need[i] = model.pd >= 1.0 ? 1.0 : std::max(1.0, std::ceil(std::log1p(-u) / std::log1p(-model.pd)));
  }
  // Targets in buckets over their bounding box.
  Box2 b{targets[0], targets[0]};
  for (const Vec2& p : targets) {
    b.min.x = std::min(b.min.x, p.x), b.min.y = std::min(b.min.y, p.y);
    b.max.x = std::max(b.max.x, p.x), b.max.y = std::max(b.max.y, p.y);
  }
  const std::vector<SensorScale> scales = path_scales(paths, model);
  const bool occlude = occludes(model);
  double reach = model.reach_m();
  {
    double k = 1.0;
    for (const SensorScale& sc : scales)
      for (double v : sc.k) k = std::max(k, v);
    reach *= k;
  }
  const double extent = std::max({b.width(), b.height(), 1e-6});
  const double bucket = std::max(reach, extent / 512.0);
  const std::size_t cols = static_cast<std::size_t>(b.width() / bucket) + 1;
  const std::size_t rows = static_cast<std::size_t>(b.height() / bucket) + 1;
  std::vector<std::uint32_t> start(rows * cols + 1, 0), order(n);
  auto bucket_of = [&](Vec2 p) {
    const std::size_t c = std::min(cols - 1, static_cast<std::size_t>((p.x - b.min.x) / bucket));
    const std::size_t r = std::min(rows - 1, static_cast<std::size_t>((p.y - b.min.y) / bucket));
    return r * cols + c;
  };
  for (const Vec2& p : targets) ++start[bucket_of(p) + 1];
  for (std::size_t i = 0; i < rows * cols; ++i) start[i + 1] += start[i];
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[bucket_of(targets[i])]++] = static_cast<std::uint32_t>(i);
  }
  std::vector<double> last_exit(n, -std::numeric_limits<double>::infinity()), got(n, 0.0), when(n, -1.0);
  std::vector<char> seen(n, 0);
  // A bucket's centre within reach + half its diagonal may hold a target in reach.
  const double bucket_reach = reach + bucket * std::numbers::sqrt2 * 0.5;
  const double gap = model.pass_gap_m();
  // Several paths (a fleet): each target's passes or exposures are
  // collected from every path, then taken in time order on the common clock.
  const bool merge = paths.size() > 1;
  struct Hit {
    double t, add;
    std::uint32_t target;
  };
  std::vector<Hit> hits;
  for (std::size_t pi = 0; pi < paths.size(); ++pi) {
    const TimedPath& path = *paths[pi];
    const SensorScale* sc = scales.empty() || scales[pi].segments() == 0 ? nullptr : &scales[pi];
    if (merge) {
      std::fill(last_exit.begin(), last_exit.end(), -std::numeric_limits<double>::infinity());
      std::fill(seen.begin(), seen.end(), 0);
    }
    for (std::size_t i = 0; i < path.segments(); ++i) {
      const Segment2 s = segment(path, i);
      const double seg_reach = segment_reach(model, sc, i);
      for_each_candidate_row(s, bucket_reach, b.min, bucket, rows, cols, [&](std::size_t r, std::size_t c0, std::size_t c1) {
        for (std::size_t c = c0; c <= c1; ++c) {
          const std::size_t k = r * cols + c;
          for (std::uint32_t j = start[k]; j < start[k + 1]; ++j) {
            const std::uint32_t t = order[j];
            if (when[t] >= 0.0) continue;
            const Vec2 p = targets[t];
            if (cube) {
              if (!within_reach(s, p, seg_reach)) continue;
              const Exposure e = exposure_of(s, p, model);
              const double add = occlude ? occluded_exposure(path, i, s, p, model, sc, *model.terrain)
                                 : sc    ? scaled_exposure_upto(s, p, model, *sc, i, s.length)
                                         : e.upto(s.length);
              if (merge) {  // at the closest approach within the segment
                hits.push_back({path.time_at(i, std::clamp(dot(p - s.a, s.d), 0.0, s.length)), add, t});
                continue;
              }
              if (got[t] + add >= need[t]) {
                double at;
                if (occlude) occluded_exposure(path, i, s, p, model, sc, *model.terrain, need[t] - got[t], &at);
                else if (sc) at = scaled_exposure_along_at(s, p, model, *sc, i, need[t] - got[t]);
                else at = e.along_at(need[t] - got[t]);
                when[t] = path.time_at(i, std::clamp(at, 0.0, s.length));
              }
              got[t] += add;
              continue;
            }
            double lo, hi;
            if (!(sc ? scaled_interval(s, p, model, *sc, i, lo, hi) : inside_interval(s, p, model, lo, hi))) continue;
            const double g_lo = path.s[i] + lo, g_hi = path.s[i] + hi;
            if (occlude) {  // as evaluate_search: a pass counts once, from its first position in sight
              const bool same = g_lo <= last_exit[t] + gap;
              last_exit[t] = same ? std::max(last_exit[t], g_hi) : g_hi;
              if (!same) seen[t] = 0;
              if (seen[t] || !visible_stretch(path, i, s, p, *model.terrain, lo, hi)) continue;
              seen[t] = 1;
            } else if (g_lo <= last_exit[t] + gap) {
              last_exit[t] = std::max(last_exit[t], g_hi);
              continue;
            } else {
              last_exit[t] = g_hi;
            }
            if (merge) {
              hits.push_back({path.time_at(i, lo), 1.0, t});
              continue;
            }
            got[t] += 1.0;
            if (got[t] >= need[t]) when[t] = path.time_at(i, lo);
          }
        }
      });
    }
  }
  std::stable_sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
  for (const Hit& h : hits) {
    if (when[h.target] >= 0.0) continue;
    got[h.target] += h.add;
    if (got[h.target] >= need[h.target]) when[h.target] = h.t;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (when[i] >= 0.0) out.times_s.push_back(when[i]);
  out.found = out.times_s.size();
  std::sort(out.times_s.begin(), out.times_s.end());
  return out;
}

}  // namespace sarbench
