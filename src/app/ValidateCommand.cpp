#include "app/ValidateCommand.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "app/CommonOptions.h"
#include "app/Plotting.h"
#include "core/Error.h"
#include "model/VehicleLoader.h"
#include "output/CsvWriter.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"
#include "validation/Validation.h"

namespace railcar::app {

namespace {

/// Figures of the report: for each case with a sweep, its sweep per engine; for each case,
/// the overview of its run per engine. Drawn by tools/plot.py from the artifacts, copied to
/// REPORT/figures/validation/. Nothing (and a note) when plotting is unavailable.
std::vector<std::pair<std::string, std::string>> drawFigures(const std::string& artifacts, const std::string& report,
                                                             const std::vector<validation::Case>& cases,
                                                             const std::vector<std::string>& engines) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> figures;
  const std::string target = report + "/figures/validation";
  fs::create_directories(target);
  for (const auto& c : cases)
    for (const auto& e : engines) {
      if (!c.report_figures) continue;
      const std::string dir = artifacts + "/" + c.name + "-" + e;
      const bool sweep = fs::exists(dir + "/sweep.json");
      // one overview per case and engine, and the sweep where there is one
      if (plotDirectory("run", dir, std::cerr) != PlotStatus::Plotted) return figures;
      const std::string run_png = c.name + "-" + e + "-overview.png";
      fs::copy_file(dir + "/plots/overview.png", target + "/" + run_png, fs::copy_options::overwrite_existing);
      figures.push_back({"figures/validation/" + run_png, c.title + ": main channels, engine " + e});
      if (sweep && plotDirectory("sweep", dir, std::cerr) == PlotStatus::Plotted) {
        const std::string sweep_png = c.name + "-" + e + "-sweep.png";
        fs::copy_file(dir + "/plots/sweep.png", target + "/" + sweep_png, fs::copy_options::overwrite_existing);
        figures.push_back({"figures/validation/" + sweep_png, c.title + ": response against speed, engine " + e});
      }
    }
  return figures;
}

}  // namespace

CLI::App* addValidateCommand(CLI::App& app, ValidateOptions& o) {
  auto* cmd = app.add_subcommand(
      "validate", "run the paper's published cases (models/validation/*.yaml) and judge each quantity against its band");
  cmd->add_option("--vehicle", o.vehicle, "vehicle file (default: models/boxcar70.yaml)");
  cmd->add_option("--engines", o.engines, "engines to validate, comma-separated (closedform, simbody)")
      ->capture_default_str();
  cmd->add_option("--cases", o.cases, "folder of validation case files (default: models/validation)");
  cmd->add_option("--report", o.report,
                  "write DIR/validation.md, DIR/validation.json and DIR/figures/validation/*.png "
                  "(railcar validate --report docs/ writes docs/validation.md)");
  cmd->add_option("--jobs", o.jobs, "threads for the sweeps (default: all cores)");
  cmd->add_option("--closedform-variant", o.closedform_variant,
                  "equations of the closedform engine: paper | corrected (docs/crosscheck.md)")
      ->check(CLI::IsMember({"paper", "corrected"}))
      ->capture_default_str();
  cmd->add_option("--carbody", o.carbody,
                  "car-body model: rigid | torsional-two-mass | beam (simbody only, docs/flexible.md); "
                  "default: the vehicle file's carbody.model")
      ->check(CLI::IsMember({"rigid", "torsional-two-mass", "beam"}));
  cmd->add_flag("--json", o.json, "print JSON instead of the table");
  return cmd;
}

int runValidateCommand(const ValidateOptions& o) {
  const std::vector<std::string> engines = parseEngineList(o.engines);
  EngineSettings settings;
  settings.closedform_variant = parseVariant(o.closedform_variant, "--closedform-variant");
  VehicleParameters vehicle = loadVehicle(resolveVehiclePath(o.vehicle));
  if (!o.carbody.empty()) vehicle.carbody.model = parseCarBodyModel(o.carbody, "--carbody");
  const std::string dir = o.cases.empty() ? modelsDirectory() + "/validation" : o.cases;
  const auto cases = validation::loadCases(dir);
  const bool tty = isatty(STDERR_FILENO);
  std::string artifacts;
  if (!o.report.empty()) {
    artifacts = (std::filesystem::temp_directory_path() / ("railcar-validate-" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(artifacts);
  }
  std::vector<validation::Report> reports;
  int unexpected = 0;
  nlohmann::json all = nlohmann::json::array();
  for (const std::string& engine : engines) {
    reports.push_back(validation::run(cases, vehicle, engine, defaultIntegratorOptions(engine), o.jobs,
                                      [tty, engine](const std::string& what) {
                                        if (tty) std::cerr << "validate (" << engine << "): " << what << "\n";
                                      },
                                      artifacts, settings));
    unexpected += reports.back().unexpected_failures();
    all.push_back(validation::reportJson(reports.back()));
    if (!o.json) std::cout << validation::formatReportTable(reports.back()) << "\n";
  }
  const nlohmann::json doc = {{"unexpected_failures", unexpected}, {"engines", all}};
  if (o.json) std::cout << doc.dump(2) << "\n";
  if (!o.report.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.report, ec);
    if (ec) throw Error("--report: cannot create directory '" + o.report + "': " + ec.message());
    std::vector<std::string> labels;   // the engines' own names (the artifact folders)
    for (const auto& r : reports) labels.push_back(r.engine);
    const auto figures = drawFigures(artifacts, o.report, cases, labels);
    writeTextFileAtomically(o.report + "/validation.md", validation::reportMarkdown(reports, cases, figures));
    writeTextFileAtomically(o.report + "/validation.json", doc.dump(2) + "\n");
    std::filesystem::remove_all(artifacts, ec);
  }
  return unexpected == 0 ? 0 : 1;
}

}  // namespace railcar::app
