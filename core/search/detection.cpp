#include "core/search/detection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/search/event_figures.hpp"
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

// How far outside a footprint's side a point still counts as inside (m).
constexpr double kEdgeSlack_m = 1e-9;

struct Segment2 {
  Vec2 a, b, d, n;  // ends, unit direction, unit normal
  double length;
};

Segment2 segment(const TimedPath& p, std::size_t i) {
  Segment2 s;
  s.a = p.xy[i];
  s.b = p.xy[i + 1];
  const Vec2 v = s.b - s.a;
  s.length = norm(v);
  s.d = s.length > 0.0 ? (1.0 / s.length) * v : Vec2{1.0, 0.0};
  s.n = {-s.d.y, s.d.x};
  return s;
}

// Whether p lies within `reach` of the segment's rectangle (a cheap
// rejection before the inverse-cube exposure).
bool within_reach(const Segment2& s, Vec2 p, double reach) {
  const Vec2 q = p - s.a;
  const double u = dot(q, s.d), x = dot(q, s.n);
  return !(std::fabs(x) > reach || u < -reach || u > s.length + reach);
}

// The along-segment interval [lo, hi] during which p is inside the sensor
// (footprint or disc); false when it never is.
bool inside_interval(const Segment2& s, Vec2 p, const DetectionModel& m, double& lo, double& hi) {
  const Vec2 q = p - s.a;
  const double u = dot(q, s.d);
  if (m.kind == DetectionModel::Kind::disc) {
    // Inclusion by the distance to the segment (the clamped projection), the
    // definition SAREnv's score uses; the interval gives the entry time.
    const Vec2 ab = s.b - s.a;
    const double len2 = dot(ab, ab);
    double t = len2 > 0.0 ? dot(q, ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const Vec2 c = s.a + t * ab;
    const Vec2 e = p - c;
    const double r2 = m.radius_m * m.radius_m;
    if (dot(e, e) > r2) return false;
    const double x = dot(q, s.n);
    const double h = std::sqrt(std::max(0.0, r2 - x * x));
    lo = std::clamp(u - h, 0.0, s.length);
    hi = std::clamp(u + h, 0.0, s.length);
    return true;
  }
  // A point on a lane's edge is seen: the path's rounding (1e-13 m) must not
  // open a gap between adjacent lanes that the coverage (closed) does not have.
  const double half = 0.5 * m.width_m + kEdgeSlack_m;
  if (std::fabs(dot(q, s.n)) > half) return false;
  if (u + half < 0.0 || u - half > s.length) return false;
  lo = std::clamp(u - half, 0.0, s.length);
  hi = std::clamp(u + half, 0.0, s.length);
  return true;
}

// Over terrain: each path's sensor scale (segments() == 0: the nominal size).
std::vector<SensorScale> path_scales(const std::vector<const TimedPath*>& paths, const DetectionModel& m) {
  std::vector<SensorScale> out;
  if (!m.terrain || m.terrain->flat() || m.kind == DetectionModel::Kind::inverse_cube) return out;
  std::vector<Vec3> v;
  for (const TimedPath* p : paths) {
    out.emplace_back();
    if (p->z.size() != p->xy.size()) continue;
    v.clear();
    for (std::size_t i = 0; i < p->xy.size(); ++i) v.push_back({p->xy[i].x, p->xy[i].y, p->z[i]});
    out.back() = sensor_scale(v, *m.terrain, p->ground_ref_m, m.nominal_agl_m);
  }
  return out;
}

// The largest scale on segment i (1 without a scale).
double max_scale(const SensorScale* sc, std::size_t i) {
  if (!sc || sc->segments() == 0) return 1.0;
  double k = 0.0;
  for (std::size_t j = sc->first[i]; j < sc->first[i + 1]; ++j) k = std::max(k, sc->k[j]);
  return k;
}

// inside_interval with the sensor's size scaled along the segment: the
// first and last along-distance at which p is inside (a pass that leaves
// and re-enters within the segment is one: closer than a footprint length).
// Per piece between the scale's stations the size is linear in u, so the
// disc's condition (u - u_p)^2 + x^2 <= r(u)^2 is a quadratic inequality
// and the footprint's |x| <= h(u), |u - u_p| <= h(u) linear ones.
bool scaled_interval(const Segment2& s, Vec2 p, const DetectionModel& m, const SensorScale& sc, std::size_t i,
                     double& lo, double& hi) {
  const Vec2 q = p - s.a;
  const double up = dot(q, s.d), x = dot(q, s.n);
  const bool disc = m.kind == DetectionModel::Kind::disc;
  const double size = disc ? m.radius_m : 0.5 * m.width_m;
  bool any = false;
  for (std::size_t j = sc.first[i] + 1; j < sc.first[i + 1]; ++j) {
    const double u0 = sc.t[j - 1] * s.length, u1 = sc.t[j] * s.length, len = u1 - u0;
    const double r0 = size * sc.k[j - 1], r1 = size * sc.k[j];
    if (!(len > 0.0)) {
      // A zero-length segment (or piece): the sensor at one point.
      const double e2 = (up - u0) * (up - u0) + x * x;
      const bool in = disc ? e2 <= r0 * r0 : std::fabs(x) <= r0 && std::fabs(up - u0) <= r0;
      if (in) lo = any ? std::min(lo, u0) : u0, hi = any ? std::max(hi, u0) : u0, any = true;
      continue;
    }
    const double mr = (r1 - r0) / len;  // r(u0 + v) = r0 + mr v, v in [0, len]
    double a = 0.0, b = len;
    if (disc) {
      // f(v) = (1 - mr^2) v^2 - 2 (w + mr r0) v + w^2 + x^2 - r0^2 <= 0, w = u_p - u0.
      const double w = up - u0;
      const double A = 1.0 - mr * mr, B = -2.0 * (w + mr * r0), C = w * w + x * x - r0 * r0;
      auto f = [&](double v) { return (A * v + B) * v + C; };
      double cand[4] = {0.0, len, 0.0, 0.0};
      int n = 2;
      if (std::fabs(A) > 1e-12) {
        const double disc_q = B * B - 4.0 * A * C;
        if (disc_q >= 0.0) {
          const double sq = std::sqrt(disc_q);
          for (double v : {(-B - sq) / (2.0 * A), (-B + sq) / (2.0 * A)})
            if (v > 0.0 && v < len) cand[n++] = v;
        }
      } else if (B != 0.0) {
        const double v = -C / B;
        if (v > 0.0 && v < len) cand[n++] = v;
      }
      // At most four: an insertion sort (std::sort's inlined threshold of 16
      // draws GCC's -Warray-bounds on a 4-element array).
      for (int i = 1; i < n; ++i)
        for (int j = i; j > 0 && cand[j] < cand[j - 1]; --j) std::swap(cand[j], cand[j - 1]);
      a = len + 1.0, b = -1.0;
      for (int c = 0; c + 1 < n; ++c) {
        if (!(cand[c + 1] > cand[c]) || f(0.5 * (cand[c] + cand[c + 1])) > 0.0) continue;
        a = std::min(a, cand[c]), b = std::max(b, cand[c + 1]);
      }
      if (!(b >= a)) {
        // Touching at an end only.
        if (f(0.0) <= 0.0) a = b = 0.0;
        else if (f(len) <= 0.0) a = b = len;
        else continue;
      }
    } else {
      // alpha + beta v >= 0 for each side of the square.
      auto keep = [&](double alpha, double beta) {
        if (beta == 0.0) {
          if (alpha < 0.0) a = len + 1.0;
          return;
        }
        const double v = -alpha / beta;
        if (beta > 0.0) a = std::max(a, v);
        else b = std::min(b, v);
      };
      const double w = up - u0;
      keep(r0 + kEdgeSlack_m - std::fabs(x), mr);   // |x| <= r(v), the edge seen
      keep(r0 + w, mr - 1.0);        // v - w <= r(v)
      keep(r0 - w, mr + 1.0);        // w - v <= r(v)
      if (!(b >= a)) continue;
    }
    lo = any ? std::min(lo, u0 + a) : u0 + a;
    hi = any ? std::max(hi, u0 + b) : u0 + b;
    any = true;
  }
  return any;
}

// Koopman exposure of p from the segment: c * [z / (x^2 sqrt(x^2 + z^2))]
// for z from -u to length - u, and its inverse (the along-distance at which
// the partial exposure reaches e).
struct Exposure {
  double c, x2, u;
  static double prim(double z, double x2) { return z / (x2 * std::sqrt(x2 + z * z)); }
  double upto(double along) const { return c * (prim(along - u, x2) - prim(-u, x2)); }
  double along_at(double e) const {
    const double w = (e / c + prim(-u, x2)) * x2;  // z / sqrt(x^2 + z^2)
    if (w >= 1.0) return std::numeric_limits<double>::infinity();
    return u + w * std::sqrt(x2) / std::sqrt(1.0 - w * w);
  }
};

Exposure exposure_of(const Segment2& s, Vec2 p, const DetectionModel& m) {
  const Vec2 q = p - s.a;
  const double x = dot(q, s.n);
  const double floor_x = 1e-9 * m.width_m;
  return {m.width_m * m.width_m / (8.0 * std::numbers::pi), std::max(x * x, floor_x * floor_x), dot(q, s.d)};
}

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

// Per-cell (or per-target) state of one evaluation, reused by the thread:
// a generation stamp marks which entries belong to the current evaluation.
struct State {
  std::vector<std::uint32_t> stamp;
  std::vector<double> last_exit;  // path distance where the current pass ended
  std::vector<double> exposure;   // inverse cube
  std::vector<std::uint32_t> passes;
  std::uint32_t generation = 0;
  void begin(std::size_t n) {
    if (stamp.size() < n) {
      stamp.resize(n, 0);
      last_exit.resize(n);
      exposure.resize(n);
      passes.resize(n);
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
  const double reach = model.reach_m();
  const bool cube = model.kind == DetectionModel::Kind::inverse_cube;
  const double miss = 1.0 - model.pd;
  const double gap = model.pass_gap_m();
  const std::vector<SensorScale> scales = path_scales(paths, model);
  // Passes and exposures, path by path (a pass never continues from one
  // vehicle's path onto another's).
  for (std::size_t pi = 0; pi < paths.size(); ++pi) {
    const TimedPath& path = *paths[pi];
    const SensorScale* sc = scales.empty() || scales[pi].segments() == 0 ? nullptr : &scales[pi];
    st.begin(grid.mass.size());
    for (std::size_t i = 0; i < path.segments(); ++i) {
      const Segment2 s = segment(path, i);
      for_each_candidate_row(s, sc ? reach * max_scale(sc, i) : reach, grid.origin, grid.cell_m, grid.rows, grid.cols,
                             [&](std::size_t r, std::size_t c0, std::size_t c1) {
        const std::size_t base = r * grid.cols;
        for (std::size_t c = c0; c <= c1; ++c) {
          const double m = grid.mass[base + c];
          if (!(m > 0.0)) continue;
          const Vec2 p = grid.centre(r, c);
          const std::size_t k = base + c;
          if (cube) {
            if (!within_reach(s, p, reach)) continue;
            const Exposure e = exposure_of(s, p, model);
            const double add = e.upto(s.length);
            if (!(add > 0.0)) continue;
            const double along = std::clamp(dot(p - s.a, s.d), 0.0, s.length);
            events.push_back({path.time_at(i, along), path.s[i] + along, add, k});
            continue;
          }
          double lo, hi;
          if (!(sc ? scaled_interval(s, p, model, *sc, i, lo, hi) : inside_interval(s, p, model, lo, hi))) continue;
          st.touch(k);
          const double g_lo = path.s[i] + lo, g_hi = path.s[i] + hi;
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
    if (merge) std::fill(last_exit.begin(), last_exit.end(), -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < path.segments(); ++i) {
      const Segment2 s = segment(path, i);
      for_each_candidate_row(s, bucket_reach, b.min, bucket, rows, cols, [&](std::size_t r, std::size_t c0, std::size_t c1) {
        for (std::size_t c = c0; c <= c1; ++c) {
          const std::size_t k = r * cols + c;
          for (std::uint32_t j = start[k]; j < start[k + 1]; ++j) {
            const std::uint32_t t = order[j];
            if (when[t] >= 0.0) continue;
            const Vec2 p = targets[t];
            if (cube) {
              if (!within_reach(s, p, reach)) continue;
              const Exposure e = exposure_of(s, p, model);
              const double add = e.upto(s.length);
              if (merge) {  // at the closest approach within the segment
                hits.push_back({path.time_at(i, std::clamp(dot(p - s.a, s.d), 0.0, s.length)), add, t});
                continue;
              }
              if (got[t] + add >= need[t]) {
                const double along = std::clamp(e.along_at(need[t] - got[t]), 0.0, s.length);
                when[t] = path.time_at(i, along);
              }
              got[t] += add;
              continue;
            }
            double lo, hi;
            if (!(sc ? scaled_interval(s, p, model, *sc, i, lo, hi) : inside_interval(s, p, model, lo, hi))) continue;
            const double g_lo = path.s[i] + lo, g_hi = path.s[i] + hi;
            if (g_lo <= last_exit[t] + gap) {
              last_exit[t] = std::max(last_exit[t], g_hi);
              continue;
            }
            last_exit[t] = g_hi;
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
