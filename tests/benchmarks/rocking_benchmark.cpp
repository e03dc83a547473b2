// Wall time per simulated second of the rocking case (17.5 mph), per integrator
// and damping model. Run: build/tests/railcar_benchmarks. Not part of ctest:
// speed is measured here, never asserted in tests.
#include <benchmark/benchmark.h>

#include "model/VehicleLoader.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"

namespace {

void rocking(benchmark::State& state, railcar::IntegratorKind kind, railcar::DampingModel damping) {
  auto vehicle = railcar::loadVehicle(railcar::resolveVehiclePath(""));
  vehicle.damping.model = damping;
  auto scenario = railcar::loadScenario(railcar::resolveScenarioPath("rocking"), vehicle);
  scenario.duration_s = 5.0;
  railcar::IntegratorOptions io;
  io.kind = kind;
  long evaluations = 0;
  for (auto _ : state) {
    auto engine = railcar::makeEngine("closedform", vehicle, scenario);
    const auto r = railcar::simulate(*engine, scenario, io);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.series.size());
  }
  state.counters["wall_s_per_simulated_s"] =
      benchmark::Counter(scenario.duration_s, benchmark::Counter::kIsIterationInvariantRate |
                                                  benchmark::Counter::kInvert);
  state.counters["evaluations_per_simulated_s"] = evaluations / scenario.duration_s;
}

BENCHMARK_CAPTURE(rocking, dopri5_viscous, railcar::IntegratorKind::DormandPrince45, railcar::DampingModel::Viscous)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(rocking, dopri5_coulomb, railcar::IntegratorKind::DormandPrince45, railcar::DampingModel::Coulomb)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(rocking, rk4_viscous, railcar::IntegratorKind::RK4, railcar::DampingModel::Viscous)
    ->Unit(benchmark::kMillisecond);

}  // namespace
