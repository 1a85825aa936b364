// Prior-aware pattern: a greedy planner with lookahead over the prior.
// The vehicle moves on a lattice one sweep width apart (eight directions);
// each step takes the first move of the sequence of `depth` moves that
// detects the most not yet detected prior mass per metre (a disc of half
// the sweep width around the path, on the prior's own cells). When nothing
// within the lookahead is left, it flies straight to the lattice point with
// the most undetected mass around it per metre of transit. Moves stay in
// the region and out of the no-fly zones; the plan stops at the budget (or
// when no mass is left). In wind a move's metres are its ground time's
// (leg_clock.hpp): the rates favour the moves the wind makes cheap.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <functional>
#include <vector>

#include "core/coverage/leg_clock.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "core/coverage/route.hpp"
#include "core/coverage/prior_planning.hpp"

namespace sarbench {

namespace {

constexpr int kDirs = 8;
constexpr int kDx[kDirs] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[kDirs] = {0, 1, 1, 1, 0, -1, -1, -1};

class Greedy final : public CoveragePattern {
 public:
  Greedy(int depth, double step) : depth_(depth), step_(step) {}

  Waypoints plan(const CoverageRequest& req) const override {
    return plan_within_flight_time(req, [this](const CoverageRequest& r) { return plan_once(r); });
  }

 private:
  Waypoints plan_once(const CoverageRequest& req) const {
    const ProbabilityGrid& grid = require_prior(req, "greedy_lookahead");
    const std::optional<LegClock> clock = planning_clock(req);
    // w: the lattice spacing; r: the detection disc the gains count.
    const double w = req.sweep_width * step_, r = 0.5 * req.sweep_width, r2 = r * r;
    const Vec2 start = planning_start(req);
    const double budget = req.budget_m > 0.0 ? req.budget_m : 1e300;
    // A move's cost in direction d: its length, or on the wind's clock.
    double move_cost[kDirs];
    for (int d = 0; d < kDirs; ++d) {
      const double len = (d % 2 ? std::numbers::sqrt2 : 1.0) * w;
      move_cost[d] = clock ? len * clock->per_metre({kDx[d] / (d % 2 ? std::numbers::sqrt2 : 1.0),
                                                     kDy[d] / (d % 2 ? std::numbers::sqrt2 : 1.0)})
                           : len;
    }
    const auto cost = [&](Vec2 a, Vec2 b) { return clock ? clock->cost(a, b) : norm(b - a); };
    std::vector<char> seen(grid.mass.size(), 0);
    double remaining = 0.0;
    for (double m : grid.mass) remaining += m;

    // Cells within r of segment a-b: calls f(index).
    const auto visit = [&](Vec2 a, Vec2 b, auto&& f) {
      const double ymin = std::min(a.y, b.y) - r, ymax = std::max(a.y, b.y) + r;
      const double xmin = std::min(a.x, b.x) - r, xmax = std::max(a.x, b.x) + r;
      const auto lo = [&](double v, double o, std::size_t n) {
        return static_cast<std::size_t>(std::clamp(std::ceil((v - o) / grid.cell_m - 0.5), 0.0, static_cast<double>(n)));
      };
      const auto hi = [&](double v, double o, std::size_t n) {
        return static_cast<std::size_t>(std::clamp(std::floor((v - o) / grid.cell_m - 0.5) + 1.0, 0.0, static_cast<double>(n)));
      };
      const Vec2 ab = b - a;
      const double len2 = dot(ab, ab);
      for (std::size_t row = lo(ymin, grid.origin.y, grid.rows); row < hi(ymax, grid.origin.y, grid.rows); ++row)
        for (std::size_t col = lo(xmin, grid.origin.x, grid.cols); col < hi(xmax, grid.origin.x, grid.cols); ++col) {
          const std::size_t k = row * grid.cols + col;
          if (seen[k] || !(grid.mass[k] > 0.0)) continue;
          const Vec2 p = grid.centre(row, col);
          const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
          const Vec2 e = p - (a + t * ab);
          if (dot(e, e) <= r2) f(k);
        }
    };
    const auto gain = [&](Vec2 a, Vec2 b) {
      double g = 0.0;
      visit(a, b, [&](std::size_t k) { g += grid.mass[k]; });
      return g;
    };
    const auto mark = [&](Vec2 a, Vec2 b) {
      visit(a, b, [&](std::size_t k) {
        remaining -= grid.mass[k];
        seen[k] = 1;
      });
    };
    // The lattice: points one sweep width apart through the start, over the
    // region's bounding box; which moves stay in the region and out of the
    // no-fly zones, once.
    const Box2 box = req.area.bounds();
    const double x0 = start.x - std::ceil((start.x - box.min.x) / w) * w;
    const double y0 = start.y - std::ceil((start.y - box.min.y) / w) * w;
    const int nx = static_cast<int>(std::floor((box.max.x - x0) / w + 1e-9)) + 1;
    const int ny = static_cast<int>(std::floor((box.max.y - y0) / w + 1e-9)) + 1;
    const auto point = [&](int n) { return Vec2{x0 + (n % nx) * w, y0 + (n / nx) * w}; };
    std::vector<char> inside(static_cast<std::size_t>(nx) * ny), searchable(inside.size());
    for (int n = 0; n < nx * ny; ++n) {
      // A fleet part's region is its pieces' bounding rectangle: its
      // searchable pieces are where the vehicle flies.
      inside[n] = (req.whole_area ? parts_contain(req.area.searchable, point(n)) : req.area.contains(point(n))) ? 1 : 0;
      searchable[n] = inside[n] && parts_contain(req.area.searchable, point(n), 0.0) ? 1 : 0;
    }
    std::vector<std::uint8_t> moves(inside.size(), 0);  // bit d: the move in direction d is allowed
    for (int n = 0; n < nx * ny; ++n) {
      const int i = n % nx, j = n / nx;
      for (int d = 0; d < kDirs; ++d) {
        const int qi = i + kDx[d], qj = j + kDy[d];
        if (qi < 0 || qj < 0 || qi >= nx || qj >= ny || !inside[qj * nx + qi]) continue;
        bool ok = true;
        for (const Ring& z : req.area.keep_out)
          if (segment_enters(z, point(n), point(qj * nx + qi))) ok = false;
        if (ok) moves[n] |= static_cast<std::uint8_t>(1u << d);
      }
    }
    // Gains of (node, direction) within one step, memoised (the sequences
    // of one step share most of their moves).
    std::vector<double> memo(inside.size() * kDirs);
    std::vector<std::uint32_t> memo_step(inside.size() * kDirs, 0);
    std::uint32_t step = 0;
    const auto move_gain = [&](int n, int d) {
      const std::size_t k = static_cast<std::size_t>(n) * kDirs + d;
      if (memo_step[k] != step) {
        memo_step[k] = step;
        memo[k] = gain(point(n), point(n + kDy[d] * nx + kDx[d]));
      }
      return memo[k];
    };
    // Best mass per metre over sequences of `depth` moves from node n
    // (moves within one sequence may count a cell twice; a sequence does
    // not return to a node it has visited).
    struct Best {
      double mass = 0.0, length = 0.0;
      int first = -1;
    };
    std::vector<int> trail;
    std::function<Best(int, int)> search = [&](int n, int depth) -> Best {
      Best best;
      double best_rate = -1.0;
      for (int d = 0; d < kDirs; ++d) {
        if (!(moves[n] & (1u << d))) continue;
        const int q = n + kDy[d] * nx + kDx[d];
        if (std::find(trail.begin(), trail.end(), q) != trail.end()) continue;
        Best here{move_gain(n, d), move_cost[d], d};
        if (depth > 1) {
          trail.push_back(q);
          const Best rest = search(q, depth - 1);
          trail.pop_back();
          here.mass += rest.mass;
          here.length += rest.length;
        }
        const double rate = here.mass / here.length;
        if (rate > best_rate) best_rate = rate, best = here, best.first = d;
      }
      return best;
    };

    Waypoints out;
    // The first node: the start's own when it lies on the lattice in the
    // region; else (a base outside the area or its part) the searchable
    // node nearest to it, which the takeoff leg reaches first.
    int at = -1;
    const long si = std::lround((start.x - x0) / w), sj = std::lround((start.y - y0) / w);
    if (si >= 0 && sj >= 0 && si < nx && sj < ny && inside[static_cast<std::size_t>(sj * nx + si)]) {
      at = static_cast<int>(sj * nx + si);
    } else {
      double nearest = 0.0;
      for (int q = 0; q < nx * ny; ++q)
        if (searchable[q] && (at < 0 || norm(point(q) - start) < nearest)) at = q, nearest = norm(point(q) - start);
      if (at < 0)
        throw std::invalid_argument("greedy_lookahead: no lattice point lies in the searchable area (a sweep width "
                                    "or step too large for it?)");
    }
    double used = 0.0;
    double found = 0.0;  // mass detected so far (for the mean rate)
    // Bounded without a budget: the plan stops when less than a millionth
    // of the prior's mass is left undetected, and a run of more than
    // `depth` moves that detect nothing (a sequence whose mass lies past
    // its first move can send the vehicle back and forth) forces the jump
    // to the richest point, or ends the plan. Every other step detects
    // something, so the steps are at most (depth + 2) x the prior's cells.
    const double exhausted = 1e-6 * remaining;
    int idle = 0;
    if (norm(point(at) - start) > 1e-9) {
      found += gain(start, point(at));
      used += cost(start, point(at));
      append_waypoint(out, {point(at).x, point(at).y, req.altitude});
    }
    mark(start, point(at));
    while (used < budget && remaining > std::max(exhausted, 1e-15)) {
      ++step;
      trail.assign({at});
      const Best b = search(at, depth_);
      const double local = b.first >= 0 ? b.mass / b.length : 0.0;
      int next = -1;
      // Little left in reach (under a fifth of the mean rate so far, or
      // nothing): the lattice point with the most undetected mass around it
      // per metre of transit, when that beats the local move (finish_plan
      // routes the transit around no-fly zones).
      const double mean_rate = used > 0.0 ? found / used : 0.0;
      const bool stuck = idle > depth_;
      if (!(local > 0.0) || local < 0.2 * mean_rate || stuck) {
        double best_jump = 0.0;
        for (int q = 0; q < nx * ny; ++q) {
          if (!searchable[q] || q == at) continue;
          const double g = gain(point(q), point(q));
          if (!(g > 0.0)) continue;
          const double rate = g / (cost(point(at), point(q)) + w);
          if (rate > best_jump) best_jump = rate, next = q;
        }
        if (local > best_jump && !stuck) next = -1;
        if (stuck && next < 0) break;
      }
      if (next < 0) {
        if (!(b.first >= 0 && b.mass > 0.0)) break;
        next = at + kDy[b.first] * nx + kDx[b.first];
      }
      const double got = gain(point(at), point(next));
      idle = got > 0.0 ? 0 : idle + 1;
      found += got;
      mark(point(at), point(next));
      used += cost(point(at), point(next));
      at = next;
      append_waypoint(out, {point(at).x, point(at).y, req.altitude});
    }
    if (out.empty()) throw std::invalid_argument("greedy_lookahead: the prior puts no mass within reach");
    return finish_plan(req, std::move(out));
  }

  int depth_;
  double step_;
};

}  // namespace

PatternEntry greedy_lookahead_entry() {
  PatternEntry e{"greedy_lookahead",
                 "prior-aware: greedy moves on a lattice one sweep width apart, each the start of the best sequence of "
                 "`depth` moves by undetected prior mass per metre; jumps to the richest point when nothing is in reach",
                 {{"depth", 3.0, 1.0, 5.0, "moves looked ahead (8^depth sequences per step)", true},
                  {"step", 1.0, 0.25, 2.0, "lattice spacing, in sweep widths"}},
                 false,
                 [](const ParamValues& v) -> std::unique_ptr<CoveragePattern> {
                   return std::make_unique<Greedy>(static_cast<int>(v.at("depth")), v.at("step"));
                 }};
  e.needs_prior = true;
  return e;
}

// Registered beside its code (core/coverage/pattern_registry.hpp).
static const BuiltInPattern kGreedyLookahead{80, greedy_lookahead_entry};

}  // namespace sarbench
