#pragma once
// railcar's public C++ API (docs/library.md), part 1: loading a model.
//
// A model is a vehicle file (models/boxcar70.yaml, schema docs/outputs.md) and a scenario
// (models/scenarios/*.yaml), each optionally changed by overrides by dotted key, the same keys
// as `railcar validate --reading` and `railcar calibrate` ("suspension.travel_to_solid_in",
// "scenario.speed_mph"). Every value passes the file loaders' own checks; a bad key or value
// throws railcar::Error (core/Error.h) with the CLI's message, naming the key.
//
// A loaded Model is immutable and cheap to copy: its parts are shared (std::shared_ptr<const>),
// so any number of runs, in any number of threads, use one vehicle without copying it. The
// per-run state is the Engine each run builds (railcar/Run.h).
//
// Data files: a bare scenario name and the default vehicle are looked up in modelsDirectory(),
// which is $RAILCAR_MODELS_DIR if set, else share/railcar/models next to the binary's
// installation (docs/library.md "Model directory").
#include <map>
#include <memory>
#include <string>

#include "core/Error.h"
#include "model/VehicleParameters.h"
#include "scenario/Scenario.h"
#include "scenario/ScenarioLoader.h"   // modelsDirectory(), availableScenarioNames(), resolveScenarioPath()
#include "sim/EngineSettings.h"

namespace railcar {

/// Dotted key -> value as YAML scalar text: {"suspension.travel_to_solid_in", "3.5"} changes the
/// vehicle file, {"scenario.speed_mph", "22"} the scenario file.
using Overrides = std::map<std::string, std::string>;

/// The vehicle file `path` ("": modelsDirectory()/boxcar70.yaml) with the vehicle keys of
/// `overrides` applied. Throws railcar::Error "KEY: ..." for a key the file does not have or a
/// value its loader refuses, and for a "scenario." key (those belong to loadScenarioFile()).
VehicleParameters loadVehicleFile(const std::string& path = "", const Overrides& overrides = {});

/// The scenario `name_or_path` (a name in modelsDirectory()/scenarios, e.g. "rocking", or a
/// file) loaded for `vehicle`, with `overrides` applied: keys of the scenario file, with or
/// without the prefix "scenario.". Throws railcar::Error as loadVehicleFile().
Scenario loadScenarioFile(const std::string& name_or_path, const VehicleParameters& vehicle,
                          const Overrides& overrides = {});

/// One loaded model, shared by every run of it (immutable).
struct Model {
  std::shared_ptr<const VehicleParameters> vehicle;
  std::shared_ptr<const Scenario> scenario;
  EngineSettings settings;   // e.g. the closed-form variant (engine option "closedform_variant")
};

/// A model of already loaded parts (moved into shared storage).
Model makeModel(VehicleParameters vehicle, Scenario scenario, EngineSettings settings = {});

/// loadVehicleFile(vehicle_path) and loadScenarioFile(scenario) with the keys of `overrides`
/// shared out to the two ("scenario." keys to the scenario).
Model loadModelFiles(const std::string& vehicle_path, const std::string& scenario_name_or_path,
                     const Overrides& overrides = {}, EngineSettings settings = {});

}  // namespace railcar
