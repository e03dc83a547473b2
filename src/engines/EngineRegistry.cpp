#include "engines/EngineRegistry.h"

#include <algorithm>

#include "core/Error.h"
#include "core/NumberText.h"
#include "engines/EngineEntries.h"
#include "model/Plausibility.h"

namespace railcar {

const std::vector<EngineInfo>& engineRegistry() {
  // the explicit table of every engine (a new engine adds its entry here)
  static const std::vector<EngineInfo> table = {engines::closedformEntry(), engines::simbodyEntry(),
                                                engines::compiledEntry()};
  return table;
}

std::string engineNameList(const std::string& separator) {
  std::string out;
  for (const EngineInfo& e : engineRegistry()) out += (out.empty() ? "" : separator) + e.name;
  return out;
}

std::string defaultToleranceList() {
  std::string out;
  for (const EngineInfo& e : engineRegistry()) {
    out += (out.empty() ? "" : ", ") + roundTripText(e.default_relative_tolerance) + " for " + e.name;
    for (const DampingTolerance& d : e.damping_tolerances)
      out += std::string(" (") + roundTripText(d.relative_tolerance) + " with " + dampingName(d.damping) + ")";
  }
  return out;
}

namespace {

/// The entry of a registered name, or also of one of its run names.
const EngineInfo& lookup(const std::string& name, bool run_names) {
  for (const EngineInfo& e : engineRegistry()) {
    if (e.name == name) return e;
    if (run_names && std::find(e.run_names.begin(), e.run_names.end(), name) != e.run_names.end()) return e;
  }
  throw ArgumentError("engine", "unknown engine '" + name + "' (expected: " + engineNameList() + ")");
}

}  // namespace

const EngineInfo& engineInfo(const std::string& name) { return lookup(name, true); }

const EngineInfo& registeredEngine(const std::string& name) { return lookup(name, false); }

const EngineOptionInfo& engineOption(const std::string& key) {
  for (const EngineInfo& e : engineRegistry())
    for (const EngineOptionInfo& o : e.options)
      if (o.key == key) return o;
  throw Error("unknown engine option '" + key + "'");
}

const std::vector<std::string>& engineNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const EngineInfo& e : engineRegistry()) n.push_back(e.name);
    return n;
  }();
  return names;
}

double defaultRelativeTolerance(const std::string& engine_name) {
  return engineInfo(engine_name).default_relative_tolerance;
}

double defaultRelativeTolerance(const std::string& engine_name, DampingModel damping) {
  const EngineInfo& e = engineInfo(engine_name);
  for (const DampingTolerance& d : e.damping_tolerances)
    if (d.damping == damping) return d.relative_tolerance;
  return e.default_relative_tolerance;
}

namespace {
IntegratorOptions withTolerance(double rtol) {
  IntegratorOptions o;
  o.relative_tolerance = rtol;
  o.absolute_tolerance = 1e-2 * o.relative_tolerance;
  return o;
}
}  // namespace

IntegratorOptions defaultIntegratorOptions(const std::string& engine_name) {
  return withTolerance(defaultRelativeTolerance(engine_name));
}

IntegratorOptions defaultIntegratorOptions(const std::string& engine_name, DampingModel damping) {
  return withTolerance(defaultRelativeTolerance(engine_name, damping));
}

std::unique_ptr<Engine> makeEngine(const std::string& engine_name, const VehicleParameters& vehicle,
                                   const Scenario& scenario, const EngineSettings& settings) {
  checkPlausibility(vehicle);   // one check for every engine (model/Plausibility.h)
  const EngineInfo& info = registeredEngine(engine_name);   // registered names only
  try {
    return info.factory(vehicle, scenario, settings);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    // an engine's own exception (SimTK) never reaches a user without the context
    throw Error("the " + engine_name + " engine rejected the vehicle " + vehicle.source_file + " (" +
                carBodyModelName(vehicle.carbody.model) + " car body): " + e.what());
  }
}

}  // namespace railcar
