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
#include <optional>
#include <memory>
#include <string>

#include "core/Error.h"
#include "core/InputSpelling.h"   // ArgumentError's input names and their spelling by a program
#include "model/VehicleParameters.h"
#include "scenario/Scenario.h"
#include "scenario/ScenarioLoader.h"   // modelsDirectory(), availableScenarioNames(), resolveScenarioPath()
#include "sim/EngineSettings.h"
#include "track/TrackSpecLoader.h"    // tracksDirectory(), availableTrackNames()

namespace railcar {

/// Dotted key -> value as YAML scalar text: {"suspension.travel_to_solid_in", "3.5"} changes the
/// vehicle file, {"scenario.speed_mph", "22"} the scenario file.
using Overrides = std::map<std::string, std::string>;

/// The vehicle file `path` ("": modelsDirectory()/boxcar70.yaml) with the vehicle keys of
/// `overrides` applied. Throws railcar::Error "KEY: ..." for a key the file does not have or a
/// value its loader refuses, and for a "scenario." key (those belong to loadScenarioFile()).
/// A vehicle path given is read as it is; "" is the default vehicle (resolveVehiclePath()).
VehicleParameters loadVehicleFile(const std::string& path = "", const Overrides& overrides = {});

/// The scenario `name_or_path` (a name in modelsDirectory()/scenarios, e.g. "rocking", or a
/// file) loaded for `vehicle`, with `overrides` applied: keys of the scenario file, with or
/// without the prefix "scenario.". Throws railcar::Error as loadVehicleFile().
Scenario loadScenarioFile(const std::string& name_or_path, const VehicleParameters& vehicle,
                          const Overrides& overrides = {});

/// A run's changes of a loaded scenario (the CLI's --speed-mph, --duration-s, --freight-location,
/// --track; Python's keywords of the same names): unset or empty ones change nothing.
struct ScenarioChanges {
  std::optional<double> speed_mph;
  std::optional<double> duration_s;
  std::string freight_location;        // a preset: cg | roof | front_floor
  std::string track;                   // a geometry file, a track spec file or a name in tracksDirectory()
  std::optional<long long> track_seed; // the seed of every random source of the track (>= 0)
};

/// Applies `changes` to `scenario` (loaded for `vehicle`, whose freight presets it places). Throws
/// railcar::ArgumentError naming the input ("speed_mph", "duration_s", "freight_location",
/// "track", "track_seed") or the track loader's railcar::InputError; `scenario` is left as it
/// was when the speed, duration or freight location is refused.
void applyScenarioChanges(Scenario& scenario, const ScenarioChanges& changes, const VehicleParameters& vehicle);

/// `value` as the YAML scalar text of an override that reads back to the same double.
std::string overrideText(double value);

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
