// What the wedge laws cost (docs/damping.md "Speed"): wall time per simulated second of the
// rocking case at 17.5 mph with equivalent viscous, SGNFUN Coulomb and friction_wedge
// (constant- and variable-damped) wedges, on both engines (Dormand-Prince, default
// tolerances). Run: build-damping/tests/railcar_benchmarks --benchmark_filter=damping.
// Not part of ctest: speed is measured, never asserted. Issue 5's target: the stick-slip
// Coulomb run under 10x the viscous run's wall time.
#include <string>

#include <benchmark/benchmark.h>

#include "engines/EngineRegistry.h"
#include "model/VehicleLoader.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"

namespace {

void damping(benchmark::State& state, const std::string& engine_name, railcar::DampingModel model,
             railcar::TruckType truck) {
  auto vehicle = railcar::loadVehicle(railcar::resolveVehiclePath(""));
  vehicle.damping.model = model;
  vehicle.damping.truck_type = truck;
  auto scenario = railcar::loadScenario(railcar::resolveScenarioPath("rocking"), vehicle);
  scenario.speed_mph = 17.5;
  scenario.duration_s = 5.0;
  railcar::IntegratorOptions io;
  long evaluations = 0;
  for (auto _ : state) {
    auto engine = railcar::makeEngine(engine_name, vehicle, scenario);
    const auto r = railcar::simulate(*engine, scenario, io);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.series.size());
  }
  state.counters["wall_s_per_simulated_s"] =
      benchmark::Counter(scenario.duration_s, benchmark::Counter::kIsIterationInvariantRate |
                                                  benchmark::Counter::kInvert);
  state.counters["evaluations_per_simulated_s"] = evaluations / scenario.duration_s;
}

using railcar::DampingModel;
using railcar::TruckType;
BENCHMARK_CAPTURE(damping, closedform_viscous, "closedform", DampingModel::Viscous, TruckType::ConstantDamped)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(damping, closedform_coulomb, "closedform", DampingModel::Coulomb, TruckType::ConstantDamped)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(damping, closedform_wedge_constant, "closedform", DampingModel::FrictionWedge,
                  TruckType::ConstantDamped)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(damping, closedform_wedge_variable, "closedform", DampingModel::FrictionWedge,
                  TruckType::VariableDamped)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(damping, simbody_viscous, "simbody", DampingModel::Viscous, TruckType::ConstantDamped)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(damping, simbody_coulomb, "simbody", DampingModel::Coulomb, TruckType::ConstantDamped)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(damping, simbody_stick_slip_constant, "simbody", DampingModel::FrictionWedge,
                  TruckType::ConstantDamped)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(damping, simbody_stick_slip_variable, "simbody", DampingModel::FrictionWedge,
                  TruckType::VariableDamped)
    ->Unit(benchmark::kMillisecond);

}  // namespace
