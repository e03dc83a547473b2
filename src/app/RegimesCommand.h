#pragma once
// `railcar regimes` (docs/regimes.md, docs/cli.md): the service-worthiness study of a suite
// file (every regime x speed case in parallel, judged against its criteria), written to
// DIR/results.json, DIR/report.md, DIR/figures/*.png and DIR/worst_cases/*.csv; or, with
// --compare DIR_A DIR_B, two such results side by side. With --verify-with ENGINE the governing
// cases are rerun on ENGINE (results.json "verification"). Exit status: 0 when every judged
// criterion passes, 1 when any fails, 2 on an error (nothing written), 3 when a verified case's
// verdict differs on the reference engine (whatever the study's verdict).
#include <string>
#include <vector>

#include "app/CommonOptions.h"

namespace CLI {
class App;
}

namespace railcar::app {

struct RegimesOptions {
  std::string suite;
  ModelOptions model;
  std::optional<double> rtol;
  int jobs = 0;
  std::string out;
  bool json = false;
  bool quiet = false;
  bool no_plots = false;
  std::vector<std::string> compare;   // DIR_A DIR_B
  VerifyChoice verify;                // --verify-with, --verify-cases
};

CLI::App* addRegimesCommand(CLI::App& app, RegimesOptions& options);
/// Never throws: errors are printed and give exit status 2.
int runRegimesCommand(const RegimesOptions& options);

}  // namespace railcar::app
