#include "app/ValidateCommand.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "app/CommonOptions.h"
#include "app/Plotting.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "model/VehicleLoader.h"
#include "output/CsvWriter.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"
#include "track/TrackSpecLoader.h"
#include "validation/Validation.h"

namespace railcar::app {

namespace {

/// Figures of the report, drawn by tools/plot.py into REPORT/figures/validation/: per case the
/// quantities (paper value with its data band, railcar's values with their uncertainty bars),
/// and for cases with report_figures the overview of the run and the sweep. Nothing (and a
/// note) when plotting is unavailable.
std::vector<std::pair<std::string, std::string>> drawFigures(const std::string& artifacts, const std::string& report,
                                                             const std::vector<validation::Case>& cases,
                                                             const std::vector<validation::Report>& reports) {
  namespace fs = std::filesystem;
  std::vector<std::pair<std::string, std::string>> figures;
  const std::string target = report + "/figures/validation";
  fs::create_directories(target);
  if (plotDirectory("validation", artifacts, std::cerr) != PlotStatus::Plotted) return figures;
  for (const auto& c : cases) {
    const std::string png = "quantities-" + c.name + ".png";
    if (!fs::exists(artifacts + "/plots/" + png)) continue;
    fs::copy_file(artifacts + "/plots/" + png, target + "/" + png, fs::copy_options::overwrite_existing);
    figures.push_back({"figures/validation/" + png,
                       c.title + ": paper value with its data band (+-2 u_D) and railcar's values with "
                                 "+-2 sqrt(u_input^2 + u_num^2), per engine and reading"});
  }
  for (const auto& c : cases)
    for (const auto& rep : reports) {
      if (!c.report_figures || !rep.reading.empty()) continue;
      const std::string dir = artifacts + "/" + c.name + "-" + rep.engine;
      if (plotDirectory("run", dir, std::cerr) != PlotStatus::Plotted) return figures;
      const std::string run_png = c.name + "-" + rep.engine + "-overview.png";
      fs::copy_file(dir + "/plots/overview.png", target + "/" + run_png, fs::copy_options::overwrite_existing);
      figures.push_back({"figures/validation/" + run_png, c.title + ": main channels, engine " + rep.engine});
      if (fs::exists(dir + "/sweep.json") && plotDirectory("sweep", dir, std::cerr) == PlotStatus::Plotted) {
        const std::string sweep_png = c.name + "-" + rep.engine + "-sweep.png";
        fs::copy_file(dir + "/plots/sweep.png", target + "/" + sweep_png, fs::copy_options::overwrite_existing);
        figures.push_back({"figures/validation/" + sweep_png, c.title + ": response against speed, engine " + rep.engine});
      }
    }
  return figures;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> parseAssignments(const std::string& text, const std::string& option) {
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw Error(option + ": expected KEY=VALUE[,KEY=VALUE...], got '" + item + "'");
    out.push_back({item.substr(0, eq), item.substr(eq + 1)});
  }
  if (out.empty()) throw Error(option + ": expected KEY=VALUE[,KEY=VALUE...], got '" + text + "'");
  return out;
}

CLI::App* addValidateCommand(CLI::App& app, ValidateOptions& o) {
  auto* cmd = app.add_subcommand(
      "validate", "run the paper's published cases (models/validation/*.yaml): per quantity E = railcar - paper "
                  "against the validation uncertainty u_val (input, numerical and data uncertainty, "
                  "docs/validation.md); exit 1 only for a regression against the recorded results");
  cmd->add_option("--vehicle", o.vehicle, "vehicle file (default: models/boxcar70.yaml)");
  cmd->add_option("--engines", o.engines,
                  "engines to validate, comma-separated (" + engineNameList() + "); --json reports the first")
      ->capture_default_str();
  cmd->add_option("--cases", o.cases, "folder of validation case files (default: models/validation)");
  cmd->add_option("--report", o.report,
                  "write DIR/validation.md, DIR/validation.json and DIR/figures/validation/*.png "
                  "(railcar validate --report docs/ writes docs/validation.md; DIR/validation-findings.md, "
                  "if present, is included)");
  cmd->add_option("--jobs", o.jobs, "threads for the runs (default: all cores)");
  cmd->add_option("--closedform-variant", o.closedform_variant,
                  "equations of the closedform engine: paper | corrected (docs/crosscheck.md)")
      ->check(CLI::IsMember(engineOption("closedform_variant").values))
      ->capture_default_str();
  cmd->add_option("--carbody", o.carbody,
                  "car-body model: rigid | torsional-two-mass | beam (simbody only, docs/flexible.md); "
                  "default: the vehicle file's carbody.model")
      ->check(CLI::IsMember({"rigid", "torsional-two-mass", "beam"}));
  cmd->add_option("--inputs", o.inputs,
                  "lost parameters and their ranges for u_input (default: models/lost_parameters.yaml)");
  cmd->add_option("--lhs-samples", o.lhs_samples, "Latin-hypercube samples (default: the inputs file's)")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--uncertainty-engine", o.uncertainty_engine,
                  "engine that propagates the input uncertainty (closedform: about 0.5 s per 15-s run)")
      ->check(CLI::IsMember(engineNames()))
      ->capture_default_str();
  cmd->add_flag("--no-input-uncertainty", o.no_input_uncertainty, "u_input = 0 (numerical and data uncertainty only)");
  cmd->add_option("--reading", o.readings,
                  "KEY=VALUE[,KEY=VALUE]: also validate with these parameter values (e.g. the other reading "
                  "truck.track_spring_lateral_offset_in=28.25), shown side by side; repeatable");
  cmd->add_option("--track", o.track,
                  "run every case on this track instead of its own (a geometry file, a track spec file or a name "
                  "in models/tracks; docs/track.md): the model's values beside the paper's, which were published for "
                  "the paper's rail joints, so no regression check (exit 0) and no --record");
  cmd->add_flag("--record", o.record,
                "write this run's verdicts (documented readings) into the case files' `recorded:` keys");
  cmd->add_flag("--json", o.json,
                "print {\"quantities\": [{\"case\", \"name\", \"paper\", \"railcar\", \"E\", \"u_val\", "
                "\"consistent\"}], \"consistent_count\", \"total\"} for the first engine instead of the table");
  return cmd;
}

int runValidateCommand(const ValidateOptions& o) {
  const std::vector<std::string> engines = parseEngineList(o.engines);
  EngineSettings settings;
  settings.closedform_variant = parseVariant(o.closedform_variant, "--closedform-variant");
  const validation::ParameterSpace space(resolveVehiclePath(o.vehicle));
  std::optional<TrackSpec> track;
  if (!o.track.empty()) {
    if (o.record) throw Error("--record: the recorded verdicts are for the cases' own tracks; not with --track");
    track = trackFromArgument(o.track, tracksDirectory());
  }
  validation::Overrides base;
  if (!o.carbody.empty()) base["carbody.model"] = o.carbody;
  std::vector<validation::Overrides> readings{base};
  for (const auto& r : o.readings) {
    validation::Overrides x = base;
    for (const auto& [k, v] : parseAssignments(r, "--reading")) {
      space.checkKey(k);
      x[k] = v;
    }
    readings.push_back(x);
  }
  space.vehicle(base);   // reports a bad vehicle file before any run
  const std::string dir = o.cases.empty() ? modelsDirectory() + "/validation" : o.cases;
  const auto cases = validation::loadCases(dir);
  validation::InputSet inputs;
  const bool with_inputs = !o.no_input_uncertainty;
  if (with_inputs) {
    inputs = validation::loadInputSet(o.inputs.empty() ? modelsDirectory() + "/lost_parameters.yaml" : o.inputs);
    if (o.lhs_samples >= 0) inputs.lhs_samples = o.lhs_samples;
    for (const auto& p : inputs.parameters)
      for (const auto& c : cases) space.checkKey(p.key, resolveScenarioPath(c.scenario));
  }
  const bool tty = isatty(STDERR_FILENO);
  std::string artifacts;
  if (!o.report.empty()) {
    artifacts = (std::filesystem::temp_directory_path() / ("railcar-validate-" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(artifacts);
  }
  std::vector<validation::Report> reports;
  for (const auto& reading : readings) {
    std::string rlabel;
    for (const auto& [k, v] : reading) rlabel += (rlabel.empty() ? "" : ",") + k + "=" + v;
    std::vector<std::vector<validation::InputUncertainty>> u_input;
    if (with_inputs) {
      validation::EvaluationSettings us;
      us.engine = o.uncertainty_engine;
      us.engine_settings = settings;
      us.integrator = defaultIntegratorOptions(o.uncertainty_engine);
      us.overrides = reading;
      us.track = track;
      u_input = validation::propagateInputs(cases, space, inputs, us, o.jobs, [tty, rlabel](const std::string& what) {
        if (tty) std::cerr << "validate" << (rlabel.empty() ? "" : " (" + rlabel + ")") << ": " << what << "\n";
      });
    }
    for (const std::string& engine : engines) {
      validation::EvaluationSettings es;
      es.engine = engine;
      es.engine_settings = settings;
      es.integrator = defaultIntegratorOptions(engine);
      es.overrides = reading;
      es.track = track;
      es.jobs = o.jobs;
      es.artifacts = reading == base ? artifacts : "";
      reports.push_back(validation::run(cases, space, es, u_input, [tty, engine](const std::string& what) {
        if (tty) std::cerr << "validate (" << engine << "): " << what << "\n";
      }));
      if (!o.json) std::cout << validation::formatReportTable(reports.back()) << "\n";
    }
  }
  int regressions = 0;
  nlohmann::json all = nlohmann::json::array();
  for (const auto& r : reports) {
    if (!track) regressions += r.regressions();   // the recorded verdicts are for the paper's track
    all.push_back(validation::reportJson(r));
  }
  if (o.json) std::cout << validation::verdictJson(reports.front()).dump(2) << "\n";
  if (o.record) validation::recordResults(cases, reports);
  if (!o.report.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.report, ec);
    if (ec) throw Error("--report: cannot create directory '" + o.report + "': " + ec.message());
    const nlohmann::json doc = {{"coverage_factor", validation::kCoverageFactor},
                                {"regressions", regressions},
                                {"reports", all}};
    writeTextFileAtomically(artifacts + "/validation.json", doc.dump(2) + "\n");
    const auto figures = drawFigures(artifacts, o.report, cases, reports);
    std::string notes;
    if (std::ifstream in(o.report + "/validation-findings.md"); in) {
      std::stringstream ss;
      ss << in.rdbuf();
      notes = ss.str();
    }
    writeTextFileAtomically(o.report + "/validation.md",
                            validation::reportMarkdown(reports, cases, with_inputs ? &inputs : nullptr, notes, figures));
    writeTextFileAtomically(o.report + "/validation.json", doc.dump(2) + "\n");
    std::filesystem::remove_all(artifacts, ec);
  }
  if (regressions > 0)
    std::cerr << "railcar validate: " << regressions
              << " quantities recorded as consistent in their case files are no longer consistent\n";
  return regressions == 0 ? 0 : 1;
}

}  // namespace railcar::app
