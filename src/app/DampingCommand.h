#pragma once
// `railcar damping`: the friction wedges' stroke forces and their equivalent viscous
// coefficient (App. C-1's energy balance) for a vehicle file, at a frequency and amplitude
// (docs/damping.md, docs/cli.md).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "model/VehicleParameters.h"

namespace CLI {
class App;
}

namespace railcar::app {

struct DampingOptions {
  std::string vehicle;                 // empty: models/boxcar70.yaml
  std::string truck_type;              // empty: the vehicle file's
  std::optional<double> frequency_hz;  // f; or from --speed-mph as V/RL
  std::optional<double> speed_mph;
  std::optional<double> amplitude_in;  // A; default: damping.equivalent_amplitude_in
  bool json = false;
};

CLI::App* addDampingCommand(CLI::App& app, DampingOptions& options);
int runDampingCommand(const DampingOptions& options);

}  // namespace railcar::app
