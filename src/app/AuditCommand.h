#pragma once
// `railcar audit`: the acceleration-level cross-check of two engines (src/analysis/Audit.h).
#include <string>

#include "app/CommonOptions.h"

namespace CLI {
class App;
}

namespace railcar::app {

struct AuditOptions {
  ModelOptions model;
  std::string engines = "closedform,simbody";   // REFERENCE,OTHER
  int states = 10;
  double amplitude = 1e-6;
  unsigned seed = 1;
  bool first_order = false;
  bool json = false;
};

CLI::App* addAuditCommand(CLI::App& app, AuditOptions& options);
int runAuditCommand(const AuditOptions& options);

/// "A,B" -> {A, B}, both in engineNames(); throws railcar::Error naming --engines.
std::pair<std::string, std::string> parseEnginePair(const std::string& text);

}  // namespace railcar::app
