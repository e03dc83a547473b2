// The public API's analyses (include/railcar/Analyses.h): what the commands static, modes,
// compare, audit and sweep compute, on a loaded model.
#include "railcar/Analyses.h"

#include <algorithm>
#include <exception>
#include <thread>

namespace railcar {

double StaticState::channel(const std::string& name) const {
  const auto it = std::find(channel_names.begin(), channel_names.end(), name);
  if (it == channel_names.end()) throw Error("static: missing channel " + name);
  return channels[static_cast<std::size_t>(it - channel_names.begin())];
}

StaticState staticState(const Model& model, const std::string& engine_name) {
  auto engine = makeEngineFor(model, engine_name);
  StaticState s;
  s.engine = engine->name();
  // the paper's static state: level track (App. A origin convention: free-length positions)
  s.q = engine->staticEquilibrium(RailInputs{});
  s.channel_names = engine->channelNames();
  engine->channels(0.0, engine->stateAtRest(s.q), s.channels);
  return s;
}

ModelModes modelModes(const Model& model, const std::string& engine_name,
                                 std::optional<double> angle_length_in) {
  VehicleParameters viscous = *model.vehicle;
  viscous.damping.model = DampingModel::Viscous;   // a Coulomb wedge has no linearization
  const Scenario level = analysis::levelTrackScenario(*model.scenario);
  auto engine = makeEngine(engine_name, viscous, level, model.settings);
  analysis::ModesOptions opt;
  if (angle_length_in)
    opt.angle_length_in = *angle_length_in;
  else
    opt.coordinate_scale_in = analysis::radiusOfGyrationScales(viscous);
  // a flexible car body's joint angles (docs/flexible.md): the car body's roll radius of gyration for
  // a twist, its pitch radius of gyration for a bending joint (the car body's q4 = psi1, q5 = phi1)
  if (!opt.coordinate_scale_in.empty()) {
    const std::vector<std::string> names = engine->coordinateNames();
    const double roll_scale = opt.coordinate_scale_in[3], pitch_scale = opt.coordinate_scale_in[4];
    for (std::size_t i = opt.coordinate_scale_in.size(); i < names.size(); ++i)
      opt.coordinate_scale_in.push_back(names[i].find("_bending_") != std::string::npos ? pitch_scale : roll_scale);
  }
  return {engine->name(), analysis::computeModes(*engine, opt)};
}

analysis::Comparison compareRuns(const Model& model, const RunOptions& reference, const RunOptions& other) {
  // both engines are built first (bad input fails before any run), then run on their own threads
  auto engine_a = makeEngineFor(model, reference.engine);
  auto engine_b = makeEngineFor(model, other.engine);
  const RunControl control = runControlFor(*model.scenario, *model.vehicle);
  RunResult ra, rb;
  std::exception_ptr ea, eb;
  auto run = [&](Engine& engine, const RunOptions& o, RunResult& r, std::exception_ptr& err) {
    try {
      r = simulate(engine, *model.scenario, integratorOptionsFor(o, model.vehicle->damping.model), {}, control);
    } catch (...) {
      err = std::current_exception();
    }
  };
  std::thread thread_b([&] { run(*engine_b, other, rb, eb); });
  run(*engine_a, reference, ra, ea);
  thread_b.join();
  if (ea) std::rethrow_exception(ea);
  if (eb) std::rethrow_exception(eb);
  return analysis::compareSeries(ra.series, rb.series, engine_a->name(), engine_b->name());
}

analysis::AuditResult auditEngines(const Model& model, const std::string& reference, const std::string& other,
                                   const analysis::AuditOptions& options) {
  auto a = makeEngineFor(model, reference);
  auto b = makeEngineFor(model, other);
  return analysis::runAudit(*a, *b, options);
}

analysis::SweepResult sweepSpeeds(const Model& model, const std::vector<double>& speeds_mph,
                                  const analysis::SweepOptions& options, const analysis::SweepProgress& progress) {
  analysis::SweepOptions o = options;
  o.engine_settings = model.settings;
  return analysis::runSweep(*model.vehicle, *model.scenario, speeds_mph, o, progress);
}

}  // namespace railcar
