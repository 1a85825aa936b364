#pragma once
// Text for LaTeX: the ten special characters made literal.
#include <string>

namespace sarbench {

std::string latex_escape(const std::string& text);

}  // namespace sarbench
