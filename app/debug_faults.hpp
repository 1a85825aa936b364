#pragma once
// Test hook: a planner and a coverage pattern that misbehave on purpose,
// registered only when the environment has SARBENCH_DEBUG_PLANNERS=1 (the
// worker processes inherit it). They exercise the runner's isolation
// (crash, timeout, memory).
namespace sarbench {

// Registers the `debug_fault` planner and pattern when SARBENCH_DEBUG_PLANNERS=1.
void register_debug_faults_if_enabled();

}  // namespace sarbench
