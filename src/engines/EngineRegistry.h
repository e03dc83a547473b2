#pragma once
// The table of dynamics engines (issue 13): the one place that names them. Each engine's entry
// (src/engines/*Entry.cpp) gives its name, its one default tolerance, the engine settings it
// reads and its factory; sim/ knows only the Engine interface, and the commands, the analyses
// and the library take the names, tolerances and option values from here.
//
// Layers: this folder sits above sim/, closedform/ and simbody/ and below analysis/ (sweep,
// compare, audit), validation/ and app/. The table is an explicit list (EngineRegistry.cpp), not
// static self-registration, which a static library's linker would silently drop.
#include <memory>
#include <string>
#include <vector>

#include "model/VehicleParameters.h"
#include "scenario/Scenario.h"
#include "sim/Engine.h"
#include "sim/EngineSettings.h"
#include "sim/Simulation.h"

namespace railcar {

/// One engine setting (a field of EngineSettings) the engine reads, with the values it accepts.
struct EngineOptionInfo {
  std::string key;                  // e.g. "closedform_variant" (EngineSettings::closedform_variant)
  std::vector<std::string> values;  // accepted values; the first is the default
  std::string description;          // one line, for help texts
};

/// A damping model whose runs on an engine need another default tolerance than the engine's
/// (EngineInfo::damping_tolerances): measured against the same 0.1% criterion (docs/performance.md).
struct DampingTolerance {
  DampingModel damping;
  double relative_tolerance;
};

/// Builds the engine of an entry (the vehicle passed checkPlausibility already).
using EngineFactory = std::unique_ptr<Engine> (*)(const VehicleParameters& vehicle, const Scenario& scenario,
                                                  const EngineSettings& settings);

struct EngineInfo {
  std::string name;                 // what makeEngine() accepts, e.g. "simbody"
  /// Engine::name() of the engines it builds (variants, e.g. "closedform-corrected"), name first.
  std::vector<std::string> run_names;
  std::string description;          // one line, e.g. "the paper's equations, docs/model.md"
  /// The dopri5 relative tolerance of the engine's runs unless the user gives one: the
  /// cheapest that meets the 0.1% headline-output accuracy on the rocking, bounce and Coulomb
  /// cases (docs/performance.md). The same for the CLI and the library.
  double default_relative_tolerance;
  std::vector<CarBodyModel> carbody_models;   // car-body models it builds (docs/flexible.md)
  std::vector<EngineOptionInfo> options;      // settings it reads
  EngineFactory factory;
  /// The damping models whose default tolerance is not default_relative_tolerance (the only
  /// exceptions of the table; e.g. Simbody's stick-slip wedges, docs/performance.md).
  std::vector<DampingTolerance> damping_tolerances = {};
};

/// All engines, in a fixed order (closedform, simbody).
const std::vector<EngineInfo>& engineRegistry();

/// The entry named `name` (a registered name or an Engine::name() of its run_names); throws
/// railcar::ArgumentError (argument "engine") "unknown engine 'NAME' (expected: closedform, simbody)".
const EngineInfo& engineInfo(const std::string& name);

/// The entry registered as `name` (what makeEngine() accepts; not a run name); throws the
/// ArgumentError of engineInfo().
const EngineInfo& registeredEngine(const std::string& name);

/// The registered names joined by `separator` ("closedform, simbody").
std::string engineNameList(const std::string& separator = ", ");

/// "1e-05 for closedform, 1e-05 for simbody (1e-06 with friction_wedge)": the default
/// tolerances with their damping-model exceptions, for help texts.
std::string defaultToleranceList();

/// The option `key` of whichever engine reads it; throws railcar::Error for an unknown key.
const EngineOptionInfo& engineOption(const std::string& key);

/// Names makeEngine() accepts, in the registry's order: "closedform" (the paper's equations,
/// src/closedform/) and "simbody" (the Simbody multibody model, src/simbody/).
const std::vector<std::string>& engineNames();

/// The engine's default dopri5 relative tolerance (EngineInfo::default_relative_tolerance):
/// 1e-7 for the closed form (its cost hardly depends on it), 1e-5 for Simbody. Accepts an
/// Engine::name() too ("closedform-corrected"); throws railcar::Error for an unknown engine.
double defaultRelativeTolerance(const std::string& engine_name);
/// IntegratorOptions{} with the engine's default tolerances (absolute = relative / 100).
IntegratorOptions defaultIntegratorOptions(const std::string& engine_name);
/// The engine's default tolerance for runs with `damping` (the vehicle's damping.model after any
/// --damping): its EngineInfo::damping_tolerances entry, else default_relative_tolerance.
double defaultRelativeTolerance(const std::string& engine_name, DampingModel damping);
/// IntegratorOptions{} with that tolerance (absolute = relative / 100).
IntegratorOptions defaultIntegratorOptions(const std::string& engine_name, DampingModel damping);

/// Builds the engine named `engine_name` for a vehicle and scenario (after checkPlausibility,
/// one check for every engine); `settings` chooses the closed-form variant. Throws
/// railcar::Error for an unknown engine, a car-body model the engine does not build, or the
/// engine's own exception (with the vehicle's file in the message).
std::unique_ptr<Engine> makeEngine(const std::string& engine_name, const VehicleParameters& vehicle,
                                   const Scenario& scenario, const EngineSettings& settings = {});

}  // namespace railcar
