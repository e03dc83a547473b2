#pragma once
// The analysis subcommands of the command line (docs/analysis.md, docs/cli.md):
//   railcar spectrum  Fourier amplitude spectrum, Welch PSD, band RMS, the paper's FREQ
//   railcar sweep     a scenario at a list of speeds, in parallel; critical speed
//   railcar modes     linear modes about the static equilibrium
// Cli.cpp adds them to its CLI11 app and runs the one that was selected.
#include <memory>

namespace CLI {
class App;
}

namespace railcar::app {

class AnalysisCommands {
 public:
  /// Adds the subcommands (with their options) to `app`.
  explicit AnalysisCommands(CLI::App& app);
  ~AnalysisCommands();
  AnalysisCommands(const AnalysisCommands&) = delete;
  AnalysisCommands& operator=(const AnalysisCommands&) = delete;

  /// True if one of these subcommands was selected on the parsed command line.
  bool selected() const;
  /// Runs the selected subcommand; returns the exit code. Throws railcar::Error
  /// (printed by the caller) for a bad option value or a failing run.
  int run();

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace railcar::app
