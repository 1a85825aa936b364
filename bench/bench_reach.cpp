// Reach-planning benchmarks: FCL queries, nearest-neighbour search, time per
// planner iteration (our rrt vs OMPL's RRT under the same checker, then every
// planner), and one full solve of every planner in the thesis world and in a
// 1000-tree forest.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "core/planners/nearest_neighbor_index.hpp"
#include "core/planners/planner_registry.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"
#include "core/world/thesis_world.hpp"
#include "core/world/world_generators.hpp"
#include "urban_world.hpp"

using namespace sarbench;

namespace {

WorldSpec forest_1000() {
  ForestParams p;
  p.bounds_min = {0, 0, 0};
  p.bounds_max = {200, 200, 40};
  p.count = 1000;
  p.radius_min = 0.5;
  p.radius_max = 1.5;
  p.height_min = 10.0;
  p.height_max = 40.0;
  p.start = {2, 2, 5};
  p.goal = {198, 198, 5};
  return make_forest(p, 1);
}

const WorldSpec& world_for(int which) {
  static const WorldSpec thesis = thesis_world();
  static const WorldSpec forest = forest_1000();
  return which == 0 ? thesis : forest;
}

const char* world_name(int which) { return which == 0 ? "thesis" : "forest1000"; }

Vec3 random_point(const WorldSpec& w, Rng& rng) {
  return {rng.uniform(w.bounds_min.x, w.bounds_max.x), rng.uniform(w.bounds_min.y, w.bounds_max.y),
          rng.uniform(w.bounds_min.z, w.bounds_max.z)};
}

void BM_PointValid(benchmark::State& state) {
  const WorldSpec& w = world_for(static_cast<int>(state.range(0)));
  CollisionChecker checker(w, 1.0);
  Rng rng(1);
  std::vector<Vec3> pts(4096);
  for (auto& p : pts) p = random_point(w, rng);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.point_valid(pts[i++ & 4095]));
  state.SetLabel(world_name(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_PointValid)->Arg(0)->Arg(1);

void BM_MotionValid(benchmark::State& state) {
  const WorldSpec& w = world_for(static_cast<int>(state.range(0)));
  CollisionChecker checker(w, 1.0);
  Rng rng(2);
  std::vector<std::pair<Vec3, Vec3>> segs;
  while (segs.size() < 4096) {
    // Length-5 segments, the thesis step, wholly inside the bounds.
    const Vec3 a = random_point(w, rng);
    Vec3 d{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (norm(d) < 0.1) continue;
    const Vec3 b = a + (5.0 / norm(d)) * d;
    if (checker.inside_bounds(b)) segs.emplace_back(a, b);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = segs[i++ & 4095];
    benchmark::DoNotOptimize(checker.motion_valid(s.first, s.second));
  }
  state.SetLabel(world_name(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_MotionValid)->Arg(0)->Arg(1);

// range(0): points in the index; range(1): 0 uniform points, 1 a random walk.
void BM_NearestNeighbor(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Rng rng(3);
  NearestNeighborIndex index;
  Vec3 p{50, 50, 50};
  for (std::size_t i = 0; i < n; ++i) {
    if (state.range(1) == 0) {
      p = {rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 100)};
    } else {
      p = p + Vec3{rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
      p = {std::clamp(p.x, 0.0, 100.0), std::clamp(p.y, 0.0, 100.0), std::clamp(p.z, 0.0, 100.0)};
    }
    index.insert(p);
  }
  std::vector<Vec3> queries(4096);
  for (auto& q : queries) q = {rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 100)};
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(index.nearest(queries[i++ & 4095]));
  state.SetLabel(state.range(1) == 0 ? "uniform" : "random walk");
}
BENCHMARK(BM_NearestNeighbor)->Args({1000, 0})->Args({1024, 0})->Args({16384, 0})->Args({100000, 0})->Args({131072, 0})->Args({100000, 1});

void BM_NearestNeighborInsert(benchmark::State& state) {
  Rng rng(4);
  for (auto _ : state) {
    NearestNeighborIndex index;
    for (int i = 0; i < 100000; ++i) index.insert({rng.uniform(0, 100), rng.uniform(0, 100), rng.uniform(0, 100)});
    benchmark::DoNotOptimize(index.size());
  }
  state.SetItemsProcessed(state.iterations() * 100000);
}
BENCHMARK(BM_NearestNeighborInsert)->Unit(benchmark::kMillisecond);

// A fixed budget of iterations: the goal is made unreachable (no goal bias,
// a vanishing tolerance), so every solve runs the full budget.
// range(0): world; range(1): 0 = rrt, 1 = ompl_rrt.
void BM_TreeIterations(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const WorldSpec& w = world_for(which);
  const std::string name = state.range(1) == 0 ? "rrt" : "ompl_rrt";
  auto planner = make_planner(name, {{"goal_bias", 0.0}});
  PlanRequest req;
  req.start = which == 0 ? kThesisStart : Vec3{2, 2, 5};
  req.goal = which == 0 ? kThesisGoal : Vec3{198, 198, 5};
  req.goal_tolerance = 1e-9;
  req.max_iterations = 5000;
  req.time_limit_s = 60.0;
  std::int64_t iterations = 0, checks = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    CollisionChecker checker(w, 1.0);
    req.seed = seed++;
    const PlanResult r = planner->plan(req, checker);
    iterations += r.iterations;
    checks += r.collision_checks;
  }
  state.counters["time_per_iter"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["checks_per_iter"] = static_cast<double>(checks) / static_cast<double>(iterations);
  state.SetLabel(name + " " + world_name(which));
}
BENCHMARK(BM_TreeIterations)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond);

// Every planner with its defaults, a fixed budget and a vanishing goal
// tolerance: time per iteration as each planner counts iterations.
// range(0): world; range(1): index into planner_names().
void BM_PlannerIteration(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const WorldSpec& w = world_for(which);
  const std::string name = planner_names()[static_cast<std::size_t>(state.range(1))];
  auto planner = make_planner(name);
  PlanRequest req;
  req.start = which == 0 ? kThesisStart : Vec3{2, 2, 5};
  req.goal = which == 0 ? kThesisGoal : Vec3{198, 198, 5};
  req.goal_tolerance = 1e-9;
  req.max_iterations = 2000;
  req.time_limit_s = 60.0;
  std::int64_t iterations = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    CollisionChecker checker(w, 1.0);
    req.seed = seed++;
    iterations += planner->plan(req, checker).iterations;
  }
  state.counters["time_per_iter"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(name + " " + world_name(which));
}
// The planner range follows the registry.
const auto kLastPlanner = static_cast<int>(planner_names().size()) - 1;
BENCHMARK(BM_PlannerIteration)->ArgsProduct({{0, 1}, benchmark::CreateDenseRange(0, kLastPlanner, 1)})->Unit(benchmark::kMicrosecond);

// One full solve, default parameters, seeds cycling. range(0): world;
// range(1): index into planner_names().
void BM_Solve(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const WorldSpec& w = world_for(which);
  const std::string name = planner_names()[static_cast<std::size_t>(state.range(1))];
  auto planner = make_planner(name);
  PlanRequest req;
  req.start = which == 0 ? kThesisStart : Vec3{2, 2, 5};
  req.goal = which == 0 ? kThesisGoal : Vec3{198, 198, 5};
  req.goal_tolerance = kThesisGoalTolerance;
  req.max_iterations = 20000;
  req.time_limit_s = 10.0;
  std::int64_t iterations = 0, solved = 0, runs = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    CollisionChecker checker(w, kThesisUavRadius);
    req.seed = seed++ % 64 + 1;
    const PlanResult r = planner->plan(req, checker);
    iterations += r.iterations;
    solved += r.status == PlanStatus::ok;
    ++runs;
  }
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(runs);
  state.counters["success"] = static_cast<double>(solved) / static_cast<double>(runs);
  state.SetLabel(name + " " + world_name(which));
}
BENCHMARK(BM_Solve)->ArgsProduct({{0, 1}, benchmark::CreateDenseRange(0, kLastPlanner, 1)})->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {

// Motion checks a second in the 25-building urban world (bench/urban_world.hpp):
// one full solve, 10000 motion checks at most, seeds cycling; "checks_per_s"
// is the collision checker's motion checks over the solve time.
// range(0): 0 rrt, 1 ompl_rrt, 2 ompl_rrt_connect, 3 ompl_rrt_star,
// 4 ompl_rrt_star with optimize (refining to the check limit).
void BM_UrbanChecks(benchmark::State& state) {
  static const WorldSpec w = bench::urban25();
  const int which = static_cast<int>(state.range(0));
  static const char* const kNames[] = {"rrt", "ompl_rrt", "ompl_rrt_connect", "ompl_rrt_star", "ompl_rrt_star"};
  const std::string name = kNames[which];
  ParamValues params{{"step", 5.0}};
  if (which == 4) params["optimize"] = 1.0;
  auto planner = make_planner(name, params);
  PlanRequest req;
  req.start = bench::kUrbanStart;
  req.goal = bench::kUrbanGoal;
  req.goal_tolerance = bench::kUrbanGoalTolerance;
  req.max_iterations = 10000;
  req.time_limit_s = 60.0;
  std::int64_t checks = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    CollisionChecker checker(w, bench::kUrbanUavRadius);
    req.seed = seed++ % 16 + 1;
    planner->plan(req, checker);
    checks += checker.motion_checks();
  }
  state.counters["checks_per_s"] = benchmark::Counter(static_cast<double>(checks), benchmark::Counter::kIsRate);
  state.SetLabel(name + (which == 4 ? " optimize" : "") + " urban25");
}
BENCHMARK(BM_UrbanChecks)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// What recording a progress curve costs an optimising run: the same solve
// (the urban world, path length, a fixed iteration bound, seeds cycling)
// without a curve, at the default interval (a sample every 0.01 s of
// planning time) and at a sample every iteration (the worst case).
// range(0): 0 rrt_star (8000 iterations), 1 ompl_rrt_star (3000 motion
// checks); range(1): 0 no curve, 1 every 0.01 s, 2 every iteration.
void BM_ProgressRecording(benchmark::State& state) {
  static const WorldSpec w = bench::urban25();
  const bool ompl = state.range(0) == 1;
  const int mode = static_cast<int>(state.range(1));
  auto planner = make_planner(ompl ? "ompl_rrt_star" : "rrt_star");
  PlanRequest req;
  req.start = bench::kUrbanStart;
  req.goal = bench::kUrbanGoal;
  req.goal_tolerance = bench::kUrbanGoalTolerance;
  req.max_iterations = ompl ? 3000 : 8000;
  req.time_limit_s = 60.0;
  req.objective = PlanObjective::path_length;
  req.progress_interval_s = mode == 1 ? 0.01 : 0.0;
  req.progress_every_iterations = mode == 2 ? 1 : 0;
  std::int64_t samples = 0, runs = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    CollisionChecker checker(w, bench::kUrbanUavRadius);
    req.seed = seed++ % 8 + 1;
    samples += static_cast<std::int64_t>(planner->plan(req, checker).progress.size());
    ++runs;
  }
  state.counters["samples"] = static_cast<double>(samples) / static_cast<double>(runs);
  static const char* const kModes[] = {"no curve", "every 0.01 s", "every iteration"};
  state.SetLabel(std::string(ompl ? "ompl_rrt_star" : "rrt_star") + " urban25 " + kModes[mode]);
}
BENCHMARK(BM_ProgressRecording)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

}  // namespace
