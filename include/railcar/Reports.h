#pragma once
// railcar's public C++ API (docs/library.md), part 6: the documents the commands write and print,
// built in the library for the command line and the Python module (python/, docs/python.md) alike,
// so both give the same keys and the same digits: summary.json of `railcar run`, the JSON of
// `railcar static --json`, `railcar modes --json` and sweep.json; and a run's result folder.
#include <string>

#include <nlohmann/json.hpp>

#include "railcar/Analyses.h"
#include "sim/Simulation.h"

namespace railcar {

/// summary.json of `railcar run`: `summary` (summarizeRun(r), computed once by the caller) and
/// under "run" the engine, files, speed, duration, damping, car body, freight location, integrator
/// (rk4 | dopri5), rtol, force evaluations and wall time (docs/outputs.md).
nlohmann::json runSummaryDocument(const VehicleParameters& vehicle, const Scenario& scenario, const Engine& engine,
                                  const IntegratorOptions& io, const RunResult& r, nlohmann::json summary);

/// Writes DIR/timeseries.csv and DIR/summary.json as `railcar run` does: both or neither
/// (output/ResultFolder.h; `option` names the folder in messages, "": spellInput("out")).
/// Returns the destination.
std::string writeRunFolder(const std::string& dir, const TimeSeries& series, const nlohmann::json& summary_document,
                           const std::string& option = "");

/// `railcar static --json`: the static equilibrium on level track (staticState(), App. A:
/// displacements from the free-length positions), clearances and loads.
nlohmann::json staticEquilibriumReport(const StaticState& state, const VehicleParameters& vehicle,
                                       const Scenario& scenario);

/// `railcar modes --json`: modesJson() of modelModes() with the engine, vehicle file, freight and
/// damping.
nlohmann::json modesReport(const ModelModes& modes, const VehicleParameters& vehicle, const Scenario& scenario);

/// sweep.json: sweepJson(r) with the vehicle and scenario files, freight location, damping, and of
/// the runs' integrator options `io` rtol, event_location and stick_slip_location.
nlohmann::json sweepReport(const analysis::SweepResult& r, const VehicleParameters& vehicle, const Scenario& scenario,
                           const IntegratorOptions& io);

}  // namespace railcar
