#pragma once
// The documents the commands write and print, built in one place for the command line and for
// the Python module (python/, docs/python.md), so both give the same keys and the same digits:
// summary.json of `railcar run`, the JSON of `railcar static --json`, `railcar modes --json`
// and sweep.json.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/Modes.h"
#include "analysis/Sweep.h"
#include "app/CommonOptions.h"
#include "railcar/Analyses.h"
#include "sim/Simulation.h"

namespace railcar::app {

/// summary.json of `railcar run`: `summary` (summarizeRun(r), computed once by the caller) and
/// under "run" the engine, files, speed, duration, damping, car body, freight location, integrator
/// (`integrator_method`: rk4 | dopri5), rtol, force evaluations and wall time (docs/outputs.md).
nlohmann::json runSummaryDocument(const Loaded& model, const Engine& engine, const std::string& integrator_method,
                                  const IntegratorOptions& io, const RunResult& r, nlohmann::json summary);

/// Writes DIR/timeseries.csv and DIR/summary.json as `railcar run` does: both or neither
/// (app/ResultFolder.h; `option` names the folder in messages). Returns the destination.
std::string writeRunFolder(const std::string& dir, const TimeSeries& series, const nlohmann::json& summary_document,
                           const std::string& option = "--out");

/// `railcar static --json`: the static equilibrium on level track (staticState(), App. A:
/// displacements from the free-length positions), clearances and loads.
nlohmann::json staticEquilibriumReport(const StaticState& state, const Loaded& model);

/// `railcar modes --json`: modesJson() of modelModes() with the engine, vehicle file, freight and
/// damping.
nlohmann::json modesReport(const ModelModes& modes, const Loaded& model);

/// sweep.json: sweepJson(r) with the vehicle and scenario files, freight location, damping, rtol.
nlohmann::json sweepReport(const analysis::SweepResult& r, const Loaded& model, double rtol);

}  // namespace railcar::app
