// Must compile: the includes each layer may use (the control for the
// forbidden probes, so a broken probe setup cannot pass the test).
#include "analysis/results_set.hpp"
#include "core/coverage/pattern_registry.hpp"
#include "result_format/columns.hpp"
