// A 100-mile measured geometry file at 1-ft spacing (issue 11): its size, the time to load it
// (read, convert, resample onto the grid, tangents), and the rocking case's wall time per
// simulated second without and with it (the file holds zeros on top of the built-in joints, so
// both runs integrate the same motion with the same steps and the difference is the cost of
// sampling the file at the eight wheels). Run: build/tests/railcar_benchmarks
// --benchmark_filter=track. Not part of ctest.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "engines/EngineRegistry.h"
#include "model/VehicleLoader.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"
#include "track/GeometryFile.h"
#include "track/MeasuredTrack.h"

namespace {

constexpr long kRows = 100L * 5280L + 1L;   // 100 miles at 1 ft

const std::string& hundredMileFile() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() / "railcar-bench-100mi.csv").string();
    std::vector<double> s(kRows);
    std::array<std::vector<double>, 4> ch;
    for (auto& c : ch) c.assign(kRows, 0.0);
    for (long k = 0; k < kRows; ++k) s[k] = 12.0 * double(k);
    railcar::writeGeometryFile(p, s, ch);
    return p;
  }();
  return path;
}

void track_load_100mi(benchmark::State& state) {
  const std::string& file = hundredMileFile();
  railcar::MeasuredSpec spec;
  spec.file = file;
  for (auto _ : state) {
    railcar::MeasuredTrack t(spec, railcar::WheelBase{}, 0.0);
    benchmark::DoNotOptimize(t.samples().size());
  }
  state.counters["file_MB"] = double(std::filesystem::file_size(file)) / 1e6;
  state.counters["rows"] = double(kRows);
}

/// The rocking case, 5 s, with the 100-mile file of zeros added to its track or not.
railcar::Scenario rockingScenario(const railcar::VehicleParameters& vehicle, bool with_file) {
  auto scenario = railcar::loadScenario(railcar::resolveScenarioPath("rocking"), vehicle);
  scenario.duration_s = 5.0;
  if (with_file) {
    railcar::MeasuredSpec m;
    m.file = hundredMileFile();
    scenario.track.measured.push_back(m);
  }
  return scenario;
}

void track_rocking(benchmark::State& state, const char* engine_name, bool with_file) {
  const auto vehicle = railcar::loadVehicle(railcar::resolveVehiclePath(""));
  const auto scenario = rockingScenario(vehicle, with_file);
  const railcar::IntegratorOptions io = railcar::defaultIntegratorOptions(engine_name);
  long evaluations = 0;
  for (auto _ : state) {
    auto engine = railcar::makeEngine(engine_name, vehicle, scenario);   // includes loading the file
    const auto r = railcar::simulate(*engine, scenario, io);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r.series.size());
  }
  state.counters["wall_s_per_simulated_s"] = benchmark::Counter(
      scenario.duration_s, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["evaluations_per_simulated_s"] = evaluations / scenario.duration_s;
}

void track_rocking_sampling_only(benchmark::State& state, const char* engine_name, bool with_file) {
  // the same runs with the engine (and the file) built outside the timed loop
  const auto vehicle = railcar::loadVehicle(railcar::resolveVehiclePath(""));
  const auto scenario = rockingScenario(vehicle, with_file);
  const railcar::IntegratorOptions io = railcar::defaultIntegratorOptions(engine_name);
  auto engine = railcar::makeEngine(engine_name, vehicle, scenario);
  for (auto _ : state) {
    const auto r = railcar::simulate(*engine, scenario, io);
    benchmark::DoNotOptimize(r.series.size());
  }
  state.counters["wall_s_per_simulated_s"] = benchmark::Counter(
      scenario.duration_s, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(track_load_100mi)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_rocking, closedform_builtin, "closedform", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_rocking, closedform_with_100mi_file, "closedform", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_rocking, simbody_builtin, "simbody", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_rocking, simbody_with_100mi_file, "simbody", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_rocking_sampling_only, closedform_builtin, "closedform", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_rocking_sampling_only, closedform_with_100mi_file, "closedform", true)
    ->Unit(benchmark::kMillisecond);
