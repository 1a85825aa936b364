#include "core/kinematics/dubins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sarbench {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wrap(double a) {
  a = std::fmod(a, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a >= kTwoPi ? 0.0 : a;
}

using P = DubinsPiece;

// One word in the normalised frame (start at the origin, goal at (d, 0),
// radius 1): alpha and beta are the start and goal headings there. The
// piece lengths (in radii), or false when the word does not exist.
struct Word {
  std::array<P, 3> pieces;
  bool valid = false;
  std::array<double, 3> t{};
};

Word lsl(double d, double a, double b) {
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double p2 = 2.0 + d * d - 2.0 * std::cos(a - b) + 2.0 * d * (sa - sb);
  if (p2 < 0.0) return {{P::left, P::straight, P::left}};
  const double th = std::atan2(cb - ca, d + sa - sb);
  return {{P::left, P::straight, P::left}, true, {wrap(th - a), std::sqrt(p2), wrap(b - th)}};
}

Word rsr(double d, double a, double b) {
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double p2 = 2.0 + d * d - 2.0 * std::cos(a - b) + 2.0 * d * (sb - sa);
  if (p2 < 0.0) return {{P::right, P::straight, P::right}};
  const double th = std::atan2(ca - cb, d - sa + sb);
  return {{P::right, P::straight, P::right}, true, {wrap(a - th), std::sqrt(p2), wrap(th - b)}};
}

Word lsr(double d, double a, double b) {
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double p2 = -2.0 + d * d + 2.0 * std::cos(a - b) + 2.0 * d * (sa + sb);
  if (p2 < 0.0) return {{P::left, P::straight, P::right}};
  const double p = std::sqrt(p2);
  const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
  return {{P::left, P::straight, P::right}, true, {wrap(th - a), p, wrap(th - b)}};
}

Word rsl(double d, double a, double b) {
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double p2 = -2.0 + d * d + 2.0 * std::cos(a - b) - 2.0 * d * (sa + sb);
  if (p2 < 0.0) return {{P::right, P::straight, P::left}};
  const double p = std::sqrt(p2);
  const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
  return {{P::right, P::straight, P::left}, true, {wrap(a - th), p, wrap(b - th)}};
}

Word rlr(double d, double a, double b) {
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double c = (6.0 - d * d + 2.0 * std::cos(a - b) + 2.0 * d * (sa - sb)) / 8.0;
  if (std::fabs(c) > 1.0) return {{P::right, P::left, P::right}};
  const double p = wrap(kTwoPi - std::acos(c));
  const double t = wrap(a - std::atan2(ca - cb, d - sa + sb) + 0.5 * p);
  return {{P::right, P::left, P::right}, true, {t, p, wrap(a - b - t + p)}};
}

Word lrl(double d, double a, double b) {
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double c = (6.0 - d * d + 2.0 * std::cos(a - b) + 2.0 * d * (sb - sa)) / 8.0;
  if (std::fabs(c) > 1.0) return {{P::left, P::right, P::left}};
  const double p = wrap(kTwoPi - std::acos(c));
  const double t = wrap(-a - std::atan2(ca - cb, d + sa - sb) + 0.5 * p);
  return {{P::left, P::right, P::left}, true, {t, p, wrap(b - a - t + p)}};
}

// The pose after flying `s` metres of one piece from `q`.
Pose2 advance(Pose2 q, P piece, double s, double r) {
  switch (piece) {
    case P::straight:
      return {{q.p.x + s * std::cos(q.heading), q.p.y + s * std::sin(q.heading)}, q.heading};
    case P::left: {
      const double h = q.heading + s / r;
      return {{q.p.x + r * (std::sin(h) - std::sin(q.heading)), q.p.y - r * (std::cos(h) - std::cos(q.heading))}, h};
    }
    case P::right: {
      const double h = q.heading - s / r;
      return {{q.p.x - r * (std::sin(h) - std::sin(q.heading)), q.p.y + r * (std::cos(h) - std::cos(q.heading))}, h};
    }
  }
  return q;
}

}  // namespace

DubinsPath shortest_dubins(Pose2 from, Pose2 to, double radius) {
  const Vec2 delta = to.p - from.p;
  const double d = norm(delta) / radius;
  const double phi = d > 0.0 ? std::atan2(delta.y, delta.x) : 0.0;
  const double a = wrap(from.heading - phi), b = wrap(to.heading - phi);
  DubinsPath best;
  best.radius = radius;
  double best_len = std::numeric_limits<double>::infinity();
  for (const Word& w : {lsl(d, a, b), rsr(d, a, b), lsr(d, a, b), rsl(d, a, b), rlr(d, a, b), lrl(d, a, b)}) {
    if (!w.valid) continue;
    const double len = w.t[0] + w.t[1] + w.t[2];
    if (len < best_len) {
      best_len = len;
      best.word = w.pieces;
      best.length = {w.t[0] * radius, w.t[1] * radius, w.t[2] * radius};
    }
  }
  return best;
}

Pose2 dubins_pose_at(Pose2 from, const DubinsPath& path, double along) {
  Pose2 q = from;
  for (int i = 0; i < 3; ++i) {
    const double s = std::clamp(along, 0.0, path.length[i]);
    q = advance(q, path.word[i], s, path.radius);
    along -= path.length[i];
    if (along <= 0.0) break;
  }
  return q;
}

void sample_dubins(Pose2 from, const DubinsPath& path, double max_step, std::vector<Vec2>& out) {
  Pose2 q = from;
  Vec2 last = from.p;
  auto put = [&](Vec2 p) {
    if (norm(p - last) > 1e-9) out.push_back(p), last = p;
  };
  for (int i = 0; i < 3; ++i) {
    const double len = path.length[i];
    if (!(len > 0.0)) continue;
    if (path.word[i] == P::straight) {
      q = advance(q, P::straight, len, path.radius);
      put(q.p);
      continue;
    }
    const int steps = std::max(1, static_cast<int>(std::ceil(len / max_step - 1e-12)));
    const Pose2 start = q;
    for (int k = 1; k <= steps; ++k) put(advance(start, path.word[i], len * k / steps, path.radius).p);
    q = advance(start, path.word[i], len, path.radius);
  }
}

}  // namespace sarbench
