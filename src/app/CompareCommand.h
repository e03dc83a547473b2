#pragma once
// `railcar compare`: the same scenario on two engines, channel by channel
// (src/analysis/Compare.h).
#include <string>

#include "app/CommonOptions.h"

namespace CLI {
class App;
}

namespace railcar::app {

struct CompareOptions {
  ModelOptions model;
  IntegratorChoice integrator;
  std::string engines = "closedform,simbody";   // REFERENCE,OTHER (one engine with --reference-carbody)
  std::string reference_carbody;                // car body of the reference run (docs/flexible.md)
  std::string out;                              // empty: out/compare-SCENARIO
  int top = 20;
  bool plot = false;
  bool quiet = false;
};

CLI::App* addCompareCommand(CLI::App& app, CompareOptions& options);
int runCompareCommand(const CompareOptions& options);

}  // namespace railcar::app
