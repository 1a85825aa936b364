// The OMPL side of OmplPlanner (core/planners/ompl_planner.hpp), in
// libsarbench_reach_backend.so.
#include "core/planners/ompl_backend.hpp"

#include <limits>
#include <mutex>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "core/planners/goal_connection.hpp"
#include "core/planners/plan_bookkeeping.hpp"
#include "core/random/rng.hpp"
#include "core/world/collision_checker.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace sarbench::backend {

namespace {

// OMPL's seed generator is process-wide; this lock makes "setSeed, build,
// solve" atomic. It is the only mutable global of the reach backend,
// forced on us by OMPL.
std::mutex& ompl_mutex() {
  static std::mutex mutex;
  return mutex;
}

void silence_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

// OMPL ignores seed 0 and its generator keeps 32 bits: derive a nonzero
// 32-bit seed from ours.
std::uint_fast32_t ompl_seed(std::uint64_t seed) {
  std::uint64_t state = seed;
  const std::uint64_t mixed = splitmix64(state);
  const auto s = static_cast<std::uint32_t>(mixed ^ (mixed >> 32));
  return s == 0 ? 1u : s;
}

Vec3 to_vec(const ob::State* s) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1], v[2]};
}

class PointValidity final : public ob::StateValidityChecker {
 public:
  PointValidity(const ob::SpaceInformationPtr& si, CollisionChecker& checker)
      : ob::StateValidityChecker(si), checker_(&checker) {}
  bool isValid(const ob::State* state) const override { return checker_->point_valid(to_vec(state)); }

 private:
  CollisionChecker* checker_;
};

class ExactMotionValidator final : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, CollisionChecker& checker)
      : ob::MotionValidator(si), checker_(&checker) {}

  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const bool ok = checker_->motion_valid(to_vec(a), to_vec(b));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  // Exact checks know whether, not where, a motion fails: report the start
  // as the last valid state (conservative; the planners we use do not need
  // more).
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(a, b)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, a);
    last_valid.second = 0.0;
    return false;
  }

 private:
  CollisionChecker* checker_;
};

ob::PlannerPtr allocate(OmplAlgorithm algorithm, const OmplPlannerParams& p, const ob::SpaceInformationPtr& si) {
  switch (algorithm) {
    case OmplAlgorithm::rrt: {
      auto planner = std::make_shared<og::RRT>(si);
      planner->setRange(p.step);
      planner->setGoalBias(p.goal_bias);
      return planner;
    }
    case OmplAlgorithm::rrt_connect: {
      auto planner = std::make_shared<og::RRTConnect>(si);
      planner->setRange(p.step);
      return planner;
    }
    case OmplAlgorithm::rrt_star: {
      auto planner = std::make_shared<og::RRTstar>(si);
      planner->setRange(p.step);
      planner->setGoalBias(p.goal_bias);
      planner->setRewireFactor(p.rewire_factor);
      return planner;
    }
    case OmplAlgorithm::informed_rrt_star: {
      auto planner = std::make_shared<og::InformedRRTstar>(si);
      planner->setRange(p.step);
      planner->setGoalBias(p.goal_bias);
      planner->setRewireFactor(p.rewire_factor);
      return planner;
    }
  }
  return nullptr;
}

enum class StopReason { none, iterations, time };

}  // namespace

PlanResult ompl_solve(OmplAlgorithm algorithm, const OmplPlannerParams& params, const PlanRequest& request,
                      CollisionChecker& checker) {
  silence_ompl();
  const std::lock_guard<std::mutex> lock(ompl_mutex());
  PlanBookkeeping book(request, checker, std::numeric_limits<double>::quiet_NaN());
  const PlanLimits& limits = book.limits;
  PlanResult& result = book.result;
  const std::int64_t motions_before = checker.motion_checks();
  auto finish = [&](PlanStatus status) { return book.finish(status); };
  if (!book.endpoints_valid(request)) return finish(PlanStatus::failed);

  // Before any OMPL object exists: every RNG created from here on draws its
  // seed from the freshly restarted generator, in a fixed order.
  ompl::RNG::setSeed(ompl_seed(request.seed));

  const WorldSpec& world = checker.world();
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  bounds.setLow(0, world.bounds_min.x);
  bounds.setLow(1, world.bounds_min.y);
  bounds.setLow(2, world.bounds_min.z);
  bounds.setHigh(0, world.bounds_max.x);
  bounds.setHigh(1, world.bounds_max.y);
  bounds.setHigh(2, world.bounds_max.z);
  space->setBounds(bounds);

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<PointValidity>(si, checker));
  si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, checker));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = request.start.x;
  start[1] = request.start.y;
  start[2] = request.start.z;
  goal[0] = request.goal.x;
  goal[1] = request.goal.y;
  goal[2] = request.goal.z;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal, request.goal_tolerance);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  // An infinite threshold is met by any solution: RRT* stops at the first.
  if (!params.optimize) objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  pdef->setOptimizationObjective(objective);

  ob::PlannerPtr planner = allocate(algorithm, params, si);
  planner->setProblemDefinition(pdef);
  planner->setup();

  // Iterations first, so that a run ending on its iteration limit never
  // depends on the clock.
  StopReason stop = StopReason::none;
  const ob::PlannerTerminationCondition ptc([&] {
    if (stop != StopReason::none) return true;
    if (limits.iterations_exhausted(checker.motion_checks() - motions_before)) stop = StopReason::iterations;
    else if (limits.time_exhausted()) stop = StopReason::time;
    return stop != StopReason::none;
  });
  planner->solve(ptc);
  result.iterations = checker.motion_checks() - motions_before;

  ob::PlannerData data(si);
  planner->getPlannerData(data);
  result.tree_nodes = static_cast<std::int64_t>(data.numVertices());
  if (request.record_tree) {
    std::vector<unsigned int> out;
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
      data.getEdges(i, out);
      for (unsigned int j : out)
        result.tree_edges.emplace_back(to_vec(data.getVertex(i).getState()), to_vec(data.getVertex(j).getState()));
    }
  }

  if (pdef->hasExactSolution()) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path->getStateCount(); ++i) result.path.push_back(to_vec(path->getState(i)));
    append_goal_if_reachable(result.path, request.goal, checker);
    return finish(PlanStatus::ok);
  }
  return finish(stop == StopReason::time ? PlanStatus::timeout : PlanStatus::failed);
}

}  // namespace sarbench::backend
