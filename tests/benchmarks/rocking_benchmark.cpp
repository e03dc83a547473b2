// Wall time per simulated second of the rocking case (17.5 mph), per engine, integrator
// and damping model, at each engine's default accuracy (defaultIntegratorOptions: rtol
// 1e-7 closed form, 1e-5 Simbody; docs/performance.md). Run: build/tests/railcar_benchmarks.
// Not part of ctest: speed is measured here, never asserted in tests.
#include <benchmark/benchmark.h>

#include "engines/EngineRegistry.h"
#include "model/VehicleLoader.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"

namespace {

void rocking(benchmark::State& state, const char* engine_name, railcar::ClosedFormVariant variant,
             railcar::IntegratorKind kind, railcar::DampingModel damping) {
  auto vehicle = railcar::loadVehicle(railcar::resolveVehiclePath(""));
  vehicle.damping.model = damping;
  auto scenario = railcar::loadScenario(railcar::resolveScenarioPath("rocking"), vehicle);
  scenario.duration_s = 5.0;
  railcar::IntegratorOptions io = railcar::defaultIntegratorOptions(engine_name);
  io.kind = kind;
  railcar::EngineSettings settings;
  settings.closedform_variant = variant;
  long evaluations = 0;
  for (auto _ : state) {
    auto engine = railcar::makeEngine(engine_name, vehicle, scenario, settings);
    const auto r = railcar::simulate(*engine, scenario, io);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.series.size());
  }
  state.counters["wall_s_per_simulated_s"] =
      benchmark::Counter(scenario.duration_s, benchmark::Counter::kIsIterationInvariantRate |
                                                  benchmark::Counter::kInvert);
  state.counters["evaluations_per_simulated_s"] = evaluations / scenario.duration_s;
}

using railcar::ClosedFormVariant;
using railcar::DampingModel;
using railcar::IntegratorKind;

BENCHMARK_CAPTURE(rocking, closedform_dopri5_viscous, "closedform", ClosedFormVariant::Paper,
                  IntegratorKind::DormandPrince45, DampingModel::Viscous)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(rocking, closedform_dopri5_coulomb, "closedform", ClosedFormVariant::Paper,
                  IntegratorKind::DormandPrince45, DampingModel::Coulomb)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(rocking, closedform_rk4_viscous, "closedform", ClosedFormVariant::Paper, IntegratorKind::RK4,
                  DampingModel::Viscous)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(rocking, closedform_corrected_dopri5_viscous, "closedform", ClosedFormVariant::Corrected,
                  IntegratorKind::DormandPrince45, DampingModel::Viscous)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(rocking, simbody_dopri5_viscous, "simbody", ClosedFormVariant::Paper,
                  IntegratorKind::DormandPrince45, DampingModel::Viscous)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(rocking, simbody_dopri5_coulomb, "simbody", ClosedFormVariant::Paper,
                  IntegratorKind::DormandPrince45, DampingModel::Coulomb)
    ->Unit(benchmark::kMillisecond);

}  // namespace
