// The public API's model loading (include/railcar/Model.h): the overrides go through
// validation/ParameterSpace, the same path as `railcar validate --reading` and `calibrate`.
#include "railcar/Model.h"

#include "model/VehicleLoader.h"
#include "validation/ParameterSpace.h"

namespace railcar {

namespace {

using validation::ParameterSpace;

/// The keys of `o` for one file: the scenario's ("scenario." prefix) or the vehicle's.
Overrides keysOf(const Overrides& o, bool scenario) {
  Overrides out;
  for (const auto& [key, value] : o)
    if (ParameterSpace::isScenarioKey(key) == scenario) out.emplace(key, value);
  return out;
}

/// The vehicle with its keys applied, each checked first (so that an unknown key's message is
/// ParameterSpace's own, not wrapped in the loader's "KEY = VALUE: ...").
VehicleParameters vehicleWith(const ParameterSpace& space, const Overrides& o) {
  for (const auto& kv : o)
    if (!ParameterSpace::isScenarioKey(kv.first)) space.checkKey(kv.first);
  return space.vehicle(o);
}

/// The scenario with its keys applied (the keys are checked by ParameterSpace), named after its file.
Scenario scenarioWith(const ParameterSpace& space, const std::string& name_or_path, const VehicleParameters& vehicle,
                      const Overrides& scenario_keys) {
  const std::string path = resolveScenarioPath(name_or_path);
  for (const auto& kv : scenario_keys) space.checkKey(kv.first, path);   // ParameterSpace's message, unwrapped
  Scenario s = space.scenario(path, vehicle, scenario_keys);
  s.source_file = path;
  return s;
}

}  // namespace

VehicleParameters loadVehicleFile(const std::string& path, const Overrides& overrides) {
  const Overrides scenario_keys = keysOf(overrides, true);
  if (!scenario_keys.empty())
    throw Error(scenario_keys.begin()->first + ": a scenario key; give it to the scenario's overrides");
  if (overrides.empty()) return loadVehicle(resolveVehiclePath(path));   // the file's own loader and messages
  return vehicleWith(ParameterSpace(resolveVehiclePath(path)), overrides);
}

Scenario loadScenarioFile(const std::string& name_or_path, const VehicleParameters& vehicle,
                          const Overrides& overrides) {
  if (overrides.empty()) return loadScenario(resolveScenarioPath(name_or_path), vehicle);
  Overrides prefixed;
  for (const auto& [key, value] : overrides)
    prefixed.emplace(ParameterSpace::isScenarioKey(key) ? key : "scenario." + key, value);
  return scenarioWith(ParameterSpace(vehicle.source_file), name_or_path, vehicle, prefixed);
}

void applyScenarioChanges(Scenario& s, const ScenarioChanges& c, const VehicleParameters& vehicle) {
  applyScenarioOverrides(s, c.speed_mph, c.duration_s, c.freight_location, vehicle);
  if (!c.track.empty()) s.track = trackFromArgument(c.track, tracksDirectory());
  if (c.track_seed) {
    if (*c.track_seed < 0) throw ArgumentError("track_seed", "expected a whole number >= 0, got " + std::to_string(*c.track_seed));
    if (s.track.random.empty())
      throw ArgumentError("track_seed", "the track of scenario '" + s.name +
                                            "' has no random source (give " + spellInput("track", "class3_random") +
                                            " or another random track, docs/track.md)");
    for (RandomSpec& r : s.track.random) r.seed = static_cast<std::uint64_t>(*c.track_seed);
  }
}

std::string overrideText(double value) { return validation::scalarText(value); }

Model makeModel(VehicleParameters vehicle, Scenario scenario, EngineSettings settings) {
  return {std::make_shared<const VehicleParameters>(std::move(vehicle)),
          std::make_shared<const Scenario>(std::move(scenario)), settings};
}

Model loadModelFiles(const std::string& vehicle_path, const std::string& scenario_name_or_path,
                     const Overrides& overrides, EngineSettings settings) {
  const ParameterSpace space(resolveVehiclePath(vehicle_path));
  VehicleParameters vehicle = vehicleWith(space, overrides);   // its vehicle keys
  Scenario scenario = scenarioWith(space, scenario_name_or_path, vehicle, keysOf(overrides, true));
  return makeModel(std::move(vehicle), std::move(scenario), settings);
}

}  // namespace railcar
