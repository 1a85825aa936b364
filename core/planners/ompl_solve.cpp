// The OMPL side of OmplPlanner (core/planners/ompl_planner.hpp), in
// libsarbench_reach_backend.so.
#include "core/planners/ompl_backend.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>
#include <functional>
#include <limits>
#include <mutex>

// GCC 12 at -O2 with ASan takes a boost::optional in Boost.Graph (LBT-RRT's
// DynamicSSSP) for maybe uninitialised where it is inlined: a false positive
// in a system header, not silenced there because the inlining is ours.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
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
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#pragma GCC diagnostic pop

#include "core/planners/goal_connection.hpp"
#include "core/planners/ompl_scan_neighbors.hpp"
#include "core/planners/plan_bookkeeping.hpp"
#include "core/planners/plan_progress.hpp"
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

// OMPL's path length, its motion cost computed here: the same sum as
// RealVectorStateSpace::distance (x, y, z in that order, then the square
// root) without the two virtual calls to reach it. RRT* evaluates it for
// each of its hundreds of neighbours of every new state.
class PathLength3 final : public ob::PathLengthOptimizationObjective {
 public:
  using ob::PathLengthOptimizationObjective::PathLengthOptimizationObjective;
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    const double* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    double dist = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double diff = a[i] - b[i];
      dist += diff * diff;
    }
    return ob::Cost(std::sqrt(dist));
  }
};

// Flight time as OMPL's cost: each motion's time flown from hover to hover
// by the kinematic model (hover_to_hover_time). OMPL's objectives cost one
// motion at a time and never see the angle between two, so a corner costs
// a full stop: an upper bound of the time the kinematic model gives the
// returned path (its flight_time_s), which slows at a corner by its angle.
// The heuristics divide distances by the top speed in any direction, so
// they never overestimate: informed planners sample by rejection with them.
class FlightTime final : public ob::OptimizationObjective {
 public:
  FlightTime(const ob::SpaceInformationPtr& si, const PathLimits& limits)
      : ob::OptimizationObjective(si), limits_(limits), top_speed_(top_speed(limits)) {
    description_ = "Flight time";
    const double speed = top_speed_;
    setCostToGoHeuristic([speed](const ob::State* state, const ob::Goal* goal) {
      return ob::Cost(ob::goalRegionCostToGo(state, goal).value() / speed);
    });
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(hover_to_hover_time(to_vec(s1), to_vec(s2), limits_));
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(distance(to_vec(s1), to_vec(s2)) / top_speed_);
  }

 private:
  PathLimits limits_;
  double top_speed_;
};

// An OMPL tree planner with its tree size and best cost in reach of the
// progress curve (both protected or derived in OMPL).
template <typename P>
class Observed final : public P {
 public:
  using P::P;
  std::int64_t tree_size() const { return this->nn_ ? static_cast<std::int64_t>(this->nn_->size()) : 0; }
  double best_cost_value() const { return this->bestCost_.value(); }
  // RRT*'s family keeps its best goal motion: its branch, start first.
  static constexpr bool kKnowsBestPath = std::is_base_of_v<og::RRTstar, P>;
  std::vector<Vec3> best_path() const {
    std::vector<Vec3> path;
    if constexpr (kKnowsBestPath) {
      for (auto* m = this->bestGoalMotion_; m != nullptr; m = m->parent) path.push_back(to_vec(m->state));
      std::reverse(path.begin(), path.end());
    }
    return path;
  }
};

// PRM* that samples, connects and looks for a solution in one thread, after
// every milestone. OMPL's own solve looks for solutions in a second thread
// every millisecond (calling the validity checker from both threads), so
// what it returns, and when, depends on timing. Roadmap expansion (OMPL's
// time-sliced random bounce walks) is left out: it too is scheduled by the
// clock.
class SequentialPrmStar final : public og::PRMstar {
 public:
  using og::PRMstar::PRMstar;
  double best_cost_value() const { return bestCost_.value(); }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    if (dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get()) == nullptr)
      return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    while (const ob::State* st = pis_.nextStart()) startM_.push_back(addMilestone(si_->cloneState(st)));
    if (startM_.empty()) return ob::PlannerStatus::INVALID_START;
    if (goalM_.empty()) {
      if (const ob::State* st = pis_.nextGoal(ptc)) goalM_.push_back(addMilestone(si_->cloneState(st)));
    }
    if (goalM_.empty()) return ob::PlannerStatus::INVALID_GOAL;
    if (!sampler_) sampler_ = si_->allocValidStateSampler();

    bestCost_ = opt_->infiniteCost();
    ob::PathPtr solution;
    bool satisfied = maybeConstructSolution(startM_, goalM_, solution);
    ob::State* work = si_->allocState();
    while (!satisfied && !ptc) {
      ++iterations_;
      if (sampler_->sample(work)) addMilestone(si_->cloneState(work));
      ob::PathPtr found;
      satisfied = maybeConstructSolution(startM_, goalM_, found);
      if (found) {
        solution = found;
        // As OMPL's optimising planners report an improvement.
        if (const auto& report = pdef_->getIntermediateSolutionCallback()) {
          const auto& states = found->as<og::PathGeometric>()->getStates();
          report(this, std::vector<const ob::State*>(states.begin(), states.end()), bestCost_);
        }
      }
    }
    si_->freeState(work);
    if (!solution) return ob::PlannerStatus::TIMEOUT;
    ob::PlannerSolution psol(solution);
    psol.setPlannerName(getName());
    psol.setOptimized(opt_, bestCost_, satisfied);
    pdef_->addSolutionPath(psol);
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
};

// LBT-RRT runs until its termination condition whatever it has found; this
// tells the condition when it holds a solution. It also sets two values
// OMPL 1.5.2 leaves uninitialised, which made its runs depend on the heap's
// contents: bestCost_ (set deep inside solve(), after the condition is
// first asked) and the start motion's lower-bound cost, which orders every
// parent choice (so the start is added here, as OMPL's solve would, at cost 0).
class ObservedLbtRrt final : public og::LBTRRT {
 public:
  explicit ObservedLbtRrt(const ob::SpaceInformationPtr& si) : og::LBTRRT(si) {
    bestCost_ = std::numeric_limits<double>::infinity();
  }
  bool has_solution() const { return std::isfinite(bestCost_); }
  double best_cost_value() const { return bestCost_; }
  std::int64_t tree_size() const { return nn_ ? static_cast<std::int64_t>(nn_->size()) : 0; }

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    while (const ob::State* st = pis_.nextStart()) {
      auto* motion = new Motion(si_);
      si_->copyState(motion->state_, st);
      motion->id_ = nn_->size();
      motion->costLb_ = 0.0;
      idToMotionMap_.push_back(motion);
      nn_->add(motion);
      lowerBoundGraph_.addVertex(motion->id_);
    }
    return og::LBTRRT::solve(ptc);
  }
};

bool flag(const OmplPlannerParams& p, const char* name) { return p.at(name) != 0.0; }
unsigned count(const OmplPlannerParams& p, const char* name) { return static_cast<unsigned>(p.at(name)); }

// KPIECE1 and SBL grow over a grid in a projection of the state space:
// here the position itself, in cells of a twentieth of the bounds (OMPL's
// default split). OMPL's default for three dimensions is a random plane,
// and its RealVectorIdentityProjectionEvaluator (1.5.2) maps
// dimension * sizeof(double) values, not dimension.
class PositionProjection final : public ob::ProjectionEvaluator {
 public:
  explicit PositionProjection(const ob::StateSpacePtr& space) : ob::ProjectionEvaluator(space) {}
  unsigned int getDimension() const override { return 3; }
  void defaultCellSizes() override {
    const ob::RealVectorBounds& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    cellSizes_.resize(3);
    for (std::size_t i = 0; i < 3; ++i) cellSizes_[i] = (b.high[i] - b.low[i]) / 20.0;
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const Vec3 p = to_vec(state);
    projection[0] = p.x;
    projection[1] = p.y;
    projection[2] = p.z;
  }
};

ob::ProjectionEvaluatorPtr position_projection(const ob::SpaceInformationPtr& si) {
  return std::make_shared<PositionProjection>(si->getStateSpace());
}

struct Allocated {
  ob::PlannerPtr planner;
  // Set for planners that keep going after a solution on their own: true
  // once they hold one.
  std::function<bool()> has_solution;
  // Progress probes, where the planner lets us read them (empty: not known).
  std::function<double()> best_cost;
  std::function<std::vector<Vec3>()> best_path;  // empty: the paths OMPL reports as intermediate solutions
  std::function<std::int64_t()> tree_size;
  std::function<std::int64_t()> own_iterations;
  // Its best path comes from the paths OMPL reports as intermediate
  // solutions (whole paths: BIT*'s family, our PRM*). Set only for those:
  // a callback changes what RRT*'s and RRT#'s solve do (they skip samples
  // equal to a tree state when one is set).
  bool reports_paths = false;
};

Allocated plain(ob::PlannerPtr planner) {
  Allocated a;
  a.planner = std::move(planner);
  return a;
}

template <typename P>
Allocated observed(const std::shared_ptr<Observed<P>>& planner) {
  const Observed<P>* p = planner.get();
  Allocated a{planner, {}, [p] { return p->best_cost_value(); }, {}, [p] { return p->tree_size(); }, {}, false};
  if constexpr (Observed<P>::kKnowsBestPath) a.best_path = [p] { return p->best_path(); };
  if constexpr (requires { p->numIterations(); })
    a.own_iterations = [p] { return static_cast<std::int64_t>(p->numIterations()); };
  return a;
}

Allocated allocate(OmplAlgorithm algorithm, const OmplPlannerParams& p, const ob::SpaceInformationPtr& si) {
  switch (algorithm) {
    case OmplAlgorithm::rrt: {
      auto planner = std::make_shared<og::RRT>(si);
      planner->setRange(p.at("step"));
      planner->setGoalBias(p.at("goal_bias"));
      return plain(planner);
    }
    case OmplAlgorithm::rrt_connect: {
      auto planner = std::make_shared<og::RRTConnect>(si);
      planner->setRange(p.at("step"));
      return plain(planner);
    }
    case OmplAlgorithm::rrt_star: {
      auto planner = std::make_shared<Observed<og::RRTstar>>(si);
      planner->setRange(p.at("step"));
      planner->setGoalBias(p.at("goal_bias"));
      planner->setRewireFactor(p.at("rewire_factor"));
      return observed(planner);
    }
    case OmplAlgorithm::informed_rrt_star: {
      auto planner = std::make_shared<Observed<og::InformedRRTstar>>(si);
      planner->setRange(p.at("step"));
      planner->setGoalBias(p.at("goal_bias"));
      planner->setRewireFactor(p.at("rewire_factor"));
      return observed(planner);
    }
    case OmplAlgorithm::sorrt_star: {
      auto planner = std::make_shared<Observed<og::SORRTstar>>(si);
      planner->setRange(p.at("step"));
      planner->setGoalBias(p.at("goal_bias"));
      planner->setRewireFactor(p.at("rewire_factor"));
      planner->setBatchSize(count(p, "batch_size"));
      return observed(planner);
    }
    case OmplAlgorithm::rrt_sharp: {
      auto planner = std::make_shared<Observed<og::RRTsharp>>(si);
      planner->setRange(p.at("step"));
      planner->setGoalBias(p.at("goal_bias"));
      planner->setRewireFactor(p.at("rewire_factor"));
      planner->setKNearest(flag(p, "use_k_nearest"));
      planner->setUpdateChildren(flag(p, "update_children"));
      planner->setVariant(static_cast<int>(p.at("rejection_variant")));
      planner->setInformedSampling(flag(p, "informed_sampling"));
      return observed(planner);
    }
    case OmplAlgorithm::lbtrrt: {
      auto planner = std::make_shared<ObservedLbtRrt>(si);
      planner->setRange(p.at("step"));
      planner->setGoalBias(p.at("goal_bias"));
      planner->setApproximationFactor(p.at("epsilon"));
      const ObservedLbtRrt* lbt = planner.get();
      return {planner, [lbt] { return lbt->has_solution(); }, [lbt] { return lbt->best_cost_value(); }, {},
              [lbt] { return lbt->tree_size(); }, {}, false};
    }
    case OmplAlgorithm::bit_star:
    case OmplAlgorithm::abit_star: {
      auto planner =
          algorithm == OmplAlgorithm::bit_star ? std::make_shared<og::BITstar>(si) : std::make_shared<og::ABITstar>(si);
      planner->setRewireFactor(p.at("rewire_factor"));
      planner->setSamplesPerBatch(count(p, "samples_per_batch"));
      planner->setUseKNearest(flag(p, "use_k_nearest"));
      planner->setPruning(flag(p, "use_graph_pruning"));
      planner->setPruneThresholdFraction(p.at("prune_threshold"));
      if (algorithm == OmplAlgorithm::abit_star) {
        auto* abit = static_cast<og::ABITstar*>(planner.get());
        abit->setInitialInflationFactor(p.at("initial_inflation_factor"));
        abit->setInflationScalingParameter(p.at("inflation_scaling_parameter"));
        abit->setTruncationScalingParameter(p.at("truncation_scaling_parameter"));
      }
      const og::BITstar* bit = planner.get();
      return {planner, {}, [bit] { return bit->bestCost().value(); }, {}, {},
              [bit] { return static_cast<std::int64_t>(bit->numIterations()); }, true};
    }
    case OmplAlgorithm::ait_star: {
      auto planner = std::make_shared<og::AITstar>(si);
      planner->setRewireFactor(p.at("rewire_factor"));
      planner->setBatchSize(count(p, "samples_per_batch"));
      planner->setUseKNearest(flag(p, "use_k_nearest"));
      planner->enablePruning(flag(p, "use_graph_pruning"));
      return plain(planner);
    }
    case OmplAlgorithm::prm_star: {
      auto planner = std::make_shared<SequentialPrmStar>(si);
      const SequentialPrmStar* prm = planner.get();
      return {planner, {}, [prm] { return prm->best_cost_value(); }, {},
              [prm] { return static_cast<std::int64_t>(prm->milestoneCount()); }, {}, true};
    }
    case OmplAlgorithm::lazy_prm_star: return plain(std::make_shared<og::LazyPRMstar>(si));
    case OmplAlgorithm::fmt: {
      auto planner = std::make_shared<og::FMT>(si);
      planner->setNumSamples(count(p, "num_samples"));
      planner->setRadiusMultiplier(p.at("radius_multiplier"));
      planner->setNearestK(flag(p, "use_k_nearest"));
      planner->setCacheCC(flag(p, "cache_cc"));
      planner->setHeuristics(flag(p, "heuristics"));
      planner->setExtendedFMT(flag(p, "extended_fmt"));
      return plain(planner);
    }
    case OmplAlgorithm::kpiece1: {
      auto planner = std::make_shared<og::KPIECE1>(si);
      planner->setRange(p.at("step"));
      planner->setGoalBias(p.at("goal_bias"));
      planner->setBorderFraction(p.at("border_fraction"));
      planner->setFailedExpansionCellScoreFactor(p.at("failed_expansion_score_factor"));
      planner->setProjectionEvaluator(position_projection(si));
      return plain(planner);
    }
    case OmplAlgorithm::biest: {
      auto planner = std::make_shared<og::BiEST>(si);
      if (p.at("step") > 0.0) planner->setRange(p.at("step"));  // else OMPL configures it in setup
      return plain(planner);
    }
    case OmplAlgorithm::sbl: {
      auto planner = std::make_shared<og::SBL>(si);
      planner->setRange(p.at("step"));
      planner->setProjectionEvaluator(position_projection(si));
      return plain(planner);
    }
  }
  return {};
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
  // An objective asked for, or the legacy `optimize` flag (path length),
  // makes an optimising planner refine until a limit.
  const bool declares_optimize = params.count("optimize") != 0;
  const bool optimize =
      declares_optimize && (params.at("optimize") != 0.0 || request.objective != PlanObjective::first_solution);
  ob::OptimizationObjectivePtr objective;
  if (request.objective == PlanObjective::flight_time)
    objective = std::make_shared<FlightTime>(si, request.flight_limits);
  else
    objective = std::make_shared<PathLength3>(si);
  // An infinite threshold is met by any solution: the optimising planners
  // stop at the first. (OMPL's default, 0, is met by none: they refine.)
  if (!optimize) objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  pdef->setOptimizationObjective(objective);
  // The paths OMPL reports while it improves (planners whose best path we
  // cannot read ourselves), start first.
  std::vector<Vec3> reported;
  std::uint64_t reports = 0;
  const Allocated allocated = allocate(algorithm, params, si);
  if (optimize && allocated.reports_paths) pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost) {
        reported.clear();
        for (const ob::State* st : states) reported.push_back(to_vec(st));
        if (!reported.empty() && distance(reported.front(), request.goal) < distance(reported.back(), request.goal))
          std::reverse(reported.begin(), reported.end());
        if (reported.empty() || !(reported.front() == request.start)) reported.insert(reported.begin(), request.start);
        ++reports;
      });

  const ob::PlannerPtr& planner = allocated.planner;
  const bool stop_at_solution = !optimize && allocated.has_solution;
  planner->setProblemDefinition(pdef);
  // RRT*'s k-nearest neighbourhoods (hundreds of states) from an exact scan
  // instead of GNAT's tree walk: the same neighbours, a fraction of the
  // work (core/planners/ompl_scan_neighbors.hpp). After the problem
  // definition: setNearestNeighbors runs the planner's setup.
  if (algorithm == OmplAlgorithm::rrt_star) static_cast<og::RRTstar&>(*planner).setNearestNeighbors<ScanNeighbors>();
  planner->setup();

  // Iterations first, so that a run ending on its iteration limit never
  // depends on the clock.
  StopReason stop = StopReason::none;
  // The progress curve, read between the planner's iterations (where OMPL
  // asks the termination condition). Reading it never checks a motion, so
  // the planner's run does not depend on when samples fall.
  PlanProgress progress(request, limits);
  const bool recording = optimize && progress.active();
  // RRT# and LBT-RRT: their best path is out of reach, their cost (with
  // path_length; LBT-RRT's always) is its length.
  const bool length_is_cost = !allocated.best_path && !allocated.reports_paths &&
                              (request.objective != PlanObjective::flight_time || algorithm == OmplAlgorithm::lbtrrt);
  if (length_is_cost) progress.length_is_cost();
  const std::int64_t checks_before = checker.collision_checks();
  double seen_cost = std::numeric_limits<double>::infinity();
  std::uint64_t seen_reports = 0;
  auto best_path = [&] { return allocated.best_path ? allocated.best_path() : reported; };
  auto observe = [&](std::int64_t motions) {
    const double cost = allocated.best_cost ? allocated.best_cost() : std::numeric_limits<double>::quiet_NaN();
    const bool changed = (std::isfinite(cost) && cost != seen_cost) || reports != seen_reports;
    if (changed) {
      seen_cost = cost;
      seen_reports = reports;
      progress.best_changed();
      if (result.first_iterations < 0) {
        const std::vector<Vec3> first = best_path();
        if (!first.empty()) {
          result.first_length_m = path_length(first);
          result.first_flight_time_s = traverse_time(std::span<const Vec3>(first), request.flight_limits);
          result.first_iterations = motions;
        } else if (length_is_cost && std::isfinite(cost)) {
          result.first_length_m = cost;
          result.first_iterations = motions;
        }
      }
    }
    return cost;
  };
  auto record = [&](std::int64_t motions) {
    const double cost = observe(motions);
    progress.record(motions, allocated.own_iterations ? allocated.own_iterations() : motions, cost,
                    allocated.tree_size ? allocated.tree_size() : -1, checker.collision_checks() - checks_before,
                    best_path);
  };
  const ob::PlannerTerminationCondition ptc([&] {
    if (stop != StopReason::none) return true;
    if (stop_at_solution && allocated.has_solution()) return true;
    const std::int64_t motions = checker.motion_checks() - motions_before;
    if (optimize) {
      if (recording && progress.due(motions)) record(motions);
      else observe(motions);
    }
    if (limits.iterations_exhausted(motions)) stop = StopReason::iterations;
    else if (limits.time_exhausted()) stop = StopReason::time;
    return stop != StopReason::none;
  });
  planner->solve(ptc);
  result.iterations = checker.motion_checks() - motions_before;
  if (optimize) {
    if (recording) record(result.iterations);
    else observe(result.iterations);
  }
  result.progress = progress.take();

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
