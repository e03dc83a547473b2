#include "app/CalibrateCommand.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <yaml-cpp/yaml.h>

#include "app/CommonOptions.h"
#include "core/Error.h"
#include "core/YamlReader.h"
#include "engines/EngineRegistry.h"
#include "output/CsvWriter.h"
#include "scenario/ScenarioLoader.h"
#include "validation/Calibration.h"

namespace railcar::app {

namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string s; std::getline(in, s, ',');)
    if (!s.empty()) out.push_back(s);
  return out;
}

double boundNumber(const std::string& text, const std::string& key) {
  if (auto v = yaml::parseNumber(YAML::Load(text)); v && std::isfinite(*v)) return *v;
  throw Error("--bounds " + key + ": '" + text + "' is not a number");
}

}  // namespace

CLI::App* addCalibrateCommand(CLI::App& app, CalibrateOptions& o) {
  auto* cmd = app.add_subcommand(
      "calibrate",
      "identify model parameters from validation cases: minimise the residuals (railcar - paper) / u_D of the "
      "cases' quantities (Ceres Levenberg-Marquardt, finite differences in parallel); writes the calibrated "
      "vehicle file and calibration.json (docs/validation.md)");
  cmd->add_option("--case", o.cases, "validation case file (models/validation/FILE.yaml); repeat to fit several together")
      ->required();
  cmd->add_option("--params", o.params,
                  "KEY[,KEY...]: dotted keys of the vehicle file (e.g. suspension.travel_to_solid_in) or "
                  "scenario.KEY of the cases' scenario")
      ->required();
  cmd->add_option("--bounds", o.bounds,
                  "KEY=LO:HI[,KEY=LO:HI...] (default: >= 0 for a positive start value, else unbounded)");
  cmd->add_option("--out", o.out, "output directory: DIR/vehicle.yaml (calibrated) and DIR/calibration.json")->required();
  cmd->add_option("--vehicle", o.vehicle, "vehicle file to start from (default: models/boxcar70.yaml)");
  cmd->add_option("--engine", o.engine, "engine that runs the model (closedform: about 0.5 s per 15-s run)")
      ->check(CLI::IsMember(engineNames()))
      ->capture_default_str();
  cmd->add_option("--closedform-variant", o.closedform_variant, "paper | corrected (docs/crosscheck.md)")
      ->check(CLI::IsMember(engineOption("closedform_variant").values))
      ->capture_default_str();
  cmd->add_option("--jobs", o.jobs, "threads for the finite differences (default: all cores)");
  cmd->add_option("--max-iterations", o.max_iterations, "Levenberg-Marquardt iterations before giving up")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--relative-step", o.relative_step, "finite-difference step relative to the parameter value")
      ->check(CLI::Range(1e-6, 0.5))
      ->capture_default_str();
  cmd->add_flag("--json", o.json,
                "print {\"parameters\": {KEY: {\"value\", \"std_error\"}}, \"residual_before\", \"residual_after\", "
                "\"correlation\": [[...]]} instead of the table");
  return cmd;
}

int runCalibrateCommand(const CalibrateOptions& o) {
  const validation::ParameterSpace space(resolveVehiclePath(o.vehicle));
  std::vector<validation::Case> cases;
  for (const auto& f : o.cases) cases.push_back(validation::loadCase(f));
  std::vector<validation::CalibrationParameter> params;
  for (const auto& key : splitList(o.params)) {
    for (const auto& c : cases) space.checkKey(key, resolveScenarioPath(c.scenario));
    params.push_back({key, std::nullopt, std::nullopt});
  }
  if (params.empty()) throw Error("--params: expected KEY[,KEY...], got '" + o.params + "'");
  std::vector<bool> bounded(params.size(), false);
  for (const auto& item : splitList(o.bounds)) {
    const auto eq = item.find('='), colon = item.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos)
      throw Error("--bounds: expected KEY=LO:HI[,KEY=LO:HI...], got '" + item + "'");
    const std::string key = item.substr(0, eq);
    auto it = std::find_if(params.begin(), params.end(), [&](const auto& p) { return p.key == key; });
    if (it == params.end()) throw Error("--bounds " + key + ": not one of --params");
    const double lo = boundNumber(item.substr(eq + 1, colon - eq - 1), key);
    const double hi = boundNumber(item.substr(colon + 1), key);
    if (!(lo < hi)) throw Error("--bounds " + key + ": expected LO < HI, got " + item.substr(eq + 1));
    it->lower = lo;
    it->upper = hi;
    bounded[it - params.begin()] = true;
  }
  for (std::size_t j = 0; j < params.size(); ++j) {
    if (bounded[j]) continue;
    const double start = validation::ParameterSpace::isScenarioKey(params[j].key)
                             ? space.number(params[j].key, resolveScenarioPath(cases.front().scenario))
                             : space.number(params[j].key);
    if (start > 0) params[j].lower = 0.0;
  }
  validation::CalibrationOptions co;
  co.evaluation.engine = o.engine;
  co.evaluation.engine_settings.closedform_variant = parseVariant(o.closedform_variant, "--closedform-variant");
  co.evaluation.integrator = defaultIntegratorOptions(o.engine);
  co.jobs = o.jobs;
  co.max_iterations = o.max_iterations;
  co.relative_step = o.relative_step;
  const bool tty = isatty(STDERR_FILENO);
  const auto result = validation::calibrate(cases, space, params, co, [tty](const std::string& what) {
    if (tty) std::cerr << "calibrate: " << what << "\n";
  });
  // written only now, after a converged fit: the calibrated vehicle file and the report
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw Error("--out: cannot create directory '" + o.out + "': " + ec.message());
  validation::Overrides calibrated;
  for (std::size_t j = 0; j < result.keys.size(); ++j)
    calibrated[result.keys[j]] = validation::scalarText(result.value[static_cast<Eigen::Index>(j)]);
  YAML::Emitter e;
  e << space.vehicleYaml(calibrated);
  std::ostringstream head;
  head << "# Calibrated by `railcar calibrate` from " << space.vehiclePath() << " (a finding, not a default:\n"
       << "# docs/validation.md). Cases:";
  for (const auto& c : cases) head << " " << c.source_file;
  head << "\n# Engine " << o.engine << "; identified values (std error):\n";
  for (std::size_t j = 0; j < result.keys.size(); ++j)
    head << "#   " << result.keys[j] << " = " << calibrated[result.keys[j]] << " ("
         << (result.std_error[j] ? validation::scalarText(*result.std_error[j]) : "not identified") << ")\n";
  const nlohmann::json report = validation::calibrationReport(result, params, cases, co);
  writeTextFileAtomically(o.out + "/calibration.json", report.dump(2) + "\n");
  writeTextFileAtomically(o.out + "/vehicle.yaml", head.str() + e.c_str() + "\n");
  if (o.json) std::cout << validation::calibrationJson(result).dump(2) << "\n";
  else std::cout << validation::formatCalibration(result) << "wrote " << o.out << "/vehicle.yaml and " << o.out
                 << "/calibration.json\n";
  return 0;
}

}  // namespace railcar::app
