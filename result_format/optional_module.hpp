#pragma once
// The optional modules (shared libraries opened on first use, so that GDAL
// stays out of every program that never reads or writes a GIS file): the
// readers in experiments/ and the writers in analysis/ load theirs here.
#include <string>

namespace sarbench {

// Opens `file` beside the executable (the build tree), in ../lib (an
// install), then on the loader's search path; the environment variable
// `override_env`, when set, is tried first. A candidate counts only if it
// exports `required_symbol`. Returns the handle, or null with `failure`
// saying why the last candidate was refused.
void* open_optional_module(const std::string& file, const char* override_env, const char* required_symbol,
                           std::string& failure);

}  // namespace sarbench
