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

}  // namespace railcar
