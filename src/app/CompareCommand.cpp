#include "app/CompareCommand.h"

#include "railcar/OptionBounds.h"
#include "output/ResultFolder.h"

#include <filesystem>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "analysis/Compare.h"
#include "app/AuditCommand.h"
#include "app/Plotting.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "output/CsvWriter.h"
#include "output/Summary.h"
#include "sim/Simulation.h"

namespace railcar::app {

CLI::App* addCompareCommand(CLI::App& app, CompareOptions& o) {
  auto* cmd = app.add_subcommand(
      "compare", "run a scenario on two engines and compare every channel; write DIR/compare.json, "
                 "DIR/compare.csv and each run in DIR/ENGINE/");
  // --engine is replaced by --engines for this command
  addModelOptions(cmd, o.model, ModelOptionSet{/*speed=*/true, /*duration=*/true});
  cmd->remove_option(cmd->get_option("--engine"));
  cmd->add_option("--engines", o.engines, "REFERENCE,OTHER engines (" + engineNameList() + ")")->capture_default_str();
  cmd->add_option("--reference-carbody", o.reference_carbody,
                  "car body of the reference run (rigid | torsional-two-mass | beam); then --engines may "
                  "name one engine for both runs, e.g. --engines simbody --carbody beam --reference-carbody "
                  "rigid (docs/flexible.md)")
      ->check(CLI::IsMember({"rigid", "torsional-two-mass", "beam"}));
  addIntegratorOptions(cmd, o.integrator);
  cmd->add_option("--out", o.out, "output directory (default: out/compare-SCENARIO)");
  cmd->add_option("--top", o.top, "rows of the ranked table")->check(checkedNumber(option_bounds::kTop))->capture_default_str();
  cmd->add_flag("--plot", o.plot, "then draw DIR/plots/compare.png with tools/plot.py (needs python3-matplotlib)");
  cmd->add_flag("--quiet", o.quiet, "no progress messages");
  return cmd;
}

int runCompareCommand(const CompareOptions& o) {
  const bool one_engine = !o.reference_carbody.empty() && o.engines.find(',') == std::string::npos;
  const auto [engine_a, engine_b] = one_engine ? std::make_pair(o.engines, o.engines) : parseEnginePair(o.engines);
  const Loaded l = loadModel(o.model);
  VehicleParameters vehicle_a = l.vehicle;   // the reference run's car body may differ (docs/flexible.md)
  if (!o.reference_carbody.empty())
    vehicle_a.carbody.model = parseCarBodyModel(o.reference_carbody, "--reference-carbody");
  // run labels (and directories): the engine, with the car body when they differ
  const bool label_carbody = vehicle_a.carbody.model != l.vehicle.carbody.model;
  // both engines are built here (bad input fails before any run), each then runs on its own thread;
  // the labels are the engines' own names (closedform-corrected for the corrected variant)
  auto engine_ref = makeEngine(engine_a, vehicle_a, l.scenario, engineSettings(o.model));
  auto engine_other = makeEngine(engine_b, l.vehicle, l.scenario, engineSettings(o.model));
  const std::string a = engine_ref->name() + (label_carbody ? std::string("-") + carBodyModelName(vehicle_a.carbody.model) : "");
  const std::string b = engine_other->name() + (label_carbody ? std::string("-") + carBodyModelName(l.vehicle.carbody.model) : "");
  if (a == b)
    throw Error(one_engine ? "--reference-carbody: the reference run's car body is the other run's too (" +
                                 std::string(carBodyModelName(l.vehicle.carbody.model)) + "): give --carbody another one"
                           : "--engines: expected REFERENCE,OTHER (two engines), got '" + o.engines + "'");
  // one engine per thread: independent systems (docs/analysis.md)
  RunResult ra, rb;
  std::exception_ptr ea, eb;
  auto run = [&](Engine& engine, const std::string& name, const VehicleParameters& vehicle, RunResult& r,
                 std::exception_ptr& err) {
    try {
      r = simulate(engine, l.scenario, integratorOptions(o.integrator, name, vehicle.damping.model), {},
                   runControlFor(l.scenario, l.vehicle));   // each engine's default rtol
    } catch (...) {
      err = std::current_exception();
    }
  };
  if (!o.quiet) std::cerr << "compare: running " << a << " and " << b << "\n";
  std::thread other([&] { run(*engine_other, engine_b, l.vehicle, rb, eb); });
  run(*engine_ref, engine_a, vehicle_a, ra, ea);
  other.join();
  if (ea) std::rethrow_exception(ea);
  if (eb) std::rethrow_exception(eb);

  const analysis::Comparison c = analysis::compareSeries(ra.series, rb.series, a, b);
  // every file in a temporary folder, moved into place together (output/ResultFolder.h)
  ResultFolder folder(o.out.empty() ? defaultOutputFolder("compare-", l.scenario.name) : o.out,
                      compareFolderEntries(a, b));
  for (const auto& [name, r] : {std::pair<std::string, const RunResult*>{a, &ra}, {b, &rb}}) {
    std::error_code ec;
    std::filesystem::create_directories(folder.file(name), ec);
    if (ec) throw Error("--out: cannot create directory '" + folder.file(name) + "': " + ec.message());
    nlohmann::json summary = summarizeRun(*r);
    summary["run"] = {{"engine", r == &ra ? engine_ref->name() : engine_other->name()},
                      {"carbody", carBodyModelName(r == &ra ? vehicle_a.carbody.model : l.vehicle.carbody.model)},
                      {"scenario", l.scenario.name},
                      {"speed_mph", l.scenario.speed_mph},
                      {"duration_s", l.scenario.duration_s},
                      {"damping", dampingName(l.vehicle.damping.model)},
                      {"freight_location", l.scenario.freight.name},
                      {"force_evaluations", r->evaluations},
                      {"wall_time_s", r->wall_time_s}};
    writeTimeSeriesCsv(r->series, folder.file(name + "/timeseries.csv"));
    writeTextFileAtomically(folder.file(name + "/summary.json"), summary.dump(2) + "\n");
  }
  nlohmann::json j = analysis::comparisonJson(c);
  j["scenario"] = l.scenario.name;
  j["speed_mph"] = l.scenario.speed_mph;
  j["duration_s"] = l.scenario.duration_s;
  writeTextFileAtomically(folder.file("compare.json"), j.dump(2) + "\n");
  writeTextFileAtomically(folder.file("compare.csv"), analysis::comparisonCsv(c));
  folder.commit();
  const std::string& dir = folder.destination();
  std::cout << "railcar compare: " << l.scenario.name << " at " << l.scenario.speed_mph << " mph, "
            << l.scenario.duration_s << " s\n\n"
            << analysis::formatComparisonTable(c, static_cast<std::size_t>(o.top)) << "\nwrote " << dir
            << "/compare.json, " << dir << "/compare.csv and the runs in " << dir << "/" << a << ", " << dir << "/"
            << b << "\n";
  if (o.plot) plotDirectory("compare", dir, std::cerr);
  return 0;
}

}  // namespace railcar::app
