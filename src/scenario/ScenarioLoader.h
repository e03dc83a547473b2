#pragma once
// Reads scenario files (schema railcar-scenario-1, models/scenarios/*.yaml),
// finds the model files, and applies command-line overrides to a scenario.
#include <optional>
#include <string>
#include <vector>

#include "model/VehicleParameters.h"
#include "scenario/Scenario.h"

namespace railcar {

/// The models folder: $RAILCAR_MODELS_DIR if set and not empty, else dataDirectory()/models
/// (core/DataDirectory.h: PREFIX/share/railcar/models of an installation, the source tree's
/// models/ from a build tree; docs/library.md). Throws railcar::Error if neither exists.
std::string modelsDirectory();

/// modelsDirectory()/tracks: the shipped track specs (bare names of --track and `track:`).
std::string tracksDirectory();

/// Empty: modelsDirectory()/boxcar70.yaml; otherwise `arg` as given.
std::string resolveVehiclePath(const std::string& arg);

/// `name_or_path` if it is an existing file; else, for a bare name (no '/'),
/// modelsDirectory()/scenarios/NAME.yaml if it exists. Otherwise throws
/// railcar::Error listing the available scenario names.
std::string resolveScenarioPath(const std::string& name_or_path);

/// Names of the scenarios in modelsDirectory()/scenarios (file stems, sorted).
std::vector<std::string> availableScenarioNames();

/// Names accepted by freightLocationPreset(): cg, roof, front_floor.
std::vector<std::string> freightLocationPresetNames();

/// The freight locations of the paper (section 7.2):
///   cg          (0, 0, 0);
///   roof        vertical_in = 48, "4 ft above the center of gravity of the car body";
///   front_floor case 3, "front end of the car body, near floor": the T5000 end and
///               floor points, longitudinal_in = +end_from_cg_in,
///               vertical_in = -floor_below_cg_in of the vehicle's output_points.
/// Throws railcar::Error for any other name, listing the valid ones.
FreightLocation freightLocationPreset(const std::string& name, const VehicleParameters& vehicle);

/// Loads and validates a scenario file (same rules as the vehicle file: every
/// key required, unknown keys rejected, types and ranges checked). `vehicle`
/// locates the freight_location presets. Throws railcar::InputError.
Scenario loadScenario(const std::string& path, const VehicleParameters& vehicle);

/// A run's overrides of the scenario's speed, duration and freight location (the CLI's
/// --speed-mph, --duration-s, --freight-location); unset/empty ones leave the scenario as it
/// is. Checks the same ranges as the file and throws railcar::ArgumentError (argument
/// "speed_mph", "duration_s" or "freight_location") "expected ..., got ..." without changing
/// `scenario` when any override is invalid.
void applyScenarioOverrides(Scenario& scenario, std::optional<double> speed_mph,
                            std::optional<double> duration_s,
                            const std::string& freight_location_name_or_empty,
                            const VehicleParameters& vehicle);

}  // namespace railcar
