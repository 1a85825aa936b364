#pragma once
// Text for LaTeX: the ten special characters made literal, and < > |,
// which the default OT1 encoding would print as other glyphs; "--" stays
// two hyphens (an option's name), not an en dash.
#include <string>

namespace sarbench {

std::string latex_escape(const std::string& text);

}  // namespace sarbench
