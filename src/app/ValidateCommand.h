#pragma once
// `railcar validate`: the validation suite (src/validation/) on the command line.
#include <string>

namespace CLI {
class App;
}

namespace railcar::app {

struct ValidateOptions {
  std::string vehicle;                 // empty: models/boxcar70.yaml
  std::string engines = "closedform,simbody";   // comma-separated
  std::string cases;                   // empty: models/validation
  std::string report;                  // empty: no report; else DIR/validation.md, .json, figures
  bool json = false;
  int jobs = 0;
  std::string closedform_variant = "paper";   // paper | corrected
  std::string carbody;                 // empty: the vehicle file's carbody.model
};

/// Adds the subcommand to `app`; the options live in `options`.
CLI::App* addValidateCommand(CLI::App& app, ValidateOptions& options);

/// Runs it: exit code 0 if every quantity expected to pass did, 1 otherwise.
int runValidateCommand(const ValidateOptions& options);

}  // namespace railcar::app
