#pragma once
// The analysis subcommands of the sarbench CLI (report, compare, export,
// plot). They are registered on the main CLI11 app and run after parsing.
#include <memory>

namespace CLI {
class App;
}

namespace sarbench {

class AnalysisCommands {
 public:
  explicit AnalysisCommands(CLI::App& app);
  ~AnalysisCommands();
  // True when one of the analysis subcommands was given.
  bool selected() const;
  // Runs it; returns the process exit code (0 ok, 1 regression or
  // failure, 2 bad input).
  int run();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sarbench
