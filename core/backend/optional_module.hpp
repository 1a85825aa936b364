#pragma once
// The optional modules: shared libraries opened on first use, so that a
// program loads GDAL only when it reads or writes a GIS file (the readers in
// experiments/, the writers in analysis/) and FCL and OMPL only when it plans
// a reach trial (reach_backend.hpp).
#include <string>

namespace sarbench {

// Opens `file` beside the executable (the build tree), in ../lib (an
// install), beside libsarbench_core.so (for a program elsewhere that links
// it), then on the loader's search path; the environment variable
// `override_env`, when set, is tried first. A candidate counts only if it
// exports `required_symbol`. Returns the handle, or null with `failure`
// saying why the last candidate was refused.
void* open_optional_module(const std::string& file, const char* override_env, const char* required_symbol,
                           std::string& failure);

}  // namespace sarbench
