// What the studies cost (issue 16, docs/performance.md "Speed for studies"): per engine and
// damping model, the rocking case (17.5 mph, 15 s) and the bounce case (60 mph, 3 s), each
// with the engine built inside the timed loop as a run of `railcar run` does; the cost of
// one derivative() and one channels() evaluation; and the 81-speed rocking sweep.
// Counters (CPU time of the benchmark's thread, so that the figures mean something on a
// loaded machine): cpu_s_per_simulated_s, evaluations_per_simulated_s, rejected_share
// (rejected / all attempted steps), steps_per_simulated_s, events_per_simulated_s (clearance
// switches located) and event_restarts_per_simulated_s (trial steps cut back to one); every case
// runs as by default, with event location, except the *_no_events cases
// (IntegratorOptions::locate_events = false, as before issue 16). Run, e.g.:
//   build/tests/railcar_benchmarks --benchmark_filter='study_run/closedform' \
//     --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
// Not part of ctest: speed is measured, never asserted.
#include <benchmark/benchmark.h>

#include <ctime>
#include <string>

#include "analysis/Sweep.h"
#include "model/VehicleLoader.h"
#include "scenario/ScenarioLoader.h"
#include "engines/EngineRegistry.h"
#include "sim/Simulation.h"

namespace {

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Case {
  railcar::VehicleParameters vehicle;
  railcar::Scenario scenario;
};

Case studyCase(const std::string& scenario_name, railcar::DampingModel damping, railcar::TruckType truck) {
  Case c;
  c.vehicle = railcar::loadVehicle(railcar::resolveVehiclePath(""));
  c.vehicle.damping.model = damping;
  c.vehicle.damping.truck_type = truck;
  c.scenario = railcar::loadScenario(railcar::resolveScenarioPath(scenario_name), c.vehicle);
  if (scenario_name == "rocking") {
    c.scenario.speed_mph = 17.5;
    c.scenario.duration_s = 15.0;
  } else {
    c.scenario.duration_s = 3.0;   // bounce at the scenario's 60 mph
  }
  return c;
}

void study_run(benchmark::State& state, const std::string& engine_name, const std::string& scenario_name,
               railcar::DampingModel damping, railcar::TruckType truck, bool locate_events = true,
               bool locate_stick_slip = false) {
  const Case c = studyCase(scenario_name, damping, truck);
  railcar::IntegratorOptions io = railcar::defaultIntegratorOptions(engine_name, damping);   // the damping model's default
  io.locate_events = locate_events;
  io.locate_stick_slip = locate_stick_slip;
  railcar::RunResult r;
  double cpu = 0.0;
  for (auto _ : state) {
    const double c0 = threadCpuSeconds();
    auto engine = railcar::makeEngine(engine_name, c.vehicle, c.scenario);
    r = railcar::simulate(*engine, c.scenario, io, {}, railcar::runControlFor(c.scenario, c.vehicle));
    cpu += threadCpuSeconds() - c0;
    benchmark::DoNotOptimize(r.series.size());
  }
  const double T = c.scenario.duration_s;
  state.counters["cpu_s_per_simulated_s"] = cpu / static_cast<double>(state.iterations()) / T;
  state.counters["evaluations_per_simulated_s"] = static_cast<double>(r.evaluations) / T;
  state.counters["steps_per_simulated_s"] = static_cast<double>(r.steps) / T;
  state.counters["events_per_simulated_s"] = static_cast<double>(r.events) / T;
  state.counters["event_restarts_per_simulated_s"] = static_cast<double>(r.event_restarts) / T;
  state.counters["rejected_share"] =
      static_cast<double>(r.rejected_steps) / static_cast<double>(std::max<long>(1, r.steps + r.rejected_steps));
}

/// One derivative() (or channels()) call at a state of the rocking run (its state at 5 s).
void study_evaluation(benchmark::State& state, const std::string& engine_name, bool channels) {
  Case c = studyCase("rocking", railcar::DampingModel::Viscous, railcar::TruckType::ConstantDamped);
  c.scenario.duration_s = 5.0;
  auto engine = railcar::makeEngine(engine_name, c.vehicle, c.scenario);
  const auto r = railcar::simulate(*engine, c.scenario, railcar::defaultIntegratorOptions(engine_name));
  const Eigen::VectorXd y = r.final_state;
  Eigen::VectorXd ydot(y.size());
  std::vector<double> values;
  double t = 5.0;
  for (auto _ : state) {
    if (channels)
      engine->channels(t, y, values);
    else
      engine->derivative(t, y, ydot);
    t += 1e-9;   // a new time each call: no cache may answer it
    benchmark::DoNotOptimize(ydot.data());
    benchmark::DoNotOptimize(values.data());
  }
}

/// `railcar sweep --speeds 10:30:0.25` on the rocking case (15 s per speed), `jobs` threads.
void study_sweep(benchmark::State& state, const std::string& engine_name, int jobs) {
  const Case c = studyCase("rocking", railcar::DampingModel::Viscous, railcar::TruckType::ConstantDamped);
  const auto speeds = railcar::analysis::parseSpeeds("10:30:0.25");
  railcar::analysis::SweepOptions o;
  o.engine = engine_name;
  o.integrator = railcar::defaultIntegratorOptions(engine_name);
  o.jobs = jobs;
  long evaluations = 0;
  for (auto _ : state) {
    const auto result = railcar::analysis::runSweep(c.vehicle, c.scenario, speeds, o);
    evaluations = 0;
    for (const auto& row : result.rows) evaluations += row.force_evaluations;
    benchmark::DoNotOptimize(result.rows.size());
  }
  state.counters["runs"] = static_cast<double>(speeds.size());
  state.counters["evaluations"] = static_cast<double>(evaluations);
}

using railcar::DampingModel;
using railcar::TruckType;

#define STUDY_RUNS(ENGINE, SCEN)                                                                        \
  BENCHMARK_CAPTURE(study_run, ENGINE##_##SCEN##_viscous, #ENGINE, #SCEN, DampingModel::Viscous,         \
                    TruckType::ConstantDamped)                                                           \
      ->Unit(benchmark::kMillisecond)                                                                    \
      ->MeasureProcessCPUTime();                                                                         \
  BENCHMARK_CAPTURE(study_run, ENGINE##_##SCEN##_coulomb, #ENGINE, #SCEN, DampingModel::Coulomb,         \
                    TruckType::ConstantDamped)                                                           \
      ->Unit(benchmark::kMillisecond)                                                                    \
      ->MeasureProcessCPUTime();                                                                         \
  BENCHMARK_CAPTURE(study_run, ENGINE##_##SCEN##_wedge_constant, #ENGINE, #SCEN, DampingModel::FrictionWedge, \
                    TruckType::ConstantDamped)                                                           \
      ->Unit(benchmark::kMillisecond)                                                                    \
      ->MeasureProcessCPUTime();                                                                         \
  BENCHMARK_CAPTURE(study_run, ENGINE##_##SCEN##_wedge_variable, #ENGINE, #SCEN, DampingModel::FrictionWedge, \
                    TruckType::VariableDamped)                                                           \
      ->Unit(benchmark::kMillisecond)                                                                    \
      ->MeasureProcessCPUTime()

STUDY_RUNS(closedform, rocking);
BENCHMARK_CAPTURE(study_run, closedform_rocking_viscous_no_events, "closedform", "rocking", DampingModel::Viscous,
                  TruckType::ConstantDamped, false)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(study_run, simbody_rocking_viscous_no_events, "simbody", "rocking", DampingModel::Viscous,
                  TruckType::ConstantDamped, false)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
// the stick-slip wedges' branch switches located too (--locate-stick-slip, docs/performance.md)
BENCHMARK_CAPTURE(study_run, closedform_rocking_wedge_constant_stick_slip_events, "closedform", "rocking",
                  DampingModel::FrictionWedge, TruckType::ConstantDamped, true, true)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(study_run, simbody_rocking_wedge_constant_stick_slip_events, "simbody", "rocking",
                  DampingModel::FrictionWedge, TruckType::ConstantDamped, true, true)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
STUDY_RUNS(closedform, bounce);
STUDY_RUNS(simbody, rocking);
STUDY_RUNS(simbody, bounce);

BENCHMARK_CAPTURE(study_evaluation, closedform_derivative, "closedform", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(study_evaluation, closedform_channels, "closedform", true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(study_evaluation, simbody_derivative, "simbody", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(study_evaluation, simbody_channels, "simbody", true)->Unit(benchmark::kMicrosecond);

BENCHMARK_CAPTURE(study_sweep, closedform_jobs1, "closedform", 1)
    ->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(study_sweep, closedform_jobs2, "closedform", 2)
    ->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(study_sweep, simbody_jobs1, "simbody", 1)
    ->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(study_sweep, simbody_jobs2, "simbody", 2)
    ->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

// The exact compiled engine (docs/compiled.md): viscous and Coulomb (it declines the stick-slip
// friction_wedge), the evaluations, the sweep.
BENCHMARK_CAPTURE(study_run, compiled_rocking_viscous, "compiled", "rocking", DampingModel::Viscous,
                  TruckType::ConstantDamped)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(study_run, compiled_rocking_coulomb, "compiled", "rocking", DampingModel::Coulomb,
                  TruckType::ConstantDamped)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(study_run, compiled_bounce_viscous, "compiled", "bounce", DampingModel::Viscous,
                  TruckType::ConstantDamped)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(study_run, compiled_rocking_viscous_events, "compiled", "rocking", DampingModel::Viscous,
                  TruckType::ConstantDamped, true)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(study_evaluation, compiled_derivative, "compiled", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(study_evaluation, compiled_channels, "compiled", true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(study_sweep, compiled_jobs1, "compiled", 1)
    ->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(study_sweep, compiled_jobs2, "compiled", 2)
    ->Unit(benchmark::kSecond)->Iterations(1)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
