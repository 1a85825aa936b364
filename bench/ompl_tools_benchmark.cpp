// The program a user would write without sarbench: OMPL's own
// ompl::tools::Benchmark over RRT, RRTConnect, RRT* and Informed RRT* in the
// thesis world (bounds [0,100]^3, start (80,78,5), goal (7,50,20), goal
// tolerance 3, range 5, UAV radius 1, first solution, no simplification),
// 100 runs each, on sarbench's collision checker with exact motion checks.
// Prints the wall time of Benchmark::benchmark(). bench/ompl_scaling.sh
// runs it beside sarbench on the same 400 runs.
#include <chrono>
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

}  // namespace

int main(int argc, char** argv) {
  const unsigned runs = argc > 1 ? static_cast<unsigned>(std::atoi(argv[1])) : 100;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(2021);
  const sarbench::WorldSpec world = sarbench::thesis_world();
  sarbench::CollisionChecker checker(world, 1.0);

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
  start[0] = 80, start[1] = 78, start[2] = 5;
  goal[0] = 7, goal[1] = 50, goal[2] = 20;
  ss.setStartAndGoalStates(start, goal, 3.0);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));  // RRT*: first solution
  ss.setOptimizationObjective(objective);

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
