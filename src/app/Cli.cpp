#include "app/Cli.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/AnalysisCommands.h"
#include "app/AuditCommand.h"
#include "app/DampingCommand.h"
#include "app/CommonOptions.h"
#include "railcar/OptionBounds.h"
#include "app/CompareCommand.h"
#include "app/LadingCommand.h"
#include "app/RegimesCommand.h"
#include "app/Plotting.h"
#include "app/TrackCommands.h"
#include "output/ResultFolder.h"
#include "railcar/Reports.h"
#include "app/ValidateCommand.h"
#include "app/CalibrateCommand.h"
#include "core/Error.h"
#include "core/InputSpelling.h"
#include "engines/EngineRegistry.h"
#include "railcar/Analyses.h"
#include "output/CsvWriter.h"
#include "output/FiniteJson.h"
#include "output/Summary.h"
#include "sim/Simulation.h"

namespace railcar::app {

namespace {

/// The library's input ARGUMENT (VALUE) as this program's option: "--speed-mph", "--engine simbody"
/// (core/InputSpelling.h; every option is its argument's name with dashes).
std::string optionSpelling(const std::string& argument, const std::string& value) {
  std::string flag = "--" + argument;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return value.empty() ? flag : flag + " " + value;
}

/// The run's progress on the terminal: "[####---]  45%  t = 5.400 s".
ProgressCallback terminalProgress(bool quiet) {
  const ProgressBar bar(quiet);
  if (!bar.enabled()) return {};
  return [bar](double fraction, double t) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "t = %7.3f s", t);
    bar.draw(fraction, suffix);
  };
}

// ------------------------------------------------------------------ run
struct RunOptions {
  ModelOptions model;
  IntegratorChoice integrator;
  SteadyStateChoice steady;
  std::string out;
  bool quiet = false;
  bool plot = false;
};

int runCommand(const RunOptions& o) {
  Loaded l = loadModel(o.model);
  // checked before the run: a destination holding other files is refused at once
  ResultFolder folder(o.out.empty() ? defaultOutputFolder("", l.scenario.name) : o.out, runFolderEntries());
  auto engine = makeEngine(o.model.engine, l.vehicle, l.scenario, engineSettings(o.model));
  const IntegratorOptions io = integratorOptions(o.integrator, o.model.engine, l.vehicle.damping.model);
  RunControl control = runControlFor(l.scenario, l.vehicle);
  control.steady_state = steadyStateOptions(o.steady);
  const RunResult r = simulate(*engine, l.scenario, io, terminalProgress(o.quiet), control);
  const nlohmann::json summary = summarizeRun(r);
  const nlohmann::json doc = runSummaryDocument(l.vehicle, l.scenario, *engine, io, r, summary);

  // both files in a temporary folder, moved into place together (output/ResultFolder.h)
  writeTimeSeriesCsv(r.series, folder.file("timeseries.csv"));
  writeTextFileAtomically(folder.file("summary.json"), doc.dump(2) + "\n");
  folder.commit();
  const std::string& dir = folder.destination();

  std::cout << "railcar run: " << l.scenario.name << " at " << l.scenario.speed_mph << " mph, "
            << r.series.time().back() << " s, engine " << engine->name() << ", "
            << dampingName(l.vehicle.damping.model) << " damping, freight at "
            << l.scenario.freight.name << "\n\n"
            << formatSummaryTable(summary) << "\n"
            << "wrote " << dir << "/timeseries.csv (" << r.series.size() << " samples x "
            << r.series.channelNames().size() + 1 << " columns) and " << dir << "/summary.json\n"
            << std::fixed << std::setprecision(3) << "wall time " << r.wall_time_s << " s, "
            << r.evaluations << " force evaluations\n";
  if (r.steady_state.requested)
    std::cout << std::defaultfloat << "steady state of " << r.steady_state.channel << ": "
              << (r.steady_state.settled ? "settled at " : "NOT settled by ") << r.steady_state.settle_time_s
              << " s, amplitude " << r.steady_state.amplitude << " (mean of the last cycles' max - min)\n";
  if (o.plot) plotRunDirectory(dir, std::cerr);  // never changes the exit code (docs/plots.md)
  return 0;
}

// ------------------------------------------------------------------ static
struct StaticOptions {
  ModelOptions model;
  bool json = false;
};

int staticCommand(const StaticOptions& o) {
  Loaded l = loadModel(o.model);
  const StaticState st = staticState(makeModel(l.vehicle, l.scenario, engineSettings(o.model)), o.model.engine);
  const nlohmann::json j = staticEquilibriumReport(st, l.vehicle, l.scenario);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "static equilibrium on level track (" << st.engine
            << "), displacements from the free-length positions (App. A):\n";
  for (auto it = j.begin(); it != j.end(); ++it) {
    std::ostringstream v;
    if (it->is_number())
      v << std::setprecision(8) << it->get<double>();
    else
      v << it->get<std::string>();
    std::cout << "  " << std::left << std::setw(38) << it.key() << v.str() << "\n";
  }
  return 0;
}

// ------------------------------------------------------------------ bench
struct BenchOptions {
  ModelOptions model;
  IntegratorChoice integrator;
  int repeat = 3;
};

int benchCommand(const BenchOptions& o) {
  Loaded l = loadModel(o.model);
  const IntegratorOptions io = integratorOptions(o.integrator, o.model.engine, l.vehicle.damping.model);
  double best = 1e300;
  long evals = 0;
  std::string engine_name;
  for (int i = 0; i < o.repeat; ++i) {
    auto engine = makeEngine(o.model.engine, l.vehicle, l.scenario, engineSettings(o.model));
    const RunResult r = simulate(*engine, l.scenario, io);
    best = std::min(best, r.wall_time_s);
    evals = r.evaluations;
    engine_name = engine->name();
  }
  nlohmann::json j = {{"engine", engine_name},
                      {"scenario", l.scenario.name},
                      {"speed_mph", l.scenario.speed_mph},
                      {"duration_s", l.scenario.duration_s},
                      {"damping", dampingName(l.vehicle.damping.model)},
                      {"carbody", carBodyModelName(l.vehicle.carbody.model)},
                      {"integrator", o.integrator.method},
                      {"rtol", io.relative_tolerance},
                      {"repeats", o.repeat},
                      {"best_wall_time_s", best},
                      {"wall_time_per_simulated_s", best / l.scenario.duration_s},
                      {"force_evaluations", evals},
                      {"force_evaluations_per_simulated_s", evals / l.scenario.duration_s}};
  requireFiniteJson(j, "bench");
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

int runCli(int argc, char** argv) {
  setInputSpelling(&optionSpelling);   // the library's messages name its inputs as our options
  removeResultTemporariesOnSignals();   // Ctrl-C leaves no half-written result folder
  CLI::App app{
      "railcar: railroad freight-car dynamics (the 27-DOF box car of the 1977 IIT/DOT report).\n"
      "Units: inch, pound-force, second. See docs/cli.md."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("railcar ") + RAILCAR_VERSION);

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "simulate a scenario; write DIR/timeseries.csv and DIR/summary.json");
  addModelOptions(run_cmd, run.model, ModelOptionSet{/*speed=*/true, /*duration=*/true});
  addIntegratorOptions(run_cmd, run.integrator);
  addSteadyStateOptions(run_cmd, run.steady);
  run_cmd->add_option("--out", run.out, "output directory (default: out/SCENARIO)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress bar");
  run_cmd->add_flag("--plot", run.plot, "then draw DIR/plots/*.png with tools/plot.py (needs python3-matplotlib)");

  StaticOptions st;
  auto* static_cmd = app.add_subcommand("static", "print the static equilibrium (level track)");
  addModelOptions(static_cmd, st.model, ModelOptionSet{});
  static_cmd->add_flag("--json", st.json, "print JSON");

  ValidateOptions validate;
  auto* validate_cmd = addValidateCommand(app, validate);

  CalibrateOptions calibrate;
  auto* calibrate_cmd = addCalibrateCommand(app, calibrate);

  CompareOptions compare;
  auto* compare_cmd = addCompareCommand(app, compare);

  AuditOptions audit;
  auto* audit_cmd = addAuditCommand(app, audit);

  DampingOptions damping;
  auto* damping_cmd = addDampingCommand(app, damping);

  BenchOptions bench;
  auto* bench_cmd = app.add_subcommand("bench", "wall time per simulated second of a scenario");
  addModelOptions(bench_cmd, bench.model, ModelOptionSet{/*speed=*/true, /*duration=*/true});
  addIntegratorOptions(bench_cmd, bench.integrator);
  bench_cmd->add_option("--repeat", bench.repeat, "runs; the best is reported")
      ->check(checkedNumber(option_bounds::kRepeat))
      ->capture_default_str();

  LadingOptions lading;
  auto* lading_cmd = addLadingCommand(app, lading);   // docs/lading.md

  RegimesOptions regimes;
  auto* regimes_cmd = addRegimesCommand(app, regimes);   // docs/regimes.md

  AnalysisCommands analysis(app);   // spectrum, sweep, modes (app/AnalysisCommands.cpp)
  TrackCommands track(app);         // track generate, check, plot (app/TrackCommands.cpp)

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every bad command line exits 1 like every other error
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "railcar: error: " << e.what() << "\nRun with --help for more information.\n";
    return regimes_cmd->parsed() ? 2 : 1;   // `regimes` keeps 1 for a failing criterion
  }
  try {
    if (*run_cmd) return runCommand(run);
    if (*static_cmd) return staticCommand(st);
    if (*bench_cmd) return benchCommand(bench);
    if (*validate_cmd) return runValidateCommand(validate);
    if (*calibrate_cmd) return runCalibrateCommand(calibrate);
    if (*compare_cmd) return runCompareCommand(compare);
    if (*audit_cmd) return runAuditCommand(audit);
    if (*damping_cmd) return runDampingCommand(damping);
    if (*lading_cmd) return runLadingCommand(lading);
    if (*regimes_cmd) return runRegimesCommand(regimes);
    if (analysis.selected()) return analysis.run();
    if (track.selected()) return track.run();
  } catch (const std::exception& e) {
    std::cerr << "railcar: error: " << userMessage(e) << "\n";   // "--engine: ..." of an ArgumentError
    return 1;
  }
  return 1;
}

}  // namespace railcar::app
