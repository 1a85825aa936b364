#include "core/flight/fixed_wing_path.hpp"

#include <algorithm>
#include <cmath>

#include "core/kinematics/fixed_wing_limits.hpp"

namespace sarbench {

namespace {

// Consecutive duplicates dropped; `seg` receives, per kept segment, the
// index of the original segment it continues.
std::vector<Vec3> distinct(const std::vector<Vec3>& w, std::vector<std::size_t>& seg) {
  std::vector<Vec3> out;
  seg.clear();
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!out.empty() && norm(xy(w[i]) - xy(out.back())) <= 1e-9) continue;
    if (!out.empty()) seg.push_back(i - 1);
    out.push_back(w[i]);
  }
  return out;
}

bool flag(const std::vector<bool>& search, std::size_t i) { return i < search.size() && search[i]; }

}  // namespace

std::vector<Pose2> waypoint_poses(const std::vector<Vec3>& w, const std::vector<bool>& search) {
  std::vector<Pose2> out(w.size());
  const std::size_t n = w.size();
  for (std::size_t i = 0; i < n; ++i) {
    out[i].p = xy(w[i]);
    if (n < 2) continue;
    const bool track_ends_here = i > 0 && flag(search, i - 1) && !flag(search, i);
    const std::size_t from = (i + 1 == n || track_ends_here) ? i - 1 : i;
    out[i].heading = heading_of(xy(w[from + 1]) - xy(w[from]));
  }
  return out;
}

FixedWingPath fly_turns(const std::vector<Vec3>& waypoints, const std::vector<bool>& search, double radius,
                        std::optional<double> first_heading) {
  FixedWingPath out;
  std::vector<std::size_t> seg;
  const std::vector<Vec3> w = distinct(waypoints, seg);
  if (w.empty()) return out;
  std::vector<bool> kept_search;
  if (!search.empty())
    for (std::size_t s : seg) kept_search.push_back(flag(search, s));
  std::vector<Pose2> poses = waypoint_poses(w, kept_search);
  if (first_heading) poses.front().heading = *first_heading;
  const double step = arc_sample_step_m(radius);
  out.points.push_back(w.front());
  std::vector<Vec2> samples;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    FlownLeg leg{poses[i], poses[i + 1], shortest_dubins(poses[i], poses[i + 1], radius)};
    samples.clear();
    sample_dubins(leg.from, leg.path, step, samples);
    // Heights change linearly along the leg (patterns fly at one height).
    const double total = leg.path.total();
    double along = 0.0;
    Vec2 last = leg.from.p;
    for (const Vec2& p : samples) {
      along += norm(p - last), last = p;
      const double k = total > 0.0 ? std::min(1.0, along / total) : 1.0;
      out.points.push_back({p.x, p.y, w[i].z + k * (w[i + 1].z - w[i].z)});
      if (!search.empty()) out.search.push_back(kept_search[i]);
    }
    out.points.back().z = w[i + 1].z;
    for (int k = 0; k < 3; ++k)
      if (leg.path.word[k] != DubinsPiece::straight && leg.path.length[k] > 1e-9) {
        ++out.turns;
        break;
      }
    out.legs.push_back(leg);
  }
  return out;
}

namespace {

// A plain boustrophedon's tracks: (start, end) per track, or empty.
std::vector<std::pair<Vec3, Vec3>> plain_tracks(const std::vector<Vec3>& w, const std::vector<bool>& search) {
  std::vector<std::pair<Vec3, Vec3>> tracks;
  if (w.size() < 4 || w.size() % 2 != 0 || search.size() != w.size() - 1) return {};
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    if (search[i] != (i % 2 == 0)) return {};
  for (std::size_t i = 0; i + 1 < w.size(); i += 2) {
    if (w[i].z != w.front().z || w[i + 1].z != w.front().z) return {};
    if (norm(xy(w[i + 1]) - xy(w[i])) <= 1e-9) return {};
    tracks.emplace_back(w[i], w[i + 1]);
  }
  // Parallel tracks: every direction within 1e-9 of the first's line.
  const Vec2 d0 = xy(tracks.front().second) - xy(tracks.front().first);
  const Vec2 u = (1.0 / norm(d0)) * d0;
  for (const auto& [a, b] : tracks) {
    const Vec2 d = xy(b) - xy(a);
    if (std::fabs(u.x * d.y - u.y * d.x) > 1e-9 * norm(d)) return {};
  }
  return tracks;
}

double offset_across(Vec2 u, Vec3 p) { return -u.y * p.x + u.x * p.y; }

// The order and senses of the k-pass skip order over n tracks: the track
// indices in flight order.
std::vector<std::size_t> skip_sequence(std::size_t n, std::size_t k) {
  std::vector<std::size_t> order;
  for (std::size_t pass = 0; pass < k; ++pass) {
    std::vector<std::size_t> these;
    for (std::size_t i = pass; i < n; i += k) these.push_back(i);
    if (pass % 2 == 1) std::reverse(these.begin(), these.end());
    order.insert(order.end(), these.begin(), these.end());
  }
  return order;
}

}  // namespace

TrackedWaypoints skip_ordered(const std::vector<Vec3>& waypoints, const std::vector<bool>& search, double radius) {
  TrackedWaypoints plain{waypoints, search, 1};
  const std::vector<std::pair<Vec3, Vec3>> tracks = plain_tracks(waypoints, search);
  if (tracks.size() < 3) return plain;
  const Vec2 d0 = xy(tracks.front().second) - xy(tracks.front().first);
  const Vec2 u = (1.0 / norm(d0)) * d0;
  // The tracks by their offset across, as the boustrophedon laid them.
  std::vector<std::size_t> by_offset(tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) by_offset[i] = i;
  // Ordered from the plan's first track's side, so every order starts there.
  const double sense = offset_across(u, tracks.front().first) <= offset_across(u, tracks.back().first) ? 1.0 : -1.0;
  std::stable_sort(by_offset.begin(), by_offset.end(), [&](std::size_t a, std::size_t b) {
    return sense * offset_across(u, tracks[a].first) < sense * offset_across(u, tracks[b].first);
  });
  double min_gap = 1e300;
  for (std::size_t i = 1; i < by_offset.size(); ++i)
    min_gap = std::min(min_gap, sense * (offset_across(u, tracks[by_offset[i]].first) -
                                         offset_across(u, tracks[by_offset[i - 1]].first)));
  if (!(min_gap > 1e-9) || !(min_gap < 2.0 * radius)) return plain;

  // Turning length of an order: the Dubins connections between track poses.
  auto turning = [&](const std::vector<Vec3>& w) {
    double len = 0.0;
    for (std::size_t i = 1; i + 2 < w.size(); i += 2) {
      const Pose2 a{xy(w[i]), heading_of(xy(w[i]) - xy(w[i - 1]))};
      const Pose2 b{xy(w[i + 1]), heading_of(xy(w[i + 2]) - xy(w[i + 1]))};
      len += shortest_dubins(a, b, radius).total();
    }
    return len;
  };
  double best_len = turning(waypoints);
  TrackedWaypoints best = plain;
  const std::size_t max_k = std::min<std::size_t>(tracks.size(), 2 + static_cast<std::size_t>(std::ceil(2.0 * radius / min_gap)));
  for (std::size_t k = 2; k <= max_k; ++k) {
    const std::vector<std::size_t> order = skip_sequence(tracks.size(), k);
    std::vector<Vec3> w;
    w.reserve(waypoints.size());
    // The plan's first track first, in its own sense; then each the other way.
    bool along = true;
    const bool plan_first_along = dot(xy(tracks[by_offset.front()].second) - xy(tracks[by_offset.front()].first), u) > 0.0;
    for (std::size_t j : order) {
      const auto& [a, b] = tracks[by_offset[j]];
      const bool ab_along = dot(xy(b) - xy(a), u) > 0.0;
      const bool want_along = along == plan_first_along;
      if (ab_along == want_along) w.push_back(a), w.push_back(b);
      else w.push_back(b), w.push_back(a);
      along = !along;
    }
    const double len = turning(w);
    if (len < best_len - 1e-9) {
      best_len = len;
      best.waypoints = std::move(w);
      best.search.assign(best.waypoints.size() - 1, false);
      for (std::size_t i = 0; i < best.search.size(); i += 2) best.search[i] = true;
      best.skip = static_cast<int>(k);
    }
  }
  return best;
}

}  // namespace sarbench
