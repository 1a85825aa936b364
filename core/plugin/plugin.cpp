#include "core/plugin/plugin.hpp"

namespace sarbench {

const char* plugin_abi_version() { return SARBENCH_PLUGIN_ABI_STRING; }

}  // namespace sarbench
