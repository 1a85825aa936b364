#include "core/search/segment_sensing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/terrain/line_of_sight.hpp"

namespace sarbench {




std::vector<SensorScale> path_scales(const std::vector<const TimedPath*>& paths, const DetectionModel& m) {
  std::vector<SensorScale> out;
  if (!m.terrain || m.terrain->flat()) return out;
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
      keep(r0 + kFootprintEdgeSlack_m - std::fabs(x), mr);   // |x| <= r(v), the edge seen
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


namespace {

// The exposure of p from piece j of segment i's scale (along u0..u1, the
// scale k0..k1): c * integral of (k0 + mk (v - u0)) / (x^2 + (v - u)^2)^(3/2)
// dv = c * [alpha z / (x^2 r) - mk / r], z = v - u, r = sqrt(x^2 + z^2),
// alpha = k0 + mk (u - u0), from the piece's start to `to`.
double piece_exposure(double c, double x2, double u, double u0, double u1, double k0, double k1, double to) {
  const double len = u1 - u0;
  if (!(len > 0.0) || !(to > u0)) return 0.0;
  const double mk = (k1 - k0) / len, alpha = k0 + mk * (u - u0);
  auto prim = [&](double v) {
    const double z = v - u, r = std::sqrt(x2 + z * z);
    return alpha * z / (x2 * r) - mk / r;
  };
  return c * (prim(std::min(to, u1)) - prim(u0));
}

}  // namespace

double scaled_exposure_upto(const Segment2& s, Vec2 p, const DetectionModel& m, const SensorScale& sc, std::size_t i,
                            double along) {
  const Exposure e = exposure_of(s, p, m);
  double sum = 0.0;
  for (std::size_t j = sc.first[i] + 1; j < sc.first[i + 1]; ++j) {
    const double u0 = sc.t[j - 1] * s.length, u1 = sc.t[j] * s.length;
    if (u0 >= along) break;
    sum += piece_exposure(e.c, e.x2, e.u, u0, u1, sc.k[j - 1], sc.k[j], along);
  }
  return sum;
}

double scaled_exposure_along_at(const Segment2& s, Vec2 p, const DetectionModel& m, const SensorScale& sc,
                                std::size_t i, double target) {
  const Exposure e = exposure_of(s, p, m);
  double sum = 0.0;
  for (std::size_t j = sc.first[i] + 1; j < sc.first[i + 1]; ++j) {
    const double u0 = sc.t[j - 1] * s.length, u1 = sc.t[j] * s.length;
    const double k0 = sc.k[j - 1], k1 = sc.k[j];
    const double add = piece_exposure(e.c, e.x2, e.u, u0, u1, k0, k1, u1);
    if (sum + add >= target) {
      // The exposure grows monotonically along the piece: bisection.
      double lo = u0, hi = u1;
      for (int it = 0; it < 100 && hi - lo > 1e-9 * std::max(1.0, s.length); ++it) {
        const double mid = 0.5 * (lo + hi);
        if (sum + piece_exposure(e.c, e.x2, e.u, u0, u1, k0, k1, mid) >= target) hi = mid;
        else lo = mid;
      }
      return hi;
    }
    sum += add;
  }
  return std::numeric_limits<double>::infinity();
}

Vec3 eye_at(const TimedPath& path, std::size_t i, const Segment2& s, double along) {
  const Vec2 q = s.a + along * s.d;
  const double f = s.length > 0.0 ? along / s.length : 0.0;
  const double z = path.z[i] + f * (path.z[i + 1] - path.z[i]);
  return {q.x, q.y, z + path.ground_ref_m};
}

bool visible_stretch(const TimedPath& path, std::size_t i, const Segment2& s, Vec2 p, const TerrainGrid& grid,
                     double& lo, double& hi) {
  if (path.z.size() != path.xy.size()) return true;
  const double step = 0.25 * grid.resolution_m();
  const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / step)));
  auto at = [&](int k) { return lo + (hi - lo) * k / n; };
  int first = -1;
  for (int k = 0; k <= n && first < 0; ++k)
    if (line_of_sight(eye_at(path, i, s, at(k)), p, grid)) first = k;
  if (first < 0) return false;
  int last = first;
  for (int k = n; k > first; --k)
    if (line_of_sight(eye_at(path, i, s, at(k)), p, grid)) {
      last = k;
      break;
    }
  const double a = at(first), b = at(last);
  lo = a, hi = b;
  return true;
}

double occluded_exposure(const TimedPath& path, std::size_t i, const Segment2& s, Vec2 p, const DetectionModel& m,
                         const SensorScale* sc, const TerrainGrid& grid, double target, double* along_at) {
  if (along_at) *along_at = std::numeric_limits<double>::infinity();
  const Exposure e = exposure_of(s, p, m);
  // The exposure over [w0, w1], w0 increasing from call to call.
  std::size_t j0 = sc ? sc->first[i] + 1 : 0;
  auto part = [&](double w0, double w1) {
    if (!sc) return e.c * (Exposure::prim(w1 - e.u, e.x2) - Exposure::prim(w0 - e.u, e.x2));
    while (j0 + 1 < sc->first[i + 1] && sc->t[j0] * s.length <= w0) ++j0;
    double sum = 0.0;
    for (std::size_t j = j0; j < sc->first[i + 1]; ++j) {
      const double u0 = sc->t[j - 1] * s.length, u1 = sc->t[j] * s.length;
      if (u0 >= w1) break;
      const double lo = std::max(u0, w0), hi = std::min(u1, w1);
      if (!(hi > lo)) continue;
      const double k0 = sc->k[j - 1], k1 = sc->k[j];
      sum += piece_exposure(e.c, e.x2, e.u, u0, u1, k0, k1, hi) - piece_exposure(e.c, e.x2, e.u, u0, u1, k0, k1, lo);
    }
    return sum;
  };
  const bool heights = path.z.size() == path.xy.size();
  const int n = std::max(1, static_cast<int>(std::ceil(s.length / (0.25 * grid.resolution_m()))));
  double total = 0.0;
  for (int k = 0; k < n; ++k) {
    const double w0 = s.length * k / n, w1 = s.length * (k + 1) / n;
    if (heights && !line_of_sight(eye_at(path, i, s, 0.5 * (w0 + w1)), p, grid)) continue;
    const double add = part(w0, w1);
    if (along_at && !(*along_at < std::numeric_limits<double>::infinity()) && total + add >= target) {
      double lo = w0, hi = w1;
      const std::size_t j_keep = j0;
      for (int it = 0; it < 100 && hi - lo > 1e-9 * std::max(1.0, s.length); ++it) {
        const double mid = 0.5 * (lo + hi);
        j0 = j_keep;
        if (total + part(w0, mid) >= target) hi = mid;
        else lo = mid;
      }
      j0 = j_keep;
      *along_at = hi;
    }
    total += add;
  }
  return total;
}

}  // namespace sarbench
