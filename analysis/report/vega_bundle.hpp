#pragma once
// Debian's libjs-vega ships Vega as separate UMD modules (no one-file
// bundle). The results page inlines the ones its charts need, each wrapped
// as a CommonJS module and required by name, so that the page is one
// self-contained file that loads nothing at view time.
#include <string>

namespace sarbench {

// Where libjs-vega installs the modules.
inline constexpr const char* kVegaDirectory = "/usr/share/javascript";

// Script text that defines `window.vega` (the modules' exports merged, the
// transforms registered as Vega's own bundle does). Throws
// AnalysisInputError naming the package when a module file is missing.
std::string vega_bundle_script(const std::string& javascript_dir = kVegaDirectory);

}  // namespace sarbench
