#pragma once
// railcar's public C++ API (docs/library.md), part 8: the friction wedges' stroke forces and their
// equivalent viscous coefficient (App. C-1's energy balance) of `railcar damping` (docs/damping.md).
#include <optional>

#include <nlohmann/json.hpp>

#include "model/VehicleParameters.h"

namespace railcar {

/// The motion x = A sin(2 pi f t) of the study: f directly or as V/RL of a speed, and A.
struct DampingStudyOptions {
  std::optional<double> frequency_hz;  // f, Hz; or from speed_mph as V/RL (not both)
  std::optional<double> speed_mph;
  std::optional<double> amplitude_in;  // A, in; default: the vehicle's damping.equivalent_amplitude_in
};

/// Everything `railcar damping --json` prints, for a vehicle at f (Hz) and A (in).
/// Throws railcar::Error for f <= 0 or A <= 0.
nlohmann::json dampingReport(const VehicleParameters& vehicle, double frequency_hz, double amplitude_in);

/// The report of `railcar damping` for `vehicle` (its truck type already chosen) at the options'
/// frequency (or f = V/RL of their speed) and amplitude. Throws railcar::Error as the command does.
nlohmann::json dampingStudy(VehicleParameters vehicle, const DampingStudyOptions& options);

}  // namespace railcar
