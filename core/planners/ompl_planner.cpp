#include "core/planners/ompl_planner.hpp"

#include "core/planners/ompl_backend.hpp"
#include "core/planners/planner_registry.hpp"

namespace sarbench {

// OMPL runs in the reach backend, loaded on first use.
PlanResult OmplPlanner::plan(const PlanRequest& request, CollisionChecker& checker) {
  return ompl_backend_solve()(algorithm_, params_, request, checker);
}

// The OMPL planners, registered beside their adapter
// (core/planners/planner_registry.hpp). process_isolation: OMPL seeds every
// RNG from one global generator, so their trials run in worker processes.
namespace {

template <OmplAlgorithm algorithm>
std::unique_ptr<Planner> make_ompl(const ParamValues& v) {
  return std::make_unique<OmplPlanner>(algorithm, v);
}

// OMPL's own defaults, except the range: OMPL derives it from the space
// (a fifth of its diagonal); "step" keeps the thesis's 5 m for every OMPL
// planner that extends by a range.
const ParamInfo kStepOmpl{"step", 5.0, 1e-3, 1e4, "longest extension in metres (OMPL range)"};
const ParamInfo kGoalBias{"goal_bias", 0.05, 0.0, 1.0, "probability of sampling the goal"};
const ParamInfo kRewire{"rewire_factor", 1.1, 1.0, 100.0, "scales the RRT* rewiring neighbourhood"};
const ParamInfo kOptimize{"optimize", 0.0, 0.0, 1.0,
                          "false: stop at the first solution; true: refine until the iteration or time limit", true,
                          true};
const ParamInfo kKNearest{"use_k_nearest", 1.0, 0.0, 1.0, "connect to the k nearest neighbours (false: to a radius)",
                          true, true};
const ParamInfo kSamplesPerBatch{"samples_per_batch", 100.0, 1.0, 1e6, "states sampled per batch", true};
const ParamInfo kPruning{"use_graph_pruning", 1.0, 0.0, 1.0, "prune states that cannot improve the solution", true,
                         true};
const ParamInfo kBitRewire{"rewire_factor", 1.1, 1.0, 100.0, "scales the connection neighbourhood"};
const ParamInfo kBitPrune{"prune_threshold", 0.05, 0.0, 1.0,
                          "fractional cost change that triggers pruning (OMPL prune_threshold_as_fractional_cost_change)"};
const std::vector<ParamInfo> kBitParams{kBitRewire, kSamplesPerBatch, kKNearest, kPruning, kBitPrune, kOptimize};

std::vector<ParamInfo> abit_params() {
  std::vector<ParamInfo> p = kBitParams;
  p.insert(p.end() - 1, {{"initial_inflation_factor", 1e6, 1.0, 1e6, "heuristic inflation of the first search"},
                         {"inflation_scaling_parameter", 10.0, 1.0, 1e6, "how fast the inflation decays per batch"},
                         {"truncation_scaling_parameter", 5.0, 1.0, 1e6, "how fast the truncation decays per batch"}});
  return p;
}

PlannerEntry ompl_rrt_entry() {
  return {"ompl_rrt", "OMPL 1.5 RRT", {kStepOmpl, kGoalBias}, make_ompl<OmplAlgorithm::rrt>, {}, true};
}
PlannerEntry ompl_rrt_connect_entry() {
  return {"ompl_rrt_connect", "OMPL 1.5 RRTConnect (bidirectional)", {kStepOmpl},
          make_ompl<OmplAlgorithm::rrt_connect>, {}, true};
}
PlannerEntry ompl_rrt_star_entry() {
  return {"ompl_rrt_star", "OMPL 1.5 RRT*", {kStepOmpl, kGoalBias, kRewire, kOptimize},
          make_ompl<OmplAlgorithm::rrt_star>, {}, true};
}
PlannerEntry ompl_informed_rrt_star_entry() {
  return {"ompl_informed_rrt_star", "OMPL 1.5 Informed RRT*", {kStepOmpl, kGoalBias, kRewire, kOptimize},
          make_ompl<OmplAlgorithm::informed_rrt_star>, {}, true};
}
PlannerEntry ompl_sorrt_star_entry() {
  return {"ompl_sorrt_star",
          "OMPL 1.5 SORRT* (Informed RRT* drawing ordered batches of samples)",
          {kStepOmpl, kGoalBias, kRewire,
           {"batch_size", 100.0, 1.0, 1e6, "samples drawn and ordered by heuristic cost per batch", true}, kOptimize},
          make_ompl<OmplAlgorithm::sorrt_star>, {}, true};
}
PlannerEntry ompl_rrt_sharp_entry() {
  return {"ompl_rrt_sharp",
          "OMPL 1.5 RRT# (RRTsharp: RRT* rewiring by a replanning queue)",
          {kStepOmpl, kGoalBias, kRewire, kKNearest,
           {"update_children", 1.0, 0.0, 1.0, "propagate cost changes to the whole subtree", true, true},
           {"rejection_variant", 0.0, 0.0, 3.0, "OMPL's sample-rejection variant (0: none)", true},
           {"informed_sampling", 0.0, 0.0, 1.0, "sample the informed set after the first solution", true, true},
           kOptimize},
          make_ompl<OmplAlgorithm::rrt_sharp>, {}, true};
}
PlannerEntry ompl_lbtrrt_entry() {
  return {"ompl_lbtrrt",
          "OMPL 1.5 LBT-RRT (lower-bound tree RRT, asymptotically near-optimal)",
          {kStepOmpl, kGoalBias,
           {"epsilon", 0.4, 0.0, 10.0, "approximation factor: paths within (1 + epsilon) of optimal"}, kOptimize},
          make_ompl<OmplAlgorithm::lbtrrt>, {}, true};
}
// AIT* and LazyPRM* stop at their first solution and declare no
// `optimize`: they refine for long stretches without a collision check, so
// the iteration (motion check) limit would not bound their refinement.
PlannerEntry ompl_bit_star_entry() {
  return {"ompl_bit_star", "OMPL 1.5 BIT* (batch informed trees)", kBitParams, make_ompl<OmplAlgorithm::bit_star>,
          {}, true};
}
PlannerEntry ompl_abit_star_entry() {
  return {"ompl_abit_star", "OMPL 1.5 ABIT* (advanced BIT*: inflated and truncated searches)", abit_params(),
          make_ompl<OmplAlgorithm::abit_star>, {}, true};
}
PlannerEntry ompl_ait_star_entry() {
  return {"ompl_ait_star",
          "OMPL 1.5 AIT* (adaptively informed trees)",
          {{"rewire_factor", 1.0, 1.0, 100.0, "scales the connection neighbourhood"}, kSamplesPerBatch, kKNearest,
           kPruning},
          make_ompl<OmplAlgorithm::ait_star>, {}, true};
}
PlannerEntry ompl_prm_star_entry() {
  return {"ompl_prm_star", "OMPL 1.5 PRM* (roadmap, k-nearest connections; sampled in one thread)", {kOptimize},
          make_ompl<OmplAlgorithm::prm_star>, {}, true};
}
PlannerEntry ompl_lazy_prm_star_entry() {
  return {"ompl_lazy_prm_star", "OMPL 1.5 LazyPRM* (roadmap checked only along candidate paths)", {},
          make_ompl<OmplAlgorithm::lazy_prm_star>, {}, true};
}
PlannerEntry ompl_fmt_entry() {
  return {"ompl_fmt",
          "OMPL 1.5 FMT* (fast marching tree over a fixed batch of samples)",
          {{"num_samples", 1000.0, 2.0, 1e7, "states sampled before the search", true},
           {"radius_multiplier", 1.1, 0.1, 100.0, "scales the connection neighbourhood"}, kKNearest,
           {"cache_cc", 1.0, 0.0, 1.0, "remember the outcome of every motion check", true, true},
           {"heuristics", 0.0, 0.0, 1.0, "order the open set by cost-to-come plus cost-to-go", true, true},
           {"extended_fmt", 1.0, 0.0, 1.0, "add samples and continue when the batch finds no path", true, true}},
          make_ompl<OmplAlgorithm::fmt>, {}, true};
}
PlannerEntry ompl_kpiece1_entry() {
  return {"ompl_kpiece1",
          "OMPL 1.5 KPIECE1 (projection-grid exploration)",
          {kStepOmpl, kGoalBias,
           {"border_fraction", 0.9, 0.0, 1.0, "share of expansions from border cells of the projection grid"},
           {"failed_expansion_score_factor", 0.5, 0.0, 1.0, "score kept by a cell after a failed expansion"}},
          make_ompl<OmplAlgorithm::kpiece1>, {}, true};
}
// BiEST keeps OMPL's self-configured range: its trees grow by samples near
// a chosen state, and at 5 m they met within the thesis scenario's 20000
// motion checks in 42 of 50 seeds (all 50 at 20 m or at OMPL's range).
const ParamInfo kStepBiest{"step", 0.0, 0.0, 1e4,
                           "longest extension in metres (OMPL range); 0: OMPL's default, a fifth of the bounds' diagonal"};

PlannerEntry ompl_biest_entry() {
  return {"ompl_biest", "OMPL 1.5 BiEST (bidirectional expansive trees)", {kStepBiest},
          make_ompl<OmplAlgorithm::biest>, {}, true};
}
PlannerEntry ompl_sbl_entry() {
  return {"ompl_sbl", "OMPL 1.5 SBL (single-query bidirectional lazy trees)", {kStepOmpl},
          make_ompl<OmplAlgorithm::sbl>, {}, true};
}

const BuiltInPlanner kOmplRrt{50, ompl_rrt_entry};
const BuiltInPlanner kOmplRrtConnect{60, ompl_rrt_connect_entry};
const BuiltInPlanner kOmplRrtStar{70, ompl_rrt_star_entry};
const BuiltInPlanner kOmplInformedRrtStar{80, ompl_informed_rrt_star_entry};
const BuiltInPlanner kOmplSorrtStar{81, ompl_sorrt_star_entry};
const BuiltInPlanner kOmplRrtSharp{82, ompl_rrt_sharp_entry};
const BuiltInPlanner kOmplLbtrrt{83, ompl_lbtrrt_entry};
const BuiltInPlanner kOmplBitStar{84, ompl_bit_star_entry};
const BuiltInPlanner kOmplAbitStar{85, ompl_abit_star_entry};
const BuiltInPlanner kOmplAitStar{86, ompl_ait_star_entry};
const BuiltInPlanner kOmplPrmStar{87, ompl_prm_star_entry};
const BuiltInPlanner kOmplLazyPrmStar{88, ompl_lazy_prm_star_entry};
const BuiltInPlanner kOmplFmt{89, ompl_fmt_entry};
const BuiltInPlanner kOmplKpiece1{90, ompl_kpiece1_entry};
const BuiltInPlanner kOmplBiest{91, ompl_biest_entry};
const BuiltInPlanner kOmplSbl{92, ompl_sbl_entry};

}  // namespace

}  // namespace sarbench
