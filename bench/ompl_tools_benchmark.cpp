// The program a user would write without sarbench: OMPL's own
// ompl::tools::Benchmark over RRT, RRTConnect, RRT* and Informed RRT* in the
// thesis world (bounds [0,100]^3, start (80,78,5), goal (7,50,20), goal
// tolerance 3, range 5, UAV radius 1, first solution, no simplification),
// 100 runs each, on sarbench's collision checker with exact motion checks.
// Prints the wall time of Benchmark::benchmark(). bench/ompl_scaling.sh
// runs it beside sarbench on the same 400 runs.
//
// `ompl_tools_benchmark RUNS urban SECONDS`: the 25-building urban world
// (bench/urban_world.hpp), RRT, RRTConnect, RRT* to the first solution and
// RRT* refining for SECONDS (an optimising objective with no threshold),
// RUNS runs each; prints each planner's motion checks a second (checks
// counted by the collision checker from the run's start to its end, over
// the time between them). bench/urban_checks.sh runs it beside sarbench.
#include <chrono>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "core/world/collision_checker.hpp"
#include "core/world/thesis_world.hpp"
#include "urban_world.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

sarbench::Vec3 to_vec(const ob::State* s) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1], v[2]};
}

class PointValidity final : public ob::StateValidityChecker {
 public:
  PointValidity(const ob::SpaceInformationPtr& si, sarbench::CollisionChecker& c) : ob::StateValidityChecker(si), c_(&c) {}
  bool isValid(const ob::State* s) const override { return c_->point_valid(to_vec(s)); }

 private:
  sarbench::CollisionChecker* c_;
};

class ExactMotion final : public ob::MotionValidator {
 public:
  ExactMotion(const ob::SpaceInformationPtr& si, sarbench::CollisionChecker& c) : ob::MotionValidator(si), c_(&c) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override { return c_->motion_valid(to_vec(a), to_vec(b)); }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(a, b)) return true;
    if (last.first != nullptr) si_->copyState(last.first, a);
    last.second = 0.0;
    return false;
  }

 private:
  sarbench::CollisionChecker* c_;
};

// Planner name -> motion checks and seconds, summed over its runs.
struct Rate {
  std::int64_t checks = 0;
  double seconds = 0.0;
};

og::SimpleSetup make_setup(const sarbench::WorldSpec& world, sarbench::CollisionChecker& checker, sarbench::Vec3 s,
                           sarbench::Vec3 g, double tolerance, bool first_solution) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, world.bounds_min.x);
  bounds.setLow(1, world.bounds_min.y);
  bounds.setLow(2, world.bounds_min.z);
  bounds.setHigh(0, world.bounds_max.x);
  bounds.setHigh(1, world.bounds_max.y);
  bounds.setHigh(2, world.bounds_max.z);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setStateValidityChecker(std::make_shared<PointValidity>(si, checker));
  si->setMotionValidator(std::make_shared<ExactMotion>(si, checker));
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = s.x, start[1] = s.y, start[2] = s.z;
  goal[0] = g.x, goal[1] = g.y, goal[2] = g.z;
  ss.setStartAndGoalStates(start, goal, tolerance);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  if (first_solution) objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss.setOptimizationObjective(objective);
  return ss;
}

int urban(unsigned runs, double seconds) {
  const sarbench::WorldSpec world = sarbench::bench::urban25();
  sarbench::CollisionChecker checker(world, sarbench::bench::kUrbanUavRadius);
  std::map<std::string, Rate> rates;
  // Two Benchmark objects: the cost threshold (first solution or none) is
  // the setup's, not the planner's.
  for (const bool first_solution : {true, false}) {
    og::SimpleSetup ss = make_setup(world, checker, sarbench::bench::kUrbanStart, sarbench::bench::kUrbanGoal,
                                    sarbench::bench::kUrbanGoalTolerance, first_solution);
    const ob::SpaceInformationPtr si = ss.getSpaceInformation();
    ompl::tools::Benchmark b(ss, "urban25");
    std::vector<ob::PlannerPtr> planners;
    if (first_solution) {
      auto rrt = std::make_shared<og::RRT>(si);
      rrt->setRange(5);
      auto connect = std::make_shared<og::RRTConnect>(si);
      connect->setRange(5);
      auto star = std::make_shared<og::RRTstar>(si);
      star->setRange(5);
      planners = {rrt, connect, star};
    } else {
      auto star = std::make_shared<og::RRTstar>(si);
      star->setRange(5);
      star->setName("RRTstar_optimize");
      planners = {star};
    }
    for (const ob::PlannerPtr& p : planners) b.addPlanner(p);
    std::int64_t checks0 = 0;
    std::chrono::steady_clock::time_point t0;
    b.setPreRunEvent([&](const ob::PlannerPtr&) {
      checks0 = checker.motion_checks();
      t0 = std::chrono::steady_clock::now();
    });
    b.setPostRunEvent([&](const ob::PlannerPtr& p, ompl::tools::Benchmark::RunProperties&) {
      Rate& r = rates[p->getName()];
      r.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.checks += checker.motion_checks() - checks0;
    });
    ompl::tools::Benchmark::Request request(first_solution ? 10.0 : seconds, 4096.0, runs, 0.05,
                                            /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                            /*simplify=*/false);
    b.benchmark(request);
  }
  for (const auto& [name, r] : rates)
    std::printf("ompl_tools_benchmark urban25: %-18s %u runs, %lld motion checks in %.3f s: %.0f checks/s\n",
                name.c_str(), runs, static_cast<long long>(r.checks), r.seconds,
                static_cast<double>(r.checks) / r.seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const unsigned runs = argc > 1 ? static_cast<unsigned>(std::atoi(argv[1])) : 100;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(2021);
  if (argc > 2 && std::strcmp(argv[2], "urban") == 0) return urban(runs, argc > 3 ? std::atof(argv[3]) : 0.5);
  const sarbench::WorldSpec world = sarbench::thesis_world();
  sarbench::CollisionChecker checker(world, 1.0);
  og::SimpleSetup ss = make_setup(world, checker, {80, 78, 5}, {7, 50, 20}, 3.0, /*first_solution=*/true);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();

  ompl::tools::Benchmark b(ss, "thesis_world");
  auto rrt = std::make_shared<og::RRT>(si);
  rrt->setRange(5);
  auto connect = std::make_shared<og::RRTConnect>(si);
  connect->setRange(5);
  auto star = std::make_shared<og::RRTstar>(si);
  star->setRange(5);
  auto informed = std::make_shared<og::InformedRRTstar>(si);
  informed->setRange(5);
  for (const ob::PlannerPtr& p : {ob::PlannerPtr(rrt), ob::PlannerPtr(connect), ob::PlannerPtr(star), ob::PlannerPtr(informed)})
    b.addPlanner(p);

  ompl::tools::Benchmark::Request request(10.0, 4096.0, runs, 0.05, /*displayProgress=*/false,
                                          /*saveConsoleOutput=*/false, /*simplify=*/false);
  const auto t0 = std::chrono::steady_clock::now();
  b.benchmark(request);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("ompl_tools_benchmark: %u runs (4 planners x %u) in %.3f s\n", 4 * runs, runs, s);
  return 0;
}
