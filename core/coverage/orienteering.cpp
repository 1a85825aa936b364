// Prior-aware pattern: the search as an orienteering problem. Parallel
// tracks across the searchable area are cut into pieces (about a third of
// the track spacing long, at least one prior cell), each holding the prior
// mass of the cells whose centres lie within the detection disc of its
// track; a plan is an ordered list of runs (consecutive pieces of one
// track, flown straight either way), joined by transits that stay inside
// the area's outer rings and out of the no-fly zones. The plan maximises
// the mass its runs hold within the budget (the flight from home,
// transits included): a construction (every track's run, boustrophedon,
// trimmed by least mass per metre saved until it fits; and a greedy one
// adding by mass per metre), then a local search (extend and trim runs,
// insert and remove runs, 2-opt of the visiting order) inside a large
// neighbourhood search (destroy a few runs or a patch, repair by mass per
// metre, accept a slightly worse plan early on), bounded by `iterations`
// and, only if reached first, `time_limit_s`. `early` then reorders the
// chosen runs by mass per metre from where the vehicle is, so the mass is
// found sooner. Every direction (and track offset) tried, the best kept by
// the prior mass its finished flight detects. In wind every run and transit
// costs its ground time (leg_clock.hpp): a run flown with the wind is
// cheaper than against it, and the budget holds what the time allows.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <unordered_map>

#include "core/coverage/inside_transit.hpp"
#include "core/coverage/leg_clock.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/prior_planning.hpp"
#include "core/coverage/swaths.hpp"
#include "core/random/rng.hpp"

namespace sarbench {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Cell {
  Vec2 at;
  double mass;
};

// One part of a track inside the searchable area, cut into pieces.
struct Lane {
  double v = 0.0, ua = 0.0, ub = 0.0, piece = 0.0;  // across position, along span, piece length
  std::size_t first = 0, count = 0;                // pieces first .. first + count - 1
};

// The tracks of one direction and offset. Each piece's `lo` is where a run
// starting at it must begin so the disc sees its cells (the least over it
// and the pieces after it on the lane), `hi` where one ending at it must
// end (the most over it and those before).
struct Family {
  Vec2 along, across;
  double spacing = 0.0;
  std::vector<Lane> lanes;
  std::vector<double> mass, lo, hi;
  std::vector<std::size_t> lane_of;
  Vec2 point(double u, double v) const { return u * along + v * across; }
};

Family make_family(const SearchArea& area, const std::vector<Cell>& cells, double angle_deg, double spacing,
                   double offset, double piece_len, double r) {
  Family f;
  f.spacing = spacing;
  const double a = angle_deg * std::numbers::pi / 180.0;
  const bool axis = std::fmod(angle_deg, 90.0) == 0.0;
  const double ca = axis ? std::round(std::cos(a)) : std::cos(a), sa = axis ? std::round(std::sin(a)) : std::sin(a);
  f.along = {ca, sa};
  f.across = {-sa, ca};
  double umin = kInf, umax = -kInf, vmin = kInf, vmax = -kInf;
  for (std::size_t k = 0; k < area.part_count(); ++k)
    for (const Vec2& p : area.part(k).outer()) {
      umin = std::min(umin, dot(p, f.along)), umax = std::max(umax, dot(p, f.along));
      vmin = std::min(vmin, dot(p, f.across)), vmax = std::max(vmax, dot(p, f.across));
    }
  const long k0 = static_cast<long>(std::floor((vmin - offset) / spacing));
  const long k1 = static_cast<long>(std::ceil((vmax - offset) / spacing));
  std::vector<std::pair<std::size_t, std::size_t>> track_lanes;  // per track k - k0: lanes [first, last)
  for (long k = k0; k <= k1; ++k) {
    const double v = offset + static_cast<double>(k) * spacing;
    const std::size_t before = f.lanes.size();
    for (const Swath& s : clip_segment(area.searchable, f.point(umin - 1.0, v), f.point(umax + 1.0, v))) {
      Lane l;
      l.v = v;
      l.ua = dot(s.start, f.along), l.ub = std::max(l.ua, dot(s.end, f.along));
      l.count = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((l.ub - l.ua) / piece_len - 1e-9)));
      l.piece = (l.ub - l.ua) / static_cast<double>(l.count);
      l.first = f.mass.size();
      f.mass.resize(f.mass.size() + l.count, 0.0);
      f.lo.resize(f.mass.size(), kInf);
      f.hi.resize(f.mass.size(), -kInf);
      f.lane_of.resize(f.mass.size(), f.lanes.size());
      f.lanes.push_back(l);
    }
    track_lanes.push_back({before, f.lanes.size()});
  }
  for (const Cell& c : cells) {
    const double vc = dot(c.at, f.across), uc = dot(c.at, f.along);
    const long k = std::lround((vc - offset) / spacing);
    if (k < k0 || k > k1) continue;
    const double dv = vc - (offset + static_cast<double>(k) * spacing);
    if (std::abs(dv) > r) continue;
    const double h = std::sqrt(r * r - dv * dv);
    const auto [l0, l1] = track_lanes[static_cast<std::size_t>(k - k0)];
    for (std::size_t li = l0; li < l1; ++li) {
      const Lane& l = f.lanes[li];
      if (uc < l.ua - h || uc > l.ub + h) continue;
      const double jf = l.piece > 0.0 ? std::floor((uc - l.ua) / l.piece) : 0.0;
      const std::size_t j =
          l.first + static_cast<std::size_t>(std::clamp(jf, 0.0, static_cast<double>(l.count - 1)));
      f.mass[j] += c.mass;
      f.lo[j] = std::min(f.lo[j], uc + h);
      f.hi[j] = std::max(f.hi[j], uc - h);
      break;
    }
  }
  for (const Lane& l : f.lanes) {
    for (std::size_t j = l.first; j < l.first + l.count; ++j) {
      const double mid = l.ua + (static_cast<double>(j - l.first) + 0.5) * l.piece;
      if (f.lo[j] == kInf) f.lo[j] = f.hi[j] = mid;
      f.lo[j] = std::clamp(f.lo[j], l.ua, l.ub);
      f.hi[j] = std::clamp(f.hi[j], l.ua, l.ub);
    }
    for (std::size_t j = l.first + l.count - 1; j > l.first; --j) f.lo[j - 1] = std::min(f.lo[j - 1], f.lo[j]);
    for (std::size_t j = l.first + 1; j < l.first + l.count; ++j) f.hi[j] = std::max(f.hi[j], f.hi[j - 1]);
  }
  return f;
}

struct Run {
  std::size_t lane, j0, j1;  // global piece indices, j0 <= j1, on one lane
  bool forward;
};

// Plans over one family: transit lengths, the tour and its moves.
class Planner {
 public:
  // `clock`: runs and transits cost their ground time in the wind (null:
  // their lengths).
  Planner(const Family& f, const InsideTransits& transits, Vec2 home, double budget, const LegClock* clock)
      : f_(f), transits_(transits), home_(home), budget_(budget), clock_(clock), taken_(f.mass.size(), 0) {
    for (std::size_t j = 0; j < f.mass.size(); ++j)
      if (f.mass[j] > 0.0) by_mass_.push_back(j);
    std::stable_sort(by_mass_.begin(), by_mass_.end(), [&](std::size_t a, std::size_t b) { return f.mass[a] > f.mass[b]; });
  }

  struct Tour {
    std::vector<Run> runs;
    double cost = 0.0, value = 0.0;
  };

  Vec2 entry(const Run& r) const { return r.forward ? start_of(r) : end_of(r); }
  Vec2 exit(const Run& r) const { return r.forward ? end_of(r) : start_of(r); }
  double length(const Run& r) const {
    return clock_ ? clock_->cost(entry(r), exit(r)) : ends(r).second - ends(r).first;
  }
  double transit(Vec2 a, Vec2 b) const {
    const double d = clock_ ? clock_->cost(a, b) : std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
    if (transits_.trivial()) return d;
    // The same ends recur (run ends on a lattice): each pair routed once.
    const Key k{a.x, a.y, b.x, b.y};
    if (const auto it = memo_.find(k); it != memo_.end()) return it->second;
    const double len = transits_.clear(a, b) ? d : routed(a, b);
    memo_.emplace(k, len);
    return len;
  }
  double run_mass(const Run& r) const {
    double m = 0.0;
    for (std::size_t j = r.j0; j <= r.j1; ++j) m += f_.mass[j];
    return m;
  }

  // The link cost into position i of the tour from what precedes it.
  Vec2 before(const Tour& t, std::size_t i) const { return i == 0 ? home_ : exit(t.runs[i - 1]); }
  double cost_of(const Tour& t) const {
    double c = 0.0;
    for (std::size_t i = 0; i < t.runs.size(); ++i) c += transit(before(t, i), entry(t.runs[i])) + length(t.runs[i]);
    return c;
  }
  // The cost of run r placed between a (exit of the previous) and the next
  // run (none when last), less the direct link a-next.
  double placed(Vec2 a, const Run& r, const Run* next) const {
    double c = transit(a, entry(r)) + length(r);
    if (next) c += transit(exit(r), entry(*next)) - transit(a, entry(*next));
    return c;
  }

  void take(const Run& r, char v) {
    for (std::size_t j = r.j0; j <= r.j1; ++j) taken_[j] = v;
  }
  void load(const Tour& t) {
    std::fill(taken_.begin(), taken_.end(), 0);
    for (const Run& r : t.runs) take(r, 1);
  }

  // Every lane with mass as one run (its pieces from the first to the last
  // with mass), boustrophedon over the tracks.
  Tour all_lanes() {
    Tour t;
    bool forward = true;
    double v = kInf;
    for (std::size_t li = 0; li < f_.lanes.size(); ++li) {
      const Lane& l = f_.lanes[li];
      if (l.v != v) forward = !forward, v = l.v;
      std::size_t a = l.first + l.count, b = l.first;
      for (std::size_t j = l.first; j < l.first + l.count; ++j)
        if (f_.mass[j] > 0.0) a = std::min(a, j), b = std::max(b, j);
      if (a > b) continue;
      t.runs.push_back({li, a, b, forward});
    }
    // Lanes of one track flown in the track's direction.
    for (std::size_t i = 0; i < t.runs.size();) {
      std::size_t e = i;
      while (e < t.runs.size() && f_.lanes[t.runs[e].lane].v == f_.lanes[t.runs[i].lane].v) ++e;
      if (!t.runs[i].forward) std::reverse(t.runs.begin() + static_cast<long>(i), t.runs.begin() + static_cast<long>(e));
      i = e;
    }
    finish(t);
    return t;
  }

  void finish(Tour& t) {
    load(t);
    t.value = 0.0;
    for (const Run& r : t.runs) t.value += run_mass(r);
    t.cost = cost_of(t);
  }

  // The transit a -> b round the area's edges and the zones.
  double routed(Vec2 a, Vec2 b) const {
    if (!clock_) return transits_.length(a, b);
    Waypoints via;
    for (const Vec2& c : transits_.corners(a, b)) via.push_back({c.x, c.y, 0.0});
    via.push_back({b.x, b.y, 0.0});
    return clock_->cost(a, via);
  }

  // 2-opt of the visiting order (a reversed stretch flies each run the
  // other way), first improvement, until none.
  void two_opt(Tour& t) const {
    constexpr std::size_t kWindow = 64;
    const std::size_t n = t.runs.size();
    for (bool improved = true; improved;) {
      improved = false;
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2 a = before(t, i);
        const double old_in = transit(a, entry(t.runs[i]));
        // Stretches of at most kWindow runs, and every prefix (the first
        // run flown).
        const std::size_t end = i == 0 ? n : std::min(n, i + kWindow);
        // In wind a leg's cost depends on its sense: the stretch's runs and
        // the transits between them, flown the other way.
        double flips = 0.0;
        for (std::size_t j = i; j < end; ++j) {
          const bool last = j + 1 == n;
          const double old_out = last ? 0.0 : transit(exit(t.runs[j]), entry(t.runs[j + 1]));
          const double new_in = transit(a, exit(t.runs[j]));
          const double new_out = last ? 0.0 : transit(entry(t.runs[i]), entry(t.runs[j + 1]));
          double delta = new_in + new_out - old_in - old_out;
          if (clock_) {
            Run flipped = t.runs[j];
            flipped.forward = !flipped.forward;
            flips += length(flipped) - length(t.runs[j]);
            if (j > i)
              flips += transit(entry(t.runs[j]), exit(t.runs[j - 1])) - transit(exit(t.runs[j - 1]), entry(t.runs[j]));
            delta += flips;
          }
          if (delta < -1e-7) {
            std::reverse(t.runs.begin() + static_cast<long>(i), t.runs.begin() + static_cast<long>(j) + 1);
            for (std::size_t k = i; k <= j; ++k) t.runs[k].forward = !t.runs[k].forward;
            t.cost += delta;
            improved = true;
            break;
          }
        }
      }
    }
  }

  // Takes out the least mass per metre saved (a piece off a run's end, or a
  // whole run) until the tour fits the budget.
  void drop(Tour& t) {
    while (t.cost > budget_ + 1e-9 && !t.runs.empty()) {
      double best = kInf, best_save = 0.0, best_loss = 0.0;
      std::size_t bi = 0;
      int kind = 0;  // 0 remove, 1 trim the start, 2 trim the end
      for (std::size_t i = 0; i < t.runs.size(); ++i) {
        const Run& r = t.runs[i];
        const Vec2 a = before(t, i);
        const Run* next = i + 1 < t.runs.size() ? &t.runs[i + 1] : nullptr;
        const double here = placed(a, r, next);
        const auto consider = [&](double loss, double save, int k) {
          if (!(save > 1e-9)) return;
          const double ratio = loss / save;
          if (ratio < best) best = ratio, bi = i, kind = k, best_save = save, best_loss = loss;
        };
        consider(run_mass(r), here, 0);
        if (r.j1 > r.j0) {
          consider(f_.mass[r.j0], here - placed(a, Run{r.lane, r.j0 + 1, r.j1, r.forward}, next), 1);
          consider(f_.mass[r.j1], here - placed(a, Run{r.lane, r.j0, r.j1 - 1, r.forward}, next), 2);
        }
      }
      if (best == kInf) break;
      Run& r = t.runs[bi];
      if (kind == 0) {
        take(r, 0);
        t.runs.erase(t.runs.begin() + static_cast<long>(bi));
      } else if (kind == 1) {
        taken_[r.j0++] = 0;
      } else {
        taken_[r.j1--] = 0;
      }
      t.cost -= best_save;
      t.value -= best_loss;
    }
  }

  // Adds the most mass per metre that still fits (a run grown by up to a
  // few pieces at either end, or a new one-piece run among the most
  // probable free pieces, placed next to one of the runs nearest to it),
  // until nothing fits. Each pass rates every candidate and applies them
  // best first, skipping one that touches a link of the tour an applied
  // one changed (so each applied cost is exact). With `noise`, each rate
  // is scaled by a random factor in [1 - noise, 1] (the randomised greedy
  // of the large-neighbourhood search).
  void fill(Tour& t, Rng* rng, double noise) {
    constexpr std::size_t kReach = 4;  // pieces an extension may cross to reach mass
    constexpr std::size_t kCandidates = 32;
    constexpr std::size_t kNear = 4;  // runs next to which a new run is tried
    struct Candidate {
      double rate, cost, gain;
      std::size_t at;  // the run extended, or the position inserted at
      Run run;
      bool insert;
    };
    std::vector<Candidate> cands;
    std::vector<char> link;  // link i: into run i (i = size: none)
    std::vector<std::pair<std::size_t, Run>> inserts;
    for (;;) {
      const double slack = budget_ - t.cost;
      if (!(slack > 1e-9)) break;
      cands.clear();
      const auto jitter = [&]() { return rng && noise > 0.0 ? 1.0 - noise * rng->uniform() : 1.0; };
      for (std::size_t i = 0; i < t.runs.size(); ++i) {
        const Run& r = t.runs[i];
        const Lane& l = f_.lanes[r.lane];
        const Vec2 a = before(t, i);
        const Run* next = i + 1 < t.runs.size() ? &t.runs[i + 1] : nullptr;
        const double here = placed(a, r, next);
        for (int side = 0; side < 2; ++side) {
          double gain = 0.0;
          for (std::size_t k = 1; k <= kReach; ++k) {
            const bool fits = side == 0 ? r.j0 >= l.first + k : r.j1 + k < l.first + l.count;
            if (!fits) break;
            const std::size_t j = side == 0 ? r.j0 - k : r.j1 + k;
            if (taken_[j]) break;
            gain += f_.mass[j];
            if (!(f_.mass[j] > 0.0)) continue;
            const Run g = side == 0 ? Run{r.lane, j, r.j1, r.forward} : Run{r.lane, r.j0, j, r.forward};
            const double c = placed(a, g, next) - here;
            if (c > slack) break;
            cands.push_back({gain / std::max(c, 1e-6) * jitter(), c, gain, i, g, false});
          }
        }
      }
      std::size_t seen = 0;
      for (std::size_t j : by_mass_) {
        if (taken_[j]) continue;
        if (++seen > kCandidates) break;
        const Run g0{f_.lane_of[j], j, j, true};
        const Vec2 p = entry(g0);
        near_.clear();
        for (std::size_t i = 0; i < t.runs.size(); ++i) {
          const Vec2 e = entry(t.runs[i]) - p, x = exit(t.runs[i]) - p;
          near_.push_back({std::min(dot(e, e), dot(x, x)), i});
        }
        const std::size_t keep = std::min<std::size_t>(kNear, near_.size());
        std::partial_sort(near_.begin(), near_.begin() + static_cast<long>(keep), near_.end());
        positions_.assign({0});
        for (std::size_t k = 0; k < keep; ++k) positions_.push_back(near_[k].second), positions_.push_back(near_[k].second + 1);
        std::sort(positions_.begin(), positions_.end());
        positions_.erase(std::unique(positions_.begin(), positions_.end()), positions_.end());
        Candidate best{-1.0, 0.0, 0.0, 0, g0, true};
        for (bool fw : {true, false}) {
          const Run g{f_.lane_of[j], j, j, fw};
          for (std::size_t i : positions_) {
            const double c = placed(before(t, i), g, i < t.runs.size() ? &t.runs[i] : nullptr);
            if (c > slack) continue;
            const double rate = f_.mass[j] / std::max(c, 1e-6) * jitter();
            if (rate > best.rate) best = {rate, c, f_.mass[j], i, g, true};
          }
        }
        if (best.rate > 0.0) cands.push_back(best);
      }
      if (cands.empty()) break;
      std::stable_sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) { return x.rate > y.rate; });
      link.assign(t.runs.size() + 2, 0);
      inserts.clear();
      double used = 0.0;
      for (const Candidate& c : cands) {
        if (used + c.cost > slack) continue;
        bool free = true;
        for (std::size_t j = c.run.j0; j <= c.run.j1 && free; ++j)
          if (taken_[j] && !(c.insert ? false : (j >= t.runs[c.at].j0 && j <= t.runs[c.at].j1))) free = false;
        if (!free) continue;
        if (c.insert) {
          if (link[c.at]) continue;
          link[c.at] = 1;
          inserts.push_back({c.at, c.run});
        } else {
          if (link[c.at] || link[c.at + 1]) continue;
          link[c.at] = link[c.at + 1] = 1;
          t.runs[c.at] = c.run;
        }
        take(c.run, 1);
        used += c.cost;
        t.value += c.gain;
      }
      std::stable_sort(inserts.begin(), inserts.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
      for (const auto& [i, r] : inserts) t.runs.insert(t.runs.begin() + static_cast<long>(i), r);
      t.cost += used;
    }
  }

  // Merges runs that meet on one lane next to each other in the tour.
  void merge(Tour& t) {
    for (std::size_t i = 0; i + 1 < t.runs.size();) {
      Run& a = t.runs[i];
      const Run& b = t.runs[i + 1];
      if (a.lane == b.lane && a.forward == b.forward && (a.forward ? a.j1 + 1 == b.j0 : b.j1 + 1 == a.j0)) {
        a = {a.lane, std::min(a.j0, b.j0), std::max(a.j1, b.j1), a.forward};
        t.runs.erase(t.runs.begin() + static_cast<long>(i) + 1);
      } else {
        ++i;
      }
    }
    t.cost = cost_of(t);
  }

  // The large-neighbourhood step: a few runs removed (at random, a patch
  // round a random run, or random ends trimmed), then repaired.
  Tour perturb(const Tour& t, Rng& rng) {
    Tour n = t;
    if (n.runs.empty()) return n;
    const std::uint64_t op = rng.below(3);
    if (op == 0) {
      const std::size_t q = 1 + rng.below(std::min<std::size_t>(3, n.runs.size()));
      for (std::size_t k = 0; k < q && !n.runs.empty(); ++k) n.runs.erase(n.runs.begin() + static_cast<long>(rng.below(n.runs.size())));
    } else if (op == 1) {
      const Vec2 c = entry(n.runs[rng.below(n.runs.size())]);
      const double radius = f_.spacing * (2.0 + 2.0 * rng.uniform());
      std::erase_if(n.runs, [&](const Run& r) { return norm(entry(r) - c) < radius || norm(exit(r) - c) < radius; });
    } else {
      for (Run& r : n.runs) {
        if (rng.uniform() > 0.2) continue;
        const std::size_t len = r.j1 - r.j0 + 1;
        const std::size_t k = rng.below(std::max<std::size_t>(1, len / 3) + 1);
        if (k >= len) continue;
        if (rng.uniform() < 0.5) r.j0 += k;
        else r.j1 -= k;
      }
    }
    finish(n);
    two_opt(n);
    fill(n, &rng, 0.3);
    merge(n);
    drop(n);
    fill(n, nullptr, 0.0);
    n.cost = cost_of(n);
    return n;
  }

  // Reorders the runs by mass per metre from where the vehicle is, then
  // fits the budget again (least mass per metre out, the most in).
  void early_order(Tour& t) {
    std::vector<Run> left = t.runs, out;
    Vec2 at = home_;
    while (!left.empty()) {
      double best = -1.0;
      std::size_t bi = 0;
      bool flip = false;
      for (std::size_t i = 0; i < left.size(); ++i)
        for (bool fl : {false, true}) {
          Run r = left[i];
          if (fl) r.forward = !r.forward;
          const double rate = run_mass(r) / std::max(transit(at, entry(r)) + length(r), 1e-6);
          if (rate > best) best = rate, bi = i, flip = fl;
        }
      Run r = left[bi];
      if (flip) r.forward = !r.forward;
      at = exit(r);
      out.push_back(r);
      left.erase(left.begin() + static_cast<long>(bi));
    }
    t.runs = std::move(out);
    finish(t);
    drop(t);
    fill(t, nullptr, 0.0);
  }

  Tour search(Rng& rng, long iterations, std::chrono::steady_clock::time_point deadline, bool early) {
    Tour a = all_lanes();
    two_opt(a);
    drop(a);
    two_opt(a);
    fill(a, nullptr, 0.0);
    Tour b;
    finish(b);
    fill(b, nullptr, 0.0);
    two_opt(b);
    b.cost = cost_of(b);
    load(b);
    fill(b, nullptr, 0.0);
    Tour best = a.value >= b.value ? a : b;
    load(best);
    Tour current = best;
    for (long it = 0; it < iterations; ++it) {
      if (std::chrono::steady_clock::now() > deadline) break;
      load(current);
      Tour n = perturb(current, rng);
      const double threshold = 0.002 * (1.0 - static_cast<double>(it) / static_cast<double>(iterations));
      if (n.value >= current.value * (1.0 - threshold)) current = std::move(n);
      if (current.value > best.value) best = current;
    }
    load(best);
    if (early) early_order(best);
    return best;
  }

  Waypoints waypoints(const Tour& t, double alt) const {
    Waypoints out;
    Vec2 at = home_;
    for (const Run& r : t.runs) {
      for (const Vec2& c : transits_.corners(at, entry(r))) append_waypoint(out, {c.x, c.y, alt});
      const Vec2 e = entry(r), x = exit(r);
      append_waypoint(out, {e.x, e.y, alt});
      append_waypoint(out, {x.x, x.y, alt});
      at = x;
    }
    return out;
  }

 private:
  std::pair<double, double> ends(const Run& r) const {
    const double a = f_.lo[r.j0];
    return {a, std::max(a, f_.hi[r.j1])};
  }
  Vec2 start_of(const Run& r) const { return f_.point(ends(r).first, f_.lanes[r.lane].v); }
  Vec2 end_of(const Run& r) const { return f_.point(ends(r).second, f_.lanes[r.lane].v); }

  const Family& f_;
  const InsideTransits& transits_;
  Vec2 home_;
  double budget_;
  const LegClock* clock_;
  std::vector<char> taken_;
  std::vector<std::size_t> by_mass_;
  struct Key {
    double ax, ay, bx, by;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = 0;
      for (double v : {k.ax, k.ay, k.bx, k.by}) h = h * 1000003u ^ std::hash<double>{}(v);
      return h;
    }
  };
  mutable std::unordered_map<Key, double, KeyHash> memo_;
  std::vector<std::pair<double, std::size_t>> near_;  // scratch of fill
  std::vector<std::size_t> positions_;
};

// Without the waypoints where the path goes straight on (a transit along
// the track of the run it leaves): they are no turn and no corner.
Waypoints without_straight_points(const Waypoints& w) {
  Waypoints out;
  for (const Vec3& p : w) {
    if (out.size() >= 2) {
      const Vec2 u = xy(out.back()) - xy(out[out.size() - 2]), v = xy(p) - xy(out.back());
      const double d = dot(u, v);
      if (d > 0.0 && std::abs(u.x * v.y - u.y * v.x) <= 1e-7 * d) out.pop_back();
    }
    append_waypoint(out, p);
  }
  return out;
}

class Orienteering final : public CoveragePattern {
 public:
  Orienteering(int directions, bool lattice, long iterations, double time_limit_s, std::uint64_t seed, bool early)
      : directions_(directions), lattice_(lattice), iterations_(iterations), time_limit_s_(time_limit_s),
        seed_(seed), early_(early) {}

  Waypoints plan(const CoverageRequest& req) const override {
    return plan_within_flight_time(req, [this](const CoverageRequest& r) { return plan_once(r); });
  }

 private:
  Waypoints plan_once(const CoverageRequest& req) const {
    const ProbabilityGrid& grid = require_prior(req, "orienteering");
    const std::optional<LegClock> clock = planning_clock(req);
    const Vec2 start = planning_start(req);
    // The disc the plan counts on: half the sweep width less 1 %, so that a
    // run that ends where its last cell just comes into view still sees it
    // under a detection radius a rounding smaller (SAREnv's 80 m x tan(22.5
    // deg) = 33.137 m against a 66.28 m sweep).
    const double r = 0.99 * 0.5 * req.sweep_width;
    // Cells with mass whose centres lie in the searchable area.
    std::vector<Cell> cells;
    const Box2 box = req.area.bounds();
    for (std::size_t row = 0; row < grid.rows; ++row)
      for (std::size_t col = 0; col < grid.cols; ++col) {
        const double m = grid.at(row, col);
        if (!(m > 0.0)) continue;
        const Vec2 p = grid.centre(row, col);
        if (p.x < box.min.x || p.y < box.min.y || p.x > box.max.x || p.y > box.max.y) continue;
        if (parts_contain(req.area.searchable, p, 0.0)) cells.push_back({p, m});
      }
    if (cells.empty()) throw std::invalid_argument("orienteering: the prior puts no mass in the searchable area");
    // Directions, and per direction the track spacing and offsets: along
    // the grid's axes with `lattice`, tracks on lines of cell centres as
    // many rows apart as the disc reaches either side of its track (the
    // score counts cell centres), three offsets; otherwise one sweep width
    // apart.
    struct Setting {
      double angle, spacing, offset;
    };
    std::vector<double> angles;
    if (req.direction_deg) angles.push_back(*req.direction_deg);
    else
      for (int i = 0; i < directions_; ++i) angles.push_back(180.0 * i / directions_);
    std::vector<Setting> settings;
    for (double angle : angles) {
      const bool axis = std::fmod(std::abs(angle), 90.0) == 0.0;
      if (lattice_ && axis) {
        const double rows = 2.0 * std::floor(r / grid.cell_m) + 1.0;
        const double spacing = rows * grid.cell_m;
        const bool along_x = std::fmod(std::abs(angle), 180.0) == 0.0;
        // Across coordinate of a line of cell centres (across = (-sin, cos)).
        const double a = angle * std::numbers::pi / 180.0;
        const Vec2 c0 = grid.centre(0, 0);
        const double base = along_x ? std::round(std::cos(a)) * c0.y : -std::round(std::sin(a)) * c0.x;
        const int offsets = static_cast<int>(std::min(rows, 3.0));
        for (int k = 0; k < offsets; ++k)
          settings.push_back({angle, spacing, base + std::round(k * rows / offsets) * grid.cell_m});
      } else {
        settings.push_back({angle, req.sweep_width, 0.5 * req.sweep_width});
      }
    }
    const InsideTransits transits(req.area);
    // Pieces of a third of the spacing, at least a cell, and at most about
    // kMaxPieces of them over the area.
    constexpr double kMaxPieces = 20000.0;
    const double piece = std::max({grid.cell_m, settings.front().spacing / 3.0,
                                   req.area.searchable_area_m2 / (settings.front().spacing * kMaxPieces)});
    const double budget = req.budget_m > 0.0 ? req.budget_m : kInf;
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(time_limit_s_));
    const long per = std::max<long>(1, iterations_ / static_cast<long>(settings.size()));
    Waypoints best;
    double best_pos = -1.0;
    for (std::size_t s = 0; s < settings.size(); ++s) {
      const Family f = make_family(req.area, cells, settings[s].angle, settings[s].spacing, settings[s].offset, piece, r);
      Planner planner(f, transits, start, budget, clock ? &*clock : nullptr);
      Rng rng(seed_ * 1000003ULL + s);
      const Planner::Tour t = planner.search(rng, budget < kInf ? per : 0, deadline, early_);
      if (t.runs.empty()) continue;
      Waypoints w = without_straight_points(finish_plan(req, planner.waypoints(t, req.altitude)));
      const double pos = planning_score(grid, start, w, req.sweep_width);
      if (pos > best_pos) best_pos = pos, best = std::move(w);
    }
    if (best.empty()) throw std::invalid_argument("orienteering: no track of the area holds prior mass");
    return best;
  }

  int directions_;
  bool lattice_;
  long iterations_;
  double time_limit_s_;
  std::uint64_t seed_;
  bool early_;
};

}  // namespace

PatternEntry orienteering_entry() {
  PatternEntry e{"orienteering",
                 "prior-aware: pieces of parallel tracks chosen and ordered as an orienteering problem (the most prior "
                 "mass within the budget), greedy construction improved by a large-neighbourhood local search",
                 {{"directions", 2.0, 1.0, 180.0, "track directions tried, evenly over 180 degrees (a given sweep_angle_deg: that one)", true},
                  {"lattice", 1.0, 0.0, 1.0, "axis directions: tracks on lines of prior cell centres, as many rows apart as the disc reaches (0: one sweep width apart)", false, true},
                  {"iterations", 600.0, 1.0, 1e7, "large-neighbourhood iterations, over all directions and offsets (the bound that makes the plan)", true},
                  {"time_limit_s", 60.0, 1e-6, 1e6, "stops the search early if reached first (then the plan depends on the machine's speed)"},
                  {"seed", 1.0, 0.0, 1e9, "seed of the randomised search", true},
                  {"early", 0.0, 0.0, 1.0, "order the chosen runs by mass per metre from where the vehicle is (finds mass sooner)", false, true}},
                 false,
                 [](const ParamValues& v) -> std::unique_ptr<CoveragePattern> {
                   return std::make_unique<Orienteering>(
                       static_cast<int>(v.at("directions")), v.at("lattice") != 0.0,
                       static_cast<long>(v.at("iterations")), v.at("time_limit_s"),
                       static_cast<std::uint64_t>(v.at("seed")), v.at("early") != 0.0);
                 },
                 /*directional=*/true};
  e.needs_prior = true;
  return e;
}

// Registered beside its code (core/coverage/pattern_registry.hpp).
static const BuiltInPattern kOrienteering{75, orienteering_entry};

}  // namespace sarbench
