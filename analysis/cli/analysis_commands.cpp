#include "analysis/cli/analysis_commands.hpp"

#include <CLI/CLI.hpp>

namespace sarbench {

struct AnalysisCommands::State {
  CLI::App* app = nullptr;
};

AnalysisCommands::AnalysisCommands(CLI::App& app) : state_(std::make_unique<State>()) { state_->app = &app; }
AnalysisCommands::~AnalysisCommands() = default;

bool AnalysisCommands::selected() const { return false; }

int AnalysisCommands::run() { return 2; }

}  // namespace sarbench
