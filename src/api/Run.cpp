// The public API's runs (include/railcar/Engines.h, Run.h).
#include "railcar/Run.h"

#include "railcar/railcar.h"

namespace railcar {

const char* libraryVersion() { return RAILCAR_VERSION; }

std::unique_ptr<Engine> makeEngineFor(const Model& model, const std::string& engine_name) {
  RAILCAR_CHECK(model.vehicle && model.scenario, "model", "not loaded (use loadModelFiles() or makeModel())");
  return makeEngine(engine_name, *model.vehicle, *model.scenario, model.settings);
}

namespace {
/// `o` (the engine's default tolerances) with the options' integrator, step, tolerance, events.
IntegratorOptions withRunOptions(IntegratorOptions o, const RunOptions& options) {
  o.kind = options.integrator;
  o.rk4_step_s = options.rk4_step_s;
  if (options.relative_tolerance) {
    o.relative_tolerance = *options.relative_tolerance;
    o.absolute_tolerance = *options.relative_tolerance * 1e-2;
  }
  o.locate_events = options.locate_events;
  o.locate_stick_slip = options.locate_stick_slip;
  return o;
}
}  // namespace

IntegratorOptions integratorOptionsFor(const RunOptions& options) {
  return withRunOptions(defaultIntegratorOptions(options.engine), options);
}

IntegratorOptions integratorOptionsFor(const RunOptions& options, DampingModel damping) {
  return withRunOptions(defaultIntegratorOptions(options.engine, damping), options);
}

RunResult runModel(const Model& model, const RunOptions& options, const ProgressCallback& progress) {
  auto engine = makeEngineFor(model, options.engine);   // the run's own state
  RunControl control = runControlFor(*model.scenario, *model.vehicle);
  control.steady_state = options.steady_state;
  return simulate(*engine, *model.scenario, integratorOptionsFor(options, model.vehicle->damping.model), progress,
                  control);
}

}  // namespace railcar
