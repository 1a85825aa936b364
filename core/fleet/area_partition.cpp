#include "core/fleet/area_partition.hpp"

#include <algorithm>
#include <numbers>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/coverage/swaths.hpp"

namespace sarbench {

AcrossAreaProfile::AcrossAreaProfile(const std::vector<Region>& parts, double direction_deg) {
  const TrackFrame frame = TrackFrame::at_angle(direction_deg);
  lo_ = std::numeric_limits<double>::infinity();
  hi_ = -lo_;
  auto add = [&](const Ring& ring) {
    std::vector<Vec2> r;
    r.reserve(ring.size());
    for (const Vec2& p : ring) {
      r.push_back({dot(p, frame.along), dot(p, frame.across)});
      lo_ = std::min(lo_, r.back().y);
      hi_ = std::max(hi_, r.back().y);
    }
    rings_.push_back(std::move(r));
  };
  for (const Region& part : parts) {
    add(part.outer());
    for (const Ring& h : part.holes()) add(h);
  }
  if (rings_.empty()) throw std::invalid_argument("nothing to partition");
  total_ = area_below(hi_ + 1.0);
}

double AcrossAreaProfile::area_below(double c) const {
  // Sutherland-Hodgman against the half-plane v <= c, the clipped ring's
  // shoelace accumulated as its vertices come (a clipped simple ring may
  // run along the cut line both ways; those edges add no area).
  double twice = 0.0;
  for (const std::vector<Vec2>& ring : rings_) {
    bool started = false;
    Vec2 first{}, prev{};
    auto emit = [&](Vec2 p) {
      if (!started) first = p, started = true;
      else twice += prev.x * p.y - p.x * prev.y;
      prev = p;
    };
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
      const Vec2 a = ring[i], b = ring[(i + 1) % n];
      const bool a_in = a.y <= c, b_in = b.y <= c;
      if (a_in) emit(a);
      if (a_in != b_in) {
        const double k = (c - a.y) / (b.y - a.y);
        emit({a.x + k * (b.x - a.x), c});
      }
    }
    if (started) twice += prev.x * first.y - first.x * prev.y;
  }
  return 0.5 * twice;
}

double AcrossAreaProfile::cut_for_area(double area) const {
  double lo = lo_, hi = hi_;
  const double eps = 1e-9 * std::max(1.0, hi_ - lo_);
  while (hi - lo > eps) {
    const double mid = 0.5 * (lo + hi);
    if (area_below(mid) < area) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

double Partition::makespan_s() const {
  return times_s.empty() ? 0.0 : *std::max_element(times_s.begin(), times_s.end());
}

namespace {

// The strip between two cut lines, as a world-frame rectangle reaching past
// the area along the legs.
Ring slab(const TrackFrame& frame, double u0, double u1, double v0, double v1) {
  return {frame.point(u0, v0), frame.point(u1, v0), frame.point(u1, v1), frame.point(u0, v1)};
}

// A part as a pattern's search area: its pieces searchable, the area's
// no-fly zones kept, and as the region the pieces' bounding rectangle in
// the sweep frame (what patterns take their extent and default direction
// from).
SearchArea part_area(const SearchArea& area, const TrackFrame& frame, std::vector<Region> pieces) {
  SearchArea a;
  a.no_fly = area.no_fly;
  a.no_fly_margin_m = area.no_fly_margin_m;
  a.keep_out = area.keep_out;
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0;
  for (const Region& r : pieces) {
    a.searchable_area_m2 += r.area();
    for (const Vec2& p : r.outer()) {
      const double u = dot(p, frame.along), v = dot(p, frame.across);
      u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    }
  }
  a.region = Region(slab(frame, u0, u1, v0, v1));
  a.searchable = std::move(pieces);
  return a;
}

// Boost.Geometry (1.74) computes the points where a cut crosses the area's
// boundary on a rescaled integer grid: they come back up to ~1e-7 of the
// extent off the line and the edge, and not the same for the parts on
// either side. Each is put back exactly where the cut line meets the
// area's edge (computed the same way for both neighbours, so shared edges
// match bit for bit); original vertices come back exact.
class CutSnapper {
 public:
  CutSnapper(const std::vector<Region>& area, const TrackFrame& frame, double extent)
      : frame_(frame), tol_(1e-5 * extent) {
    for (const Region& r : area) {
      add(r.outer());
      for (const Ring& h : r.holes()) add(h);
    }
  }

  Vec2 snap(Vec2 p, double cut_lo, double cut_hi) const {
    for (const auto& [a, b] : edges_)
      if (norm(p - a) <= tol_) return a;
    const double v = dot(p, frame_.across);
    const double c = std::abs(v - cut_lo) <= std::abs(v - cut_hi) ? cut_lo : cut_hi;
    if (std::abs(v - c) > tol_) return p;
    const std::pair<Vec2, Vec2>* best = nullptr;
    double best_d = tol_;
    for (const auto& e : edges_) {
      const double d = segment_distance(p, e.first, e.second);
      if (d <= best_d) best_d = d, best = &e;
    }
    if (best == nullptr) return p;
    const double va = dot(best->first, frame_.across), vb = dot(best->second, frame_.across);
    if (va == vb) return p;  // the edge runs along the cut
    const double k = std::clamp((c - va) / (vb - va), 0.0, 1.0);
    return best->first + k * (best->second - best->first);
  }

 private:
  static double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double len2 = dot(d, d);
    const double t = len2 > 0.0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    return norm(p - (a + t * d));
  }
  void add(const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) edges_.push_back({ring[i], ring[(i + 1) % ring.size()]});
  }
  TrackFrame frame_;
  double tol_;
  std::vector<std::pair<Vec2, Vec2>> edges_;
};

Ring snapped(const Ring& ring, const CutSnapper& snapper, double cut_lo, double cut_hi) {
  Ring out;
  for (const Vec2& p : ring) {
    const Vec2 q = snapper.snap(p, cut_lo, cut_hi);
    if (out.empty() || !(out.back() == q)) out.push_back(q);
  }
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

}  // namespace

Partition partition_by_shares(const SearchArea& area, double direction_deg, const std::vector<double>& shares_m2) {
  if (shares_m2.empty()) throw std::invalid_argument("a fleet needs at least one vehicle");
  Partition p;
  p.direction_deg = direction_deg;
  p.shares_m2 = shares_m2;
  if (shares_m2.size() == 1) {
    p.parts = {area};
    return p;
  }
  const TrackFrame frame = TrackFrame::at_angle(direction_deg);
  const AcrossAreaProfile profile(area.searchable, direction_deg);
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0;
  for (const Region& r : area.searchable)
    for (const Vec2& q : r.outer()) u0 = std::min(u0, dot(q, frame.along)), u1 = std::max(u1, dot(q, frame.along));
  const double margin = 1.0 + 1e-3 * (u1 - u0 + profile.max_across() - profile.min_across());
  u0 -= margin, u1 += margin;
  const CutSnapper snapper(area.searchable, frame, u1 - u0 + profile.max_across() - profile.min_across());
  double below = 0.0;
  for (std::size_t k = 0; k + 1 < shares_m2.size(); ++k) {
    below += shares_m2[k];
    p.cuts.push_back(profile.cut_for_area(below));
  }
  for (std::size_t k = 0; k < shares_m2.size(); ++k) {
    const double v0 = k == 0 ? profile.min_across() - margin : p.cuts[k - 1];
    const double v1 = k + 1 == shares_m2.size() ? profile.max_across() + margin : p.cuts[k];
    std::vector<Region> pieces;
    for (const Region& r : clip_parts(area.searchable, slab(frame, u0, u1, v0, v1))) {
      std::vector<Ring> holes;
      for (const Ring& h : r.holes()) holes.push_back(snapped(h, snapper, v0, v1));
      try {
        pieces.emplace_back(snapped(r.outer(), snapper, v0, v1), std::move(holes));
      } catch (const std::invalid_argument&) {
        // a sliver that snapping collapsed: nothing there
      }
    }
    if (pieces.empty()) throw std::invalid_argument("a fleet part is empty (too many vehicles for the area)");
    p.parts.push_back(part_area(area, frame, std::move(pieces)));
  }
  return p;
}

Partition strips_partition(const SearchArea& area, std::size_t n, double direction_deg) {
  if (n < 1) throw std::invalid_argument("a fleet needs at least one vehicle");
  return partition_by_shares(area, direction_deg, std::vector<double>(n, area.searchable_area_m2 / static_cast<double>(n)));
}

Partition balanced_partition(const SearchArea& area, std::size_t n, double direction_deg, const PartTimer& timer,
                             const BalanceOptions& options) {
  if (n < 1) throw std::invalid_argument("a fleet needs at least one vehicle");
  const double total = area.searchable_area_m2;
  std::size_t calls = 0;
  // A candidate the pattern cannot fly (a part too narrow, a waypoint no
  // transit reaches) counts as infinitely slow; the strips start must fly.
  auto evaluate = [&](const std::vector<double>& shares, bool start) {
    Partition p;
    try {
      p = partition_by_shares(area, direction_deg, shares);
    } catch (const std::invalid_argument&) {
      if (start) throw;
      p.shares_m2 = shares;
      p.times_s.assign(shares.size(), std::numeric_limits<double>::infinity());
      return p;
    }
    for (std::size_t k = 0; k < p.parts.size(); ++k) {
      try {
        p.times_s.push_back(timer(k, p.parts[k]));
      } catch (const std::invalid_argument&) {
        if (start) throw;
        p.times_s.push_back(std::numeric_limits<double>::infinity());
      }
    }
    calls += p.parts.size();
    return p;
  };
  Partition best = evaluate(std::vector<double>(n, total / static_cast<double>(n)), true);
  Partition current = best;
  // Seconds per square metre of share: first the fleet's mean rate (an
  // overestimate of the marginal rate, since takeoff, transits and return
  // do not grow with the share: steps err short), then a secant estimate.
  const double rate0 = std::accumulate(best.times_s.begin(), best.times_s.end(), 0.0) / total;
  double rate = rate0;
  double gain = 1.0;  // multiplies the step: track counts change in steps, so the time is not smooth in the shares
  const double min_share = 0.02 * total / static_cast<double>(n);
  for (std::size_t round = 0; n > 1 && round < options.max_rounds && rate0 > 0.0; ++round) {
    const auto [fast, slow] = std::minmax_element(current.times_s.begin(), current.times_s.end());
    if (*slow - *fast < options.tolerance_s) break;
    const double mean = std::accumulate(current.times_s.begin(), current.times_s.end(), 0.0) / static_cast<double>(n);
    std::vector<double> shares(n);
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      shares[k] = std::max(min_share, current.shares_m2[k] + gain * (mean - current.times_s[k]) / rate);
      sum += shares[k];
    }
    for (double& s : shares) s *= total / sum;
    Partition next = evaluate(shares, false);
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < n && std::isfinite(next.makespan_s()); ++k) {
      const double ds = next.shares_m2[k] - current.shares_m2[k];
      num += (next.times_s[k] - current.times_s[k]) * ds;
      den += ds * ds;
    }
    if (den > 0.0 && num > 0.0) rate = std::clamp(num / den, 0.05 * rate0, 4.0 * rate0);
    if (next.makespan_s() < best.makespan_s()) {
      best = next;
      current = std::move(next);
    } else if (next.times_s == current.times_s) {
      gain = std::min(gain * 2.0, 64.0);  // too small a move to change a track: a longer step
    } else {
      gain = std::max(gain / 2.0, 1.0 / 64.0);  // worse: back to the best, a shorter step
      current = best;
    }
  }
  best.timer_calls = calls;
  return best;
}

double default_partition_direction(const SearchArea& area) {
  const Box2 b = area.bounds();
  return b.width() >= b.height() ? 0.0 : 90.0;
}

std::vector<Vec2> vehicle_bases(const std::vector<Vec2>& bases, std::size_t n, double direction_deg, Vec2 home) {
  if (bases.empty()) return std::vector<Vec2>(n, home);
  const double a = direction_deg * std::numbers::pi / 180.0;
  const Vec2 across{-std::sin(a), std::cos(a)};
  std::vector<Vec2> sorted = bases;
  std::stable_sort(sorted.begin(), sorted.end(), [&](Vec2 p, Vec2 q) { return dot(p, across) < dot(q, across); });
  std::vector<Vec2> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(sorted[k * sorted.size() / n]);
  return out;
}

}  // namespace sarbench
