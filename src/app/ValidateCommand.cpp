#include "app/ValidateCommand.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>

#include "core/Error.h"
#include "model/VehicleLoader.h"
#include "output/CsvWriter.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"
#include "validation/Validation.h"

namespace railcar::app {

CLI::App* addValidateCommand(CLI::App& app, ValidateOptions& o) {
  auto* cmd = app.add_subcommand(
      "validate", "run the paper's published cases (models/validation/*.yaml) and judge each quantity against its band");
  cmd->add_option("--vehicle", o.vehicle, "vehicle file (default: models/boxcar70.yaml)");
  cmd->add_option("--engine", o.engine, "dynamics engine: closedform | simbody")
      ->check(CLI::IsMember(engineNames()))
      ->capture_default_str();
  cmd->add_option("--cases", o.cases, "folder of validation case files (default: models/validation)");
  cmd->add_option("--report", o.report,
                  "write DIR/validation.md and DIR/validation.json (railcar validate --report docs/ writes docs/validation.md)");
  cmd->add_option("--jobs", o.jobs, "threads for the sweeps (default: all cores)");
  cmd->add_flag("--json", o.json, "print JSON instead of the table");
  return cmd;
}

int runValidateCommand(const ValidateOptions& o) {
  const VehicleParameters vehicle = loadVehicle(resolveVehiclePath(o.vehicle));
  const std::string dir = o.cases.empty() ? modelsDirectory() + "/validation" : o.cases;
  const auto cases = validation::loadCases(dir);
  const bool tty = isatty(STDERR_FILENO);
  const auto report = validation::run(cases, vehicle, o.engine, IntegratorOptions{}, o.jobs,
                                      [tty](const std::string& what) {
                                        if (tty) std::cerr << "validate: " << what << "\n";
                                      });
  if (o.json)
    std::cout << validation::reportJson(report).dump(2) << "\n";
  else
    std::cout << validation::formatReportTable(report);
  if (!o.report.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.report, ec);
    if (ec) throw Error("--report: cannot create directory '" + o.report + "': " + ec.message());
    writeTextFileAtomically(o.report + "/validation.md", validation::reportMarkdown(report, cases));
    writeTextFileAtomically(o.report + "/validation.json", validation::reportJson(report).dump(2) + "\n");
  }
  return report.unexpected_failures() == 0 ? 0 : 1;
}

}  // namespace railcar::app
