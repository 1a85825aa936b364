#pragma once
// Bad input to an analysis subcommand (unreadable or malformed results, a
// different schema, an unknown column). The CLI prints it on one line and
// exits with code 2.
#include <stdexcept>
#include <string>

namespace sarbench {

class AnalysisInputError : public std::runtime_error {
 public:
  explicit AnalysisInputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace sarbench
