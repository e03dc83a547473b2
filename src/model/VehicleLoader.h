#pragma once
// Reads a vehicle file (schema railcar-vehicle-1, e.g. models/boxcar70.yaml).
#include <string>

#include "model/VehicleParameters.h"

namespace railcar {

/// Loads and validates a vehicle file: every key of models/boxcar70.yaml is
/// required, unknown keys are rejected, every value must be a number of the
/// right range (or the documented keyword), and the geometry must be possible.
/// Throws railcar::InputError "FILE: section.key: expected ..., got ..." on the
/// first problem. Sets `source_file` to `path`.
VehicleParameters loadVehicle(const std::string& path);

/// The relations a flexible car body's segments need (docs/flexible.md): m L^2/12 within the
/// pitch and yaw inertias, the center plates on the body. Throws railcar::InputError naming the
/// file and carbody.flexibility.mass_length_in. Called by loadVehicle for a flexible
/// carbody.model and by makeEngine when --carbody selects one.
void checkCarBodyFlexibility(const VehicleParameters& p);

}  // namespace railcar
