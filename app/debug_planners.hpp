#pragma once
// Test hook: planners that misbehave on purpose, registered only when the
// environment has SARBENCH_DEBUG_PLANNERS=1 (the worker processes inherit
// it). They exercise the runner's isolation (crash, timeout, memory).
namespace sarbench {

// Registers the debug planners when SARBENCH_DEBUG_PLANNERS=1.
void register_debug_planners_if_enabled();

}  // namespace sarbench
