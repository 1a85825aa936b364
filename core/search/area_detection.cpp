#include "core/search/area_detection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <utility>

#include "core/search/event_figures.hpp"
#include "core/search/segment_sensing.hpp"

namespace sarbench {

namespace {

constexpr double kPi = std::numbers::pi;

// One segment's sweep: a capsule (disc) or a rectangle (footprint). Over
// terrain the sensor's size changes along a segment, and the sweep of each
// piece between the scale's stations is the convex hull of the sensor at
// its two ends (the union of linearly scaled homothetic shapes is): for
// the footprint a convex polygon; for the disc the circle at every
// station and, between two, the polygon through the outer tangent points.
struct Shape {
  enum class Form { capsule, rectangle, polygon, circle } form = Form::capsule;
  Vec2 a, b, d, n;  // polygon: the piece's ends; circle: a = b = the centre; d, n the segment's
  double len = 0.0, half = 0.0;  // disc: r; footprint: w / 2 (polygon: its largest half side)
  double phn = 0.0, phd = 0.0;   // angles of n and d
  bool disc = true;
  bool joined = false;  // the path's previous segment ends at a (its disc holds this back cap)
  std::size_t path = 0, seg = 0;
  double u0 = 0.0;  // where a lies along the segment
  double t_start = 0.0;
  Box2 box;
  // Polygon: counter-clockwise vertices, each edge's outward unit normal
  // and offset (inside: dot(normal, p) < offset).
  std::array<Vec2, 8> v{}, nrm{};
  std::array<double, 8> off{};
  int nv = 0;
};

// A boundary piece: a line P + t D (t in [0, len]) or an arc of radius
// `r` round Q from angle th0 (t = angle - th0, t in [0, pi]).
struct Piece {
  bool arc = false;
  Vec2 p, dir;
  double len = 0.0, th0 = 0.0, r = 0.0;
  Vec2 at(double t) const {
    return arc ? Vec2{p.x + r * std::cos(th0 + t), p.y + r * std::sin(th0 + t)} : Vec2{p.x + t * dir.x, p.y + t * dir.y};
  }
};

double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

std::array<Piece, 4> capsule_or_rectangle_pieces(const Shape& s);

struct Pieces {
  std::array<Piece, 8> p{};
  int n = 0;
};

Pieces pieces_of(const Shape& s) {
  Pieces out;
  if (s.form == Shape::Form::circle) {
    out.p[0] = Piece{true, s.a, {}, 2.0 * kPi, 0.0, s.half};
    out.n = 1;
    return out;
  }
  if (s.form == Shape::Form::polygon) {
    for (int i = 0; i < s.nv; ++i) {
      const Vec2 a = s.v[static_cast<std::size_t>(i)], b = s.v[static_cast<std::size_t>((i + 1) % s.nv)];
      const double l = norm(b - a);
      out.p[static_cast<std::size_t>(out.n++)] = Piece{false, a, (1.0 / l) * (b - a), l, 0.0, 0.0};
    }
    return out;
  }
  out.n = 4;
  const std::array<Piece, 4> four = capsule_or_rectangle_pieces(s);
  std::copy(four.begin(), four.end(), out.p.begin());
  return out;
}

std::array<Piece, 4> capsule_or_rectangle_pieces(const Shape& s) {
  const Vec2 rn = s.half * s.n;
  if (s.disc) {
    const double phn = s.phn;
    return {Piece{false, s.a - rn, s.d, s.len, 0.0, 0.0}, Piece{true, s.b, {}, kPi, phn - kPi, s.half},
            Piece{false, s.b + rn, -1.0 * s.d, s.len, 0.0, 0.0}, Piece{true, s.a, {}, kPi, phn, s.half}};
  }
  const Vec2 a = s.a - s.half * s.d, b = s.b + s.half * s.d;
  const double w = 2.0 * s.half, l = s.len + w;
  return {Piece{false, a - rn, s.d, l, 0.0, 0.0}, Piece{false, b - rn, s.n, w, 0.0, 0.0},
          Piece{false, b + rn, -1.0 * s.d, l, 0.0, 0.0}, Piece{false, a + rn, -1.0 * s.n, w, 0.0, 0.0}};
}

// Distance from p to the shape's segment.
double segment_distance(const Shape& s, Vec2 p) {
  const Vec2 q = p - s.a;
  const double u = std::clamp(dot(q, s.d), 0.0, s.len), x = dot(q, s.n);
  const double du = dot(q, s.d) - u;
  return std::sqrt(du * du + x * x);
}

// Whether p lies in the shape shrunk by eps (its interior).
bool inside(const Shape& s, Vec2 p, double eps) {
  if (s.form == Shape::Form::circle) {
    const Vec2 e = p - s.a;
    const double h = s.half - eps;
    return dot(e, e) < h * h;
  }
  if (s.form == Shape::Form::polygon) {
    for (int i = 0; i < s.nv; ++i)
      if (!(dot(s.nrm[static_cast<std::size_t>(i)], p) < s.off[static_cast<std::size_t>(i)] - eps)) return false;
    return true;
  }
  const Vec2 q = p - s.a;
  const double u = dot(q, s.d), x = dot(q, s.n), h = s.half - eps;
  if (s.disc) {
    const double uc = std::clamp(u, 0.0, s.len);
    const double dx = u - uc;
    return dx * dx + x * x < h * h;
  }
  return std::fabs(x) < h && u > -h && u < s.len + h;
}

// Clips t to lo < alpha + beta t < hi.
void clip(double alpha, double beta, double lo, double hi, double& t0, double& t1) {
  if (std::fabs(beta) < 1e-15) {
    if (!(alpha > lo && alpha < hi)) t0 = 1.0, t1 = 0.0;
    return;
  }
  double a = (lo - alpha) / beta, b = (hi - alpha) / beta;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
}

// The t of the line P + t D (|D| = 1) inside the shape shrunk by eps, as
// [t0, t1] (empty when t0 >= t1); the shape is convex, so it is one interval.
void line_interval(const Shape& s, Vec2 P, Vec2 D, double eps, double& t0, double& t1) {
  if (s.form == Shape::Form::polygon) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    t0 = -inf, t1 = inf;
    for (int i = 0; i < s.nv && t0 < t1; ++i) {
      const Vec2 nv = s.nrm[static_cast<std::size_t>(i)];
      clip(dot(nv, P), dot(nv, D), -inf, s.off[static_cast<std::size_t>(i)] - eps, t0, t1);
    }
    return;
  }
  if (s.form == Shape::Form::circle) {
    const Vec2 e = P - s.a;
    const double h = s.half - eps, bq = dot(D, e), cq = dot(e, e) - h * h, disc = bq * bq - cq;
    if (disc <= 0.0) {
      t0 = 1.0, t1 = 0.0;
      return;
    }
    const double sq = std::sqrt(disc);
    t0 = -bq - sq, t1 = -bq + sq;
    return;
  }
  const Vec2 q = P - s.a;
  const double x0 = dot(q, s.n), xd = dot(D, s.n), u0 = dot(q, s.d), ud = dot(D, s.d);
  const double h = s.half - eps;
  constexpr double big = std::numeric_limits<double>::infinity();
  if (!s.disc) {
    t0 = -big, t1 = big;
    clip(x0, xd, -h, h, t0, t1);
    clip(u0, ud, -h, s.len + h, t0, t1);
    return;
  }
  double lo = big, hi = -big;
  double r0 = -big, r1 = big;
  clip(x0, xd, -h, h, r0, r1);
  clip(u0, ud, 0.0, s.len, r0, r1);
  if (r0 < r1) lo = r0, hi = r1;
  for (const Vec2 c : {s.a, s.b}) {
    const Vec2 e = P - c;
    const double bq = dot(D, e), cq = dot(e, e) - h * h, disc = bq * bq - cq;
    if (disc <= 0.0) continue;
    const double sq = std::sqrt(disc);
    lo = std::min(lo, -bq - sq);
    hi = std::max(hi, -bq + sq);
  }
  t0 = lo, t1 = hi;
}

double wrap(double a) {  // into [0, 2 pi)
  a = std::fmod(a, 2.0 * kPi);
  return a < 0.0 ? a + 2.0 * kPi : a;
}

struct Cover {
  double t0, t1;
  std::size_t order;
  bool before;  // owned by an earlier shape: the piece never counts there
};

// The parts of the arc piece (t in [0, pi]) inside shape k or on its
// boundary (within eps), less its own arc when k is later (an arc that
// two capsules share is the earlier one's). Arcs meet other boundaries
// transversally or share a circle, so the closed test leaves no sliver
// where a shrunk one would (near tangent points, of width sqrt(eps)).
void arc_cover(const Piece& pc, const Shape& k, double eps, std::size_t order, bool before, std::vector<Cover>& out) {
  const double h = k.half + eps;
  if (k.form == Shape::Form::circle) {
    const Vec2 e = pc.p - k.a;
    const double de = std::sqrt(dot(e, e));
    if (de < eps && std::fabs(pc.r - k.half) < eps) {  // the same circle: the earlier one's
      if (before) out.push_back({0.0, pc.len, order, before});
      return;
    }
    if (de >= pc.r + h) return;
    if (de + pc.r < h) {
      out.push_back({0.0, pc.len, order, before});
      return;
    }
  }
  bool same_circle = false;
  if (k.disc) {
    const Vec2 ea = k.a - pc.p, eb = k.b - pc.p;
    same_circle = dot(ea, ea) < eps * eps || dot(eb, eb) < eps * eps;
    const double dq = segment_distance(k, pc.p);
    if (dq >= pc.r + h) return;
    if (dq + pc.r < h && !same_circle) {  // the whole circle inside
      out.push_back({0.0, kPi, order, before});
      return;
    }
  }
  thread_local std::vector<double> cand;
  cand.assign({0.0, pc.len});
  auto add_cos = [&](double phase, double v) {  // cos(theta - phase) = v
    if (v < -1.0 || v > 1.0) return;
    const double ac = std::acos(v);
    for (const double th : {phase + ac, phase - ac}) {
      const double t = wrap(th - pc.th0);
      if (t > 0.0 && t < pc.len) cand.push_back(t);
    }
  };
  const double phn = k.phn, phd = k.phd;
  const Vec2 q = pc.p - k.a;
  const double xq = dot(q, k.n), uq = dot(q, k.d);
  if (k.form == Shape::Form::circle) {
    const double de = std::sqrt(dot(q, q));
    if (de >= 1e-12) add_cos(std::atan2(-q.y, -q.x), (de * de + pc.r * pc.r - h * h) / (2.0 * pc.r * de));
  } else if (k.form == Shape::Form::polygon) {
    for (int i = 0; i < k.nv; ++i) {
      const Vec2 nv = k.nrm[static_cast<std::size_t>(i)];
      add_cos(std::atan2(nv.y, nv.x), (k.off[static_cast<std::size_t>(i)] + eps - dot(nv, pc.p)) / pc.r);
    }
  } else if (k.disc) {  // its boundary: the side lines where 0 <= u <= len, and the end circles
    for (const double side : {h, -h}) {
      const double v = (side - xq) / pc.r;
      if (v < -1.0 || v > 1.0) continue;
      const double ac = std::acos(v), sv = std::sqrt(std::max(0.0, 1.0 - v * v));
      for (const double sg : {1.0, -1.0}) {
        const double u = uq - pc.r * sg * sv;  // cos(theta - phd) = -sin(theta - phn)
        if (u < -eps || u > k.len + eps) continue;
        const double t = wrap(phn + sg * ac - pc.th0);
        if (t > 0.0 && t < pc.len) cand.push_back(t);
      }
    }
    if (same_circle) {  // where its own cap arc ends (u = 0, u = len)
      add_cos(phd, (0.0 - uq) / pc.r);
      add_cos(phd, (k.len - uq) / pc.r);
    }
    for (const Vec2 c : {k.a, k.b}) {
      const Vec2 e = pc.p - c;
      const double de = std::sqrt(dot(e, e));
      if (de < 1e-12) continue;
      add_cos(std::atan2(e.y, e.x) + kPi, (de * de + pc.r * pc.r - h * h) / (2.0 * pc.r * de));
    }
  } else {
    add_cos(phn, (h - xq) / pc.r);
    add_cos(phn, (-h - xq) / pc.r);
    add_cos(phd, (-h - uq) / pc.r);
    add_cos(phd, (k.len + h - uq) / pc.r);
  }
  std::sort(cand.begin(), cand.end());
  for (std::size_t i = 0; i + 1 < cand.size(); ++i) {
    if (cand[i + 1] - cand[i] < 1e-15) continue;
    const double mid = 0.5 * (cand[i] + cand[i + 1]);
    if (!inside(k, pc.at(mid), -eps)) continue;
    if (same_circle && !before) {  // on k's own cap arc: not covered
      const double th = pc.th0 + mid;
      const Vec2 ea = k.a - pc.p, eb = k.b - pc.p;
      const bool on_a = dot(ea, ea) < eps * eps && wrap(th - k.phn) <= kPi;          // its back cap
      const bool on_b = dot(eb, eb) < eps * eps && wrap(th - (k.phn - kPi)) <= kPi;  // its forward cap
      if (on_a || on_b) continue;
    }
    if (!out.empty() && out.back().order == order && out.back().t1 == cand[i]) out.back().t1 = cand[i + 1];
    else out.push_back({cand[i], cand[i + 1], order, before});
  }
}

// Boundary of a shape coinciding with the piece in the same direction:
// owned by the earlier shape.
void coincident_cover(const Piece& pc, const Pieces& k, double eps, std::size_t order, std::vector<Cover>& out) {
  for (int i = 0; i < k.n; ++i) {
    const Piece& o = k.p[static_cast<std::size_t>(i)];
    if (o.arc != pc.arc) continue;
    if (pc.arc) {
      const Vec2 dq = o.p - pc.p;
      if (dot(dq, dq) >= eps * eps || std::fabs(o.r - pc.r) >= eps) continue;
      const double dlt = wrap(o.th0 - pc.th0);
      for (const double s0 : {dlt, dlt - 2.0 * kPi}) {
        const double a = std::max(0.0, s0), b = std::min(kPi, s0 + kPi);
        if (a < b) out.push_back({a, b, order, true});
      }
    } else {
      if (dot(o.dir, pc.dir) < 1.0 - 1e-9 || std::fabs(cross(pc.dir, o.p - pc.p)) >= eps) continue;
      const double s0 = dot(o.p - pc.p, pc.dir);
      const double a = std::max(0.0, s0), b = std::min(pc.len, s0 + o.len);
      if (a < b) out.push_back({a, b, order, true});
    }
  }
}

struct Contribution {
  std::size_t order, cell;
  double area;
};

// Integral of (x - x_left(cell)) dy over the piece's part [s0, s1], split at
// the grid lines, into `out` (+ at `order`, - at `until` unless none).
void integrate(const Piece& pc, double s0, double s1, std::size_t order, std::size_t until, const ProbabilityGrid& g,
               Vec2 o, std::vector<Contribution>& out) {
  const double c = g.cell_m;
  thread_local std::vector<double> ts;
  ts.assign({s0, s1});
  const Vec2 p0 = pc.at(s0), p1 = pc.at(s1);
  if (pc.arc) {
    const double lo_x = pc.p.x - pc.r, hi_x = pc.p.x + pc.r, lo_y = pc.p.y - pc.r, hi_y = pc.p.y + pc.r;
    auto add = [&](double phase, double v) {
      if (v < -1.0 || v > 1.0) return;
      const double ac = std::acos(v);
      for (const double th : {phase + ac, phase - ac}) {
        const double t = wrap(th - pc.th0);
        if (t > s0 && t < s1) ts.push_back(t);
      }
    };
    for (double k = std::ceil((lo_x - o.x) / c); o.x + k * c <= hi_x; k += 1.0) add(0.0, (o.x + k * c - pc.p.x) / pc.r);
    for (double k = std::ceil((lo_y - o.y) / c); o.y + k * c <= hi_y; k += 1.0)
      add(0.5 * kPi, (o.y + k * c - pc.p.y) / pc.r);
  } else {
    const double xa = std::min(p0.x, p1.x), xb = std::max(p0.x, p1.x), ya = std::min(p0.y, p1.y), yb = std::max(p0.y, p1.y);
    if (std::fabs(pc.dir.x) > 1e-15)
      for (double k = std::ceil((xa - o.x) / c); o.x + k * c <= xb; k += 1.0) {
        const double t = s0 + (o.x + k * c - p0.x) / pc.dir.x;
        if (t > s0 && t < s1) ts.push_back(t);
      }
    if (std::fabs(pc.dir.y) > 1e-15)
      for (double k = std::ceil((ya - o.y) / c); o.y + k * c <= yb; k += 1.0) {
        const double t = s0 + (o.y + k * c - p0.y) / pc.dir.y;
        if (t > s0 && t < s1) ts.push_back(t);
      }
  }
  std::sort(ts.begin(), ts.end());
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const double ta = ts[i], tb = ts[i + 1];
    if (!(tb > ta)) continue;
    const Vec2 m = pc.at(0.5 * (ta + tb));
    const double fc = std::floor((m.x - o.x) / c), fr = std::floor((m.y - o.y) / c);
    if (fc < 0.0 || fr < 0.0 || fc >= static_cast<double>(g.cols) || fr >= static_cast<double>(g.rows)) continue;
    const std::size_t cell = static_cast<std::size_t>(fr) * g.cols + static_cast<std::size_t>(fc);
    if (!(g.mass[cell] > 0.0)) continue;
    const double xl = o.x + fc * c;
    double v;
    if (pc.arc) {
      const double a = pc.th0 + ta, b = pc.th0 + tb, r = pc.r;
      v = (pc.p.x - xl) * r * (std::sin(b) - std::sin(a)) + r * r * (0.5 * (b - a) + 0.25 * (std::sin(2 * b) - std::sin(2 * a)));
    } else {
      v = (m.x - xl) * (tb - ta) * pc.dir.y;
    }
    out.push_back({order, cell, v});
    if (until != std::numeric_limits<std::size_t>::max()) out.push_back({until, cell, -v});
  }
}

// A convex polygon from points (its hull; duplicates and collinear points
// dropped). False when it has no area.
bool set_polygon(Shape& s, std::span<const Vec2> pts) {
  std::array<Vec2, 16> p{};
  std::size_t n = std::min(pts.size(), p.size());
  std::copy(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(n), p.begin());
  std::sort(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(n),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  // Andrew's monotone chain.
  std::array<Vec2, 32> h{};
  std::size_t k = 0;
  const double tiny = 1e-12 * std::max(1.0, s.half * s.half);
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= tiny) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = n - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= tiny) --k;
    h[k++] = p[i];
  }
  if (k > 0) --k;  // the first point again
  if (k < 3 || k > s.v.size()) return false;
  s.nv = static_cast<int>(k);
  for (std::size_t i = 0; i < k; ++i) {
    s.v[i] = h[i];
    const Vec2 e = h[(i + 1) % k] - h[i];
    const double l = norm(e);
    s.nrm[i] = {e.y / l, -e.x / l};
    s.off[i] = dot(s.nrm[i], h[i]);
  }
  s.box = {h[0], h[0]};
  for (std::size_t i = 0; i < k; ++i) {
    s.box.min.x = std::min(s.box.min.x, h[i].x), s.box.min.y = std::min(s.box.min.y, h[i].y);
    s.box.max.x = std::max(s.box.max.x, h[i].x), s.box.max.y = std::max(s.box.max.y, h[i].y);
  }
  return true;
}

// Over terrain: segment i of path k (scale `sc`, null: the nominal size)
// as one shape per piece between its stations (the footprint), or a circle
// per station and a tangent polygon per piece (the disc).
void scaled_shapes(const TimedPath& p, std::size_t k, std::size_t i, const SensorScale* sc, bool disc, double half,
                   std::vector<Shape>& out) {
  Shape base;
  base.a = p.xy[i], base.b = p.xy[i + 1];
  const double len = norm(base.b - base.a);
  if (!(len > 1e-9)) return;
  base.d = (1.0 / len) * (base.b - base.a);
  base.n = {-base.d.y, base.d.x};
  base.phn = std::atan2(base.n.y, base.n.x);
  base.phd = std::atan2(base.d.y, base.d.x);
  base.disc = false;
  base.path = k, base.seg = i;
  std::array<double, 2> unit_t{0.0, 1.0}, unit_k{1.0, 1.0};
  const double* ts = sc ? sc->t.data() + sc->first[i] : unit_t.data();
  const double* ks = sc ? sc->k.data() + sc->first[i] : unit_k.data();
  const std::size_t m = sc ? sc->first[i + 1] - sc->first[i] : 2;
  auto station = [&](std::size_t j) { return base.a + (ts[j] * len) * base.d; };
  auto timed = [&](Shape& s, double u) {
    s.u0 = u;
    s.t_start = p.time_at(i, u);
  };
  const double e_box = disc ? 1.0 : std::numbers::sqrt2;
  // The shape's box, widened uniformly round its core a..b (the buckets read the margin back).
  auto box_round = [&](Shape& s, double h) {
    const double e = e_box * h;
    s.box = {{std::min(s.a.x, s.b.x) - e, std::min(s.a.y, s.b.y) - e}, {std::max(s.a.x, s.b.x) + e, std::max(s.a.y, s.b.y) + e}};
  };
  for (std::size_t j = 0; j < m; ++j) {
    const Vec2 c = station(j);
    const double r = half * ks[j];
    if (disc && r > 0.0 && !(j == 0 && i > 0 && !out.empty() && out.back().path == k && out.back().seg + 1 == i)) {
      Shape s = base;
      s.form = Shape::Form::circle;
      s.a = s.b = c;
      s.len = 0.0;
      s.half = r;
      timed(s, ts[j] * len);
      box_round(s, r);
      out.push_back(s);
    }
    if (j + 1 == m) break;
    const Vec2 c1 = station(j + 1);
    const double r1 = half * ks[j + 1], plen = (ts[j + 1] - ts[j]) * len;
    if (!(plen > 1e-9) || !(std::max(r, r1) > 0.0)) continue;
    Shape s = base;
    s.form = Shape::Form::polygon;
    s.a = c, s.b = c1, s.len = plen, s.half = std::max(r, r1);
    timed(s, ts[j] * len);
    std::array<Vec2, 8> pts{};
    std::size_t np = 0;
    if (disc) {
      const double sa = (r1 - r) / plen;
      if (std::fabs(sa) >= 1.0) continue;  // one disc holds the other
      const double ca = std::sqrt(1.0 - sa * sa);
      const Vec2 up = ca * base.n - sa * base.d, down = -ca * base.n - sa * base.d;
      pts = {c + r * down, c1 + r1 * down, c1 + r1 * up, c + r * up};
      np = 4;
    } else {
      for (const auto& [q, h] : {std::pair{c, r}, std::pair{c1, r1}})
        for (const double sd : {-1.0, 1.0})
          for (const double sn : {-1.0, 1.0}) pts[np++] = q + (sd * h) * base.d + (sn * h) * base.n;
    }
    if (!set_polygon(s, std::span<const Vec2>(pts.data(), np))) continue;
    box_round(s, s.half);
    out.push_back(s);
  }
}

std::vector<Shape> shapes_of(const std::vector<const TimedPath*>& paths, const DetectionModel& model,
                             const std::vector<SensorScale>& scales = {}) {
  if (model.kind == DetectionModel::Kind::inverse_cube)
    throw std::invalid_argument("the area evaluation needs the disc or footprint detection model");
  std::vector<Shape> shapes;
  const bool disc = model.kind == DetectionModel::Kind::disc;
  const double half = disc ? model.radius_m : 0.5 * model.width_m;
  if (!scales.empty()) {
    for (std::size_t k = 0; k < paths.size(); ++k) {
      const SensorScale* sc = scales[k].segments() == 0 ? nullptr : &scales[k];
      for (std::size_t i = 0; i < paths[k]->segments(); ++i) scaled_shapes(*paths[k], k, i, sc, disc, half, shapes);
    }
    std::stable_sort(shapes.begin(), shapes.end(), [](const Shape& x, const Shape& y) { return x.t_start < y.t_start; });
    return shapes;
  }
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const TimedPath& p = *paths[k];
    for (std::size_t i = 0; i < p.segments(); ++i) {
      Shape s;
      s.a = p.xy[i], s.b = p.xy[i + 1];
      s.len = norm(s.b - s.a);
      if (!(s.len > 1e-9)) continue;
      s.d = (1.0 / s.len) * (s.b - s.a);
      s.n = {-s.d.y, s.d.x};
      s.phn = std::atan2(s.n.y, s.n.x);
      s.phd = std::atan2(s.d.y, s.d.x);
      s.half = half;
      s.disc = disc;
      s.form = disc ? Shape::Form::capsule : Shape::Form::rectangle;
      s.path = k, s.seg = i;
      s.t_start = p.t[i];
      s.joined = !shapes.empty() && shapes.back().path == k && shapes.back().seg + 1 == i;
      const double e = disc ? half : half * std::numbers::sqrt2;
      s.box = {{std::min(s.a.x, s.b.x) - e, std::min(s.a.y, s.b.y) - e}, {std::max(s.a.x, s.b.x) + e, std::max(s.a.y, s.b.y) + e}};
      shapes.push_back(s);
    }
  }
  // Flight order (a fleet: by start time; ties by vehicle, then segment).
  std::stable_sort(shapes.begin(), shapes.end(), [](const Shape& x, const Shape& y) { return x.t_start < y.t_start; });
  return shapes;
}

// Contributions of every boundary piece and right cell edge, by shape order.
std::vector<Contribution> contributions(const ProbabilityGrid& g, const std::vector<Shape>& shapes) {
  std::vector<Contribution> out;
  if (shapes.empty() || g.rows == 0 || g.cols == 0) return out;
  const double c = g.cell_m;
  // Grid lines a billionth of a cell east and north of their place: no
  // sweep boundary of a pattern aligned with the grid lies on one.
  const Vec2 o{g.origin.x + 1.234567e-9 * c, g.origin.y + 1.234567e-9 * c};
  const double eps = 1e-9 * std::max(1.0, shapes.front().half);
  // Buckets of shapes by their boxes.
  Box2 all = shapes.front().box;
  for (const Shape& s : shapes) {
    all.min.x = std::min(all.min.x, s.box.min.x), all.min.y = std::min(all.min.y, s.box.min.y);
    all.max.x = std::max(all.max.x, s.box.max.x), all.max.y = std::max(all.max.y, s.box.max.y);
  }
  const double bsize = std::max({2.0 * shapes.front().half, all.width() / 1024.0, all.height() / 1024.0, 1e-3});
  const std::size_t bc = static_cast<std::size_t>(all.width() / bsize) + 1, br = static_cast<std::size_t>(all.height() / bsize) + 1;
  thread_local std::vector<std::vector<std::uint32_t>> bucket;
  for (auto& b : bucket) b.clear();
  if (bucket.size() < bc * br) bucket.resize(bc * br);
  auto range = [&](const Box2& b, std::size_t& c0, std::size_t& c1, std::size_t& r0, std::size_t& r1) {
    c0 = static_cast<std::size_t>(std::max(0.0, (b.min.x - all.min.x) / bsize));
    c1 = std::min(bc - 1, static_cast<std::size_t>(std::max(0.0, (b.max.x - all.min.x) / bsize)));
    r0 = static_cast<std::size_t>(std::max(0.0, (b.min.y - all.min.y) / bsize));
    r1 = std::min(br - 1, static_cast<std::size_t>(std::max(0.0, (b.max.y - all.min.y) / bsize)));
  };
  // A long diagonal segment's box holds many buckets it never reaches:
  // each bucket row takes the segment's own x-extent within it.
  for (std::size_t j = 0; j < shapes.size(); ++j) {
    const Shape& s = shapes[j];
    std::size_t c0, c1, r0, r1;
    range(s.box, c0, c1, r0, r1);
    const double e = s.box.max.x - std::max(s.a.x, s.b.x);
    for (std::size_t r = r0; r <= r1; ++r) {
      const double y0 = all.min.y + static_cast<double>(r) * bsize - e, y1 = y0 + bsize + 2.0 * e;
      double t0 = 0.0, t1 = 1.0;
      const double dy = s.b.y - s.a.y;
      if (std::fabs(dy) > 1e-12) {
        double ta = (y0 - s.a.y) / dy, tb = (y1 - s.a.y) / dy;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
        if (t0 > t1) continue;
      }
      const double xa = s.a.x + t0 * (s.b.x - s.a.x), xb = s.a.x + t1 * (s.b.x - s.a.x);
      Box2 rb{{std::min(xa, xb) - e, y0}, {std::max(xa, xb) + e, y1}};
      std::size_t cc0, cc1, rr0, rr1;
      range(rb, cc0, cc1, rr0, rr1);
      for (std::size_t cc = std::max(cc0, c0); cc <= std::min(cc1, c1); ++cc) bucket[r * bc + cc].push_back(static_cast<std::uint32_t>(j));
    }
  }
  std::vector<std::uint32_t> stamp(shapes.size(), 0), near;
  std::uint32_t gen = 0;
  thread_local std::vector<Cover> covers;
  thread_local std::vector<double> bps;
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  thread_local std::vector<Pieces> pieces;
  thread_local std::vector<Box2> boxes;
  pieces.resize(shapes.size());
  boxes.resize(shapes.size());
  for (std::size_t j = 0; j < shapes.size(); ++j) pieces[j] = pieces_of(shapes[j]), boxes[j] = shapes[j].box;
  for (std::size_t j = 0; j < shapes.size(); ++j) {
    for (std::size_t pi = 0; pi < static_cast<std::size_t>(pieces[j].n); ++pi) {
      // A joined capsule's back cap lies in the previous capsule: never on U's boundary.
      if (pi == 3 && shapes[j].form == Shape::Form::capsule && shapes[j].joined) continue;
      const Piece& pc = pieces[j].p[pi];
      // Shapes near the piece.
      Box2 pb;
      if (pc.arc) pb = {{pc.p.x - pc.r, pc.p.y - pc.r}, {pc.p.x + pc.r, pc.p.y + pc.r}};
      else {
        const Vec2 q = pc.at(pc.len);
        pb = {{std::min(pc.p.x, q.x), std::min(pc.p.y, q.y)}, {std::max(pc.p.x, q.x), std::max(pc.p.y, q.y)}};
      }
      if (pb.max.x < g.origin.x || pb.max.y < g.origin.y || pb.min.x > g.origin.x + c * static_cast<double>(g.cols) ||
          pb.min.y > g.origin.y + c * static_cast<double>(g.rows))
        continue;
      ++gen;
      near.clear();
      std::size_t c0, c1, r0, r1;
      range(pb, c0, c1, r0, r1);
      for (std::size_t r = r0; r <= r1; ++r)
        for (std::size_t cc = c0; cc <= c1; ++cc)
          for (const std::uint32_t k : bucket[r * bc + cc]) {
            if (k == j || stamp[k] == gen) continue;
            stamp[k] = gen;
            const Box2& kb = boxes[k];
            if (kb.max.x < pb.min.x - eps || kb.min.x > pb.max.x + eps || kb.max.y < pb.min.y - eps || kb.min.y > pb.max.y + eps)
              continue;
            near.push_back(k);
          }
      covers.clear();
      for (const std::uint32_t k : near) {
        const bool before = k < j;
        if (pc.arc) {
          arc_cover(pc, shapes[k], eps, k, before, covers);
        } else {
          double t0, t1;
          line_interval(shapes[k], pc.p, pc.dir, eps, t0, t1);
          t0 = std::max(t0, 0.0), t1 = std::min(t1, pc.len);
          if (t0 < t1) covers.push_back({t0, t1, k, before});
        }
        if (before) coincident_cover(pc, pieces[k], eps, k, covers);
      }
      const double end = pc.len;
      bps.assign({0.0, end});
      for (const Cover& cv : covers) bps.push_back(cv.t0), bps.push_back(cv.t1);
      std::sort(bps.begin(), bps.end());
      double run0 = 0.0, run1 = 0.0;
      std::size_t run_until = none;
      bool open = false;
      for (std::size_t i = 0; i + 1 < bps.size(); ++i) {
        const double a = bps[i], b = bps[i + 1];
        if (!(b > a)) continue;
        const double mid = 0.5 * (a + b);
        bool dropped = false;
        std::size_t until = none;
        for (const Cover& cv : covers) {
          if (mid <= cv.t0 || mid >= cv.t1) continue;
          if (cv.before) {
            dropped = true;
            break;
          }
          until = std::min(until, cv.order);
        }
        if (!dropped && open && until == run_until && a == run1) {
          run1 = b;
          continue;
        }
        if (open) integrate(pc, run0, run1, j, run_until, g, o, out);
        open = !dropped;
        run0 = a, run1 = b, run_until = until;
      }
      if (open) integrate(pc, run0, run1, j, run_until, g, o, out);
    }
  }
  // Right cell edges (vertical grid lines 1..cols) inside the sweep: each
  // shape adds the part of each line that no earlier shape covers.
  thread_local std::vector<std::vector<std::pair<double, double>>> lines;
  for (auto& l : lines) l.clear();
  if (lines.size() < g.cols + 1) lines.resize(g.cols + 1);
  thread_local std::vector<std::pair<double, double>> merged;
  for (std::size_t j = 0; j < shapes.size(); ++j) {
    const Shape& s = shapes[j];
    const double k0 = std::max(1.0, std::ceil((s.box.min.x - o.x) / c));
    const double k1 = std::min(static_cast<double>(g.cols), std::floor((s.box.max.x - o.x) / c));
    for (double kk = k0; kk <= k1; kk += 1.0) {
      const double X = o.x + kk * c;
      double t0, t1;
      line_interval(s, {X, 0.0}, {0.0, 1.0}, 0.0, t0, t1);
      t0 = std::max(t0, o.y), t1 = std::min(t1, o.y + c * static_cast<double>(g.rows));
      if (!(t0 < t1)) continue;
      auto& have = lines[static_cast<std::size_t>(kk)];
      const std::size_t col = static_cast<std::size_t>(kk) - 1;
      auto emit = [&](double y0, double y1) {
        for (double fr = std::max(0.0, std::floor((y0 - o.y) / c)); fr < static_cast<double>(g.rows) && o.y + fr * c < y1;
             fr += 1.0) {
          const double lo = std::max(y0, o.y + fr * c), hi = std::min(y1, o.y + (fr + 1.0) * c);
          const std::size_t cell = static_cast<std::size_t>(fr) * g.cols + col;
          if (hi > lo && g.mass[cell] > 0.0) out.push_back({j, cell, c * (hi - lo)});
        }
      };
      // The parts of [t0, t1] no earlier shape covers, then the union.
      double from = t0;
      for (const auto& iv : have) {
        if (iv.second <= from) continue;
        if (iv.first >= t1) break;
        if (iv.first > from) emit(from, iv.first);
        from = std::max(from, iv.second);
      }
      if (from < t1) emit(from, t1);
      have.insert(std::lower_bound(have.begin(), have.end(), std::make_pair(t0, t1)), {t0, t1});
      merged.clear();
      for (const auto& iv : have) {
        if (!merged.empty() && iv.first <= merged.back().second) merged.back().second = std::max(merged.back().second, iv.second);
        else merged.push_back(iv);
      }
      have.swap(merged);
    }
  }
  return out;
}

// Per cell, the mean of 1 - (1 - pd)^n over its 5 x 5 sub-cell centres
// that the sensor sees, n their passes (the point model's).
// Over terrain (`scales` not empty) the passes are those of the centre
// evaluation at the true size (segment_sensing.hpp), with occlusion only
// those in sight; the mean is then over the sub-cell centres the sensor
// passes over, a centre the terrain hides from every pass adding 0.
std::vector<double> pass_weights(const ProbabilityGrid& g, const std::vector<const TimedPath*>& paths,
                                 const std::vector<Shape>& shapes, const DetectionModel& model,
                                 const std::vector<std::size_t>& cells, const std::vector<SensorScale>& scales,
                                 bool occlude) {
  const double c = g.cell_m, miss = 1.0 - model.pd, gap = model.pass_gap_m();
  // Shapes near each cell, in flight order.
  std::vector<std::pair<std::size_t, std::uint32_t>> pairs;
  std::vector<char> want(g.mass.size(), 0);
  for (const std::size_t k : cells) want[k] = 1;
  for (std::size_t j = 0; j < shapes.size(); ++j) {
    const Shape& s = shapes[j];
    const bool round = s.form == Shape::Form::capsule || s.form == Shape::Form::circle;
    const double reach = (round ? 1.0 : std::numbers::sqrt2) * s.half + 0.5 * c * std::numbers::sqrt2;
    const double r0 = std::max(0.0, std::floor((s.box.min.y - 0.5 * c - g.origin.y) / c));
    const double r1 = std::min(static_cast<double>(g.rows) - 1.0, std::floor((s.box.max.y + 0.5 * c - g.origin.y) / c));
    for (double fr = r0; fr <= r1; fr += 1.0) {
      const double yc = g.origin.y + (fr + 0.5) * c;
      double t0 = 0.0, t1 = 1.0;
      const double dy = s.b.y - s.a.y;
      if (std::fabs(dy) > 1e-12) {
        double ta = (yc - reach - s.a.y) / dy, tb = (yc + reach - s.a.y) / dy;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta), t1 = std::min(t1, tb);
        if (t0 > t1) continue;
      } else if (std::fabs(yc - s.a.y) > reach) {
        continue;
      }
      const double xa = s.a.x + t0 * (s.b.x - s.a.x), xb = s.a.x + t1 * (s.b.x - s.a.x);
      const double c0 = std::max(0.0, std::floor((std::min(xa, xb) - reach - g.origin.x) / c));
      const double c1 = std::min(static_cast<double>(g.cols) - 1.0, std::floor((std::max(xa, xb) + reach - g.origin.x) / c));
      for (double fc = c0; fc <= c1; fc += 1.0) {
        const std::size_t k = static_cast<std::size_t>(fr) * g.cols + static_cast<std::size_t>(fc);
        if (want[k]) pairs.push_back({k, static_cast<std::uint32_t>(j)});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<double> weight(g.mass.size(), model.pd);
  std::vector<double> last(paths.size());
  std::vector<std::size_t> last_seg(paths.size());
  std::vector<char> in_sight(paths.size());
  constexpr std::size_t no_seg = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < pairs.size() && !scales.empty();) {
    std::size_t e = i;
    while (e < pairs.size() && pairs[e].first == pairs[i].first) ++e;
    const std::size_t k = pairs[i].first;
    const double ox = g.origin.x + static_cast<double>(k % g.cols) * c, oy = g.origin.y + static_cast<double>(k / g.cols) * c;
    double sum = 0.0;
    int in_sweep = 0;
    for (int sy = 0; sy < 5; ++sy)
      for (int sx = 0; sx < 5; ++sx) {
        const Vec2 p{ox + (sx + 0.5) * c / 5.0, oy + (sy + 0.5) * c / 5.0};
        std::fill(last.begin(), last.end(), -std::numeric_limits<double>::infinity());
        std::fill(last_seg.begin(), last_seg.end(), no_seg);
        std::fill(in_sight.begin(), in_sight.end(), 0);
        int n = 0;
        bool inside_any = false;
        for (std::size_t q = i; q < e; ++q) {
          const Shape& s = shapes[pairs[q].second];
          if (last_seg[s.path] == s.seg) continue;  // its segment's other pieces: done
          last_seg[s.path] = s.seg;
          const TimedPath& path = *paths[s.path];
          const SensorScale* sc = scales[s.path].segments() == 0 ? nullptr : &scales[s.path];
          const Segment2 sg = segment(path, s.seg);
          double lo, hi;
          if (!(sc ? scaled_interval(sg, p, model, *sc, s.seg, lo, hi) : inside_interval(sg, p, model, lo, hi))) continue;
          inside_any = true;
          const double g_lo = path.s[s.seg] + lo, g_hi = path.s[s.seg] + hi;
          const bool same = g_lo <= last[s.path] + gap;
          last[s.path] = same ? std::max(last[s.path], g_hi) : g_hi;
          if (!same) in_sight[s.path] = 0;
          if (!occlude) {
            if (!same) ++n;
            continue;
          }
          // A pass counts once, if the terrain leaves the point in sight at some moment of it.
          if (in_sight[s.path] || !visible_stretch(path, s.seg, sg, p, *model.terrain, lo, hi)) continue;
          in_sight[s.path] = 1;
          ++n;
        }
        if (inside_any) ++in_sweep;
        if (n > 0) sum += 1.0 - std::pow(miss, n);
      }
    if (in_sweep > 0) weight[k] = sum / in_sweep;
    i = e;
  }
  for (std::size_t i = 0; i < pairs.size() && scales.empty();) {
    std::size_t e = i;
    while (e < pairs.size() && pairs[e].first == pairs[i].first) ++e;
    const std::size_t k = pairs[i].first;
    const double ox = g.origin.x + static_cast<double>(k % g.cols) * c, oy = g.origin.y + static_cast<double>(k / g.cols) * c;
    double sum = 0.0;
    int seen = 0;
    for (int sy = 0; sy < 5; ++sy)
      for (int sx = 0; sx < 5; ++sx) {
        const Vec2 p{ox + (sx + 0.5) * c / 5.0, oy + (sy + 0.5) * c / 5.0};
        std::fill(last.begin(), last.end(), -std::numeric_limits<double>::infinity());
        int n = 0;
        for (std::size_t q = i; q < e; ++q) {
          const Shape& s = shapes[pairs[q].second];
          const Vec2 v = p - s.a;
          const double u = dot(v, s.d), x = dot(v, s.n);
          double lo, hi;
          if (s.disc) {
            const double uc = std::clamp(u, 0.0, s.len);
            if ((u - uc) * (u - uc) + x * x > s.half * s.half) continue;
            const double hh = std::sqrt(std::max(0.0, s.half * s.half - x * x));
            lo = std::clamp(u - hh, 0.0, s.len), hi = std::clamp(u + hh, 0.0, s.len);
          } else {
            if (std::fabs(x) > s.half || u < -s.half || u > s.len + s.half) continue;
            lo = std::clamp(u - s.half, 0.0, s.len), hi = std::clamp(u + s.half, 0.0, s.len);
          }
          const TimedPath& path = *paths[s.path];
          const double g_lo = path.s[s.seg] + lo, g_hi = path.s[s.seg] + hi;
          if (g_lo <= last[s.path] + gap) {
            last[s.path] = std::max(last[s.path], g_hi);
            continue;
          }
          last[s.path] = g_hi;
          ++n;
        }
        if (n > 0) sum += 1.0 - std::pow(miss, n), ++seen;
      }
    if (seen > 0) weight[k] = sum / seen;
    i = e;
  }
  return weight;
}

}  // namespace

std::vector<double> swept_share(const ProbabilityGrid& grid, const std::vector<const TimedPath*>& paths,
                                const DetectionModel& model) {
  std::vector<double> share(grid.mass.size(), 0.0);
  const std::vector<Shape> shapes = shapes_of(paths, model, path_scales(paths, model));
  for (const Contribution& c : contributions(grid, shapes)) share[c.cell] += c.area;
  const double a = grid.cell_m * grid.cell_m;
  for (double& s : share) s /= a;
  return share;
}

SearchFigures evaluate_search_area(const ProbabilityGrid& grid, const TimedPath& path, const DetectionModel& model,
                                   double poa, std::size_t curve_points) {
  return evaluate_search_area(grid, std::vector<const TimedPath*>{&path}, model, poa, curve_points);
}

SearchFigures evaluate_search_area(const ProbabilityGrid& grid, const std::vector<const TimedPath*>& paths,
                                   const DetectionModel& model, double poa, std::size_t curve_points,
                                   const std::vector<char>* counted, const PosMarks& marks) {
  SearchFigures out;
  const std::vector<SensorScale> scales = path_scales(paths, model);
  const bool occlude = model.occlusion && model.terrain && !model.terrain->flat();
  const std::vector<Shape> shapes = shapes_of(paths, model, scales);
  std::vector<Contribution> con = contributions(grid, shapes);
  // Net area each shape adds to each cell.
  {  // by order (counting), then by cell within each order
    std::vector<std::size_t> start(shapes.size() + 1, 0);
    for (const Contribution& c : con) ++start[c.order + 1];
    for (std::size_t i = 0; i < shapes.size(); ++i) start[i + 1] += start[i];
    thread_local std::vector<Contribution> by;
    by.resize(con.size());
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (const Contribution& c : con) by[fill[c.order]++] = c;
    for (std::size_t i = 0; i < shapes.size(); ++i)
      std::sort(by.begin() + static_cast<std::ptrdiff_t>(start[i]), by.begin() + static_cast<std::ptrdiff_t>(start[i + 1]),
                [](const Contribution& a, const Contribution& b) { return a.cell < b.cell; });
    con.swap(by);
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < con.size();) {
    Contribution sum = con[i];
    std::size_t e = i + 1;
    for (; e < con.size() && con[e].order == sum.order && con[e].cell == sum.cell; ++e) sum.area += con[e].area;
    if (sum.area != 0.0) con[kept++] = sum;
    i = e;
  }
  con.resize(kept);
  std::vector<double> weight;
  if (model.pd < 1.0 || occlude) {
    std::vector<std::size_t> cells;
    for (const Contribution& c : con) cells.push_back(c.cell);
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    weight = pass_weights(grid, paths, shapes, model, cells, scales, occlude);
  }
  struct Ev {
    double t, s, value;
  };
  std::vector<Ev> events;
  events.reserve(con.size());
  const double area = grid.cell_m * grid.cell_m;
  for (const Contribution& c : con) {
    const Shape& s = shapes[c.order];
    const TimedPath& p = *paths[s.path];
    const Vec2 centre = grid.centre(c.cell / grid.cols, c.cell % grid.cols);
    // Timed when the segment (the piece) reaches the cell.
    const double lead = s.half + 0.5 * grid.cell_m * std::numbers::sqrt2;
    const double along = s.u0 + std::clamp(dot(centre - s.a, s.d) - lead, 0.0, s.len);
    const double w = weight.empty() ? 1.0 : weight[c.cell];
    const double value = grid.mass[c.cell] * w * c.area / area;
    // Outside the searchable area: reported apart, never in pos.
    if (counted && !(*counted)[c.cell]) {
      out.pos_outside += value;
      continue;
    }
    events.push_back({p.time_at(s.seg, along), p.s[s.seg] + along, value});
  }
  std::stable_sort(events.begin(), events.end(), [](const Ev& a, const Ev& b) { return a.t < b.t; });
  fill_event_figures(out, events, paths, poa, curve_points, !shapes.empty(), marks);
  return out;
}

}  // namespace sarbench
