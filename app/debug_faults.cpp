// `debug_fault`: plans like `rrt` (step 5, goal bias 0.05), except on the
// trials it picks (seed % fault_every == 0), where it misbehaves by `mode`:
// 1 SIGSEGV, 2 abort(), 3 throws a non-std exception (uncaught: terminate),
// 4 hangs ignoring its termination condition, 5 allocates and touches
// allocate_mb megabytes. It asks for a worker process like OMPL planners do.
// The `debug_fault` pattern flies a parallel track, or misbehaves on every
// trial by the same modes; it asks for a worker process too (a pattern not
// known to be safe).
#include "app/debug_faults.hpp"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "core/coverage/pattern_registry.hpp"
#include "core/planners/planner_registry.hpp"
#include "core/planners/rrt_planner.hpp"

namespace sarbench {

namespace {

class DebugFaultPlanner final : public Planner {
 public:
  DebugFaultPlanner(int mode, std::uint64_t every, double allocate_mb)
      : mode_(mode), every_(every), allocate_mb_(allocate_mb) {}

  PlanResult plan(const PlanRequest& request, CollisionChecker& checker) override {
    if (mode_ != 0 && request.seed % every_ == 0) misbehave(mode_, allocate_mb_);
    return RrtPlanner(5.0, 0.05).plan(request, checker);
  }

  static void misbehave(int mode, double allocate_mb) {
    switch (mode) {
      case 1:
        std::raise(SIGSEGV);
        break;
      case 2:
        std::abort();
      case 3:
        throw 42;  // not a std::exception: nothing catches it
      case 4:
        for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
      case 5: {
        std::vector<char> block(static_cast<std::size_t>(allocate_mb * 1024 * 1024));
        std::memset(block.data(), 1, block.size());
        volatile char sink = block[block.size() / 2];
        (void)sink;
        break;
      }
      default:
        break;
    }
  }

 private:
  int mode_;
  std::uint64_t every_;
  double allocate_mb_;
};

std::unique_ptr<Planner> make_debug_fault(const ParamValues& v) {
  return std::make_unique<DebugFaultPlanner>(static_cast<int>(v.at("mode")), static_cast<std::uint64_t>(v.at("fault_every")),
                                             v.at("allocate_mb"));
}

class DebugFaultPattern final : public CoveragePattern {
 public:
  DebugFaultPattern(int mode, double allocate_mb) : mode_(mode), allocate_mb_(allocate_mb) {}
  Waypoints plan(const CoverageRequest& request) const override {
    DebugFaultPlanner::misbehave(mode_, allocate_mb_);
    return find_pattern("parallel_line")->make({})->plan(request);
  }

 private:
  int mode_;
  double allocate_mb_;
};

std::unique_ptr<CoveragePattern> make_debug_fault_pattern(const ParamValues& v) {
  return std::make_unique<DebugFaultPattern>(static_cast<int>(v.at("mode")), v.at("allocate_mb"));
}

}  // namespace

void register_debug_faults_if_enabled() {
  const char* env = std::getenv("SARBENCH_DEBUG_PLANNERS");
  if (env == nullptr || std::string(env) != "1") return;
  register_planner({"debug_fault",
                    "test hook: rrt that crashes, hangs or allocates on the trials with seed % fault_every == 0",
                    {{"mode", 0.0, 0.0, 5.0, "0 none, 1 SIGSEGV, 2 abort, 3 uncaught exception, 4 hang, 5 allocate", true},
                     {"fault_every", 1.0, 1.0, 1e9, "misbehave when seed % fault_every == 0", true},
                     {"allocate_mb", 1024.0, 1.0, 1e6, "mode 5: megabytes to allocate and touch"}},
                    make_debug_fault,
                    {},
                    true});
  PatternEntry pattern{"debug_fault",
                       "test hook: a parallel track that crashes, hangs or allocates first",
                       {{"mode", 0.0, 0.0, 5.0, "0 none, 1 SIGSEGV, 2 abort, 3 uncaught exception, 4 hang, 5 allocate", true},
                        {"allocate_mb", 1024.0, 1.0, 1e6, "mode 5: megabytes to allocate and touch"}},
                       true,
                       make_debug_fault_pattern,
                       /*directional=*/true};
  pattern.process_isolation = true;
  register_pattern(std::move(pattern));
}

}  // namespace sarbench
