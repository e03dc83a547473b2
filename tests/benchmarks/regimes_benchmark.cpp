// The whole shipped tangent-track suite (models/suites/tangent-track.yaml, issue 12) through
// studies::runStudy on 2 threads, per engine: wall time of the suite and cases per second
// (counters). One iteration each (a suite takes minutes). Run: build/tests/railcar_benchmarks
// --benchmark_filter=regimes. Not part of ctest; figures in docs/performance.md.
#include <benchmark/benchmark.h>

#include "model/VehicleLoader.h"
#include "scenario/ScenarioLoader.h"
#include "studies/RegimeStudy.h"

namespace {

void regimes_tangent_track(benchmark::State& state, const char* engine) {
  const railcar::studies::Suite suite =
      railcar::studies::loadSuite(railcar::modelsDirectory() + "/suites/tangent-track.yaml");
  const railcar::VehicleParameters vehicle = railcar::loadVehicle(railcar::resolveVehiclePath(""));
  railcar::studies::StudyOptions o;
  o.engine = engine;
  o.jobs = 2;
  std::size_t cases = 0;
  double simulated = 0.0;
  for (auto _ : state) {
    const railcar::studies::StudyResult r = railcar::studies::runStudy(suite, vehicle, o);
    cases = r.cases;
    simulated = 0.0;
    for (const auto& g : r.regimes)
      for (const auto& c : g.cases) simulated += c.duration_s;
    benchmark::DoNotOptimize(r.pass);
  }
  state.counters["cases"] = static_cast<double>(cases);
  state.counters["cases_per_s"] = benchmark::Counter(static_cast<double>(cases), benchmark::Counter::kIsRate);
  state.counters["simulated_s"] = simulated;
}

BENCHMARK_CAPTURE(regimes_tangent_track, closedform, "closedform")->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK_CAPTURE(regimes_tangent_track, simbody, "simbody")->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
