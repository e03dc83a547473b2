// Which state components limit dopri5's steps, and what an absolute tolerance scaled to the
// velocities does (issue 16, docs/performance.md "Integrator and sample path"). Per case (rocking
// 17.5 mph 15 s, bounce 60 mph 3 s, viscous damping, the engine's default rtol and event
// location) and error norm ("scalar": atol = rtol/100 for every component, the default;
// "velocity_atol": the velocities' atol rtol x 10 in/s (rad/s for the angles' rates), the rest as
// the default), counters: evaluations_per_simulated_s, velocity_limited_share (trial steps that
// passed the error test whose error norm's largest term is a velocity's), bolster_vertical_rate_limited_share (of them
// the two bolsters' vertical velocities), and worst_peak_deviation: the largest deviation over
// all channels of the channel's maximum or minimum over the output samples from a reference run
// at rtol 1e-10, relative to the channel's largest magnitude there (channels below 1e-6 left out:
// tools/tolerance_table.py's criterion). Run:
//   build/tests/railcar_benchmarks --benchmark_filter=step_limits
// Not part of ctest: speed is measured, never asserted.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engines/EngineRegistry.h"
#include "model/VehicleLoader.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"

namespace {

struct Peaks {
  std::vector<double> hi, lo;
};

Peaks peaks(const railcar::TimeSeries& s) {
  Peaks p;
  for (std::size_t i = 0; i < s.channelNames().size(); ++i) {
    const auto& c = s.column(i);
    p.hi.push_back(*std::max_element(c.begin(), c.end()));
    p.lo.push_back(*std::min_element(c.begin(), c.end()));
  }
  return p;
}

void step_limits(benchmark::State& state, const std::string& engine_name, const std::string& scenario_name,
                 bool velocity_atol) {
  const railcar::VehicleParameters vehicle = railcar::loadVehicle(railcar::resolveVehiclePath(""));
  railcar::Scenario scenario = railcar::loadScenario(railcar::resolveScenarioPath(scenario_name), vehicle);
  if (scenario_name == "rocking") {
    scenario.speed_mph = 17.5;
    scenario.duration_s = 15.0;
  } else {
    scenario.duration_s = 3.0;
  }
  const railcar::RunControl control = railcar::runControlFor(scenario, vehicle);
  auto run = [&](const railcar::IntegratorOptions& io) {
    auto engine = railcar::makeEngine(engine_name, vehicle, scenario);
    return railcar::simulate(*engine, scenario, io, {}, control);
  };
  railcar::IntegratorOptions io = railcar::defaultIntegratorOptions(engine_name);
  auto probe = railcar::makeEngine(engine_name, vehicle, scenario);
  const int n = probe->numCoordinates();
  const std::vector<std::string> names = probe->coordinateNames();
  if (velocity_atol) {
    io.absolute_tolerances = Eigen::VectorXd::Constant(probe->stateSize(), io.absolute_tolerance);
    io.absolute_tolerances.segment(n, n).setConstant(10.0 * io.relative_tolerance);
  }
  railcar::solver::ErrorNormLog log;
  io.error_norm_log = &log;
  railcar::RunResult r;
  for (auto _ : state) {
    r = run(io);
    benchmark::DoNotOptimize(r.series.size());
  }
  long velocity = 0, bolster_vertical = 0, passed = 0;
  for (long c : log.accepted) passed += c;
  for (int i = n; i < 2 * n; ++i) {
    velocity += log.accepted[static_cast<std::size_t>(i)];
    if (names[static_cast<std::size_t>(i - n)].rfind("bolster_", 0) == 0 &&
        names[static_cast<std::size_t>(i - n)].find("_vertical_") != std::string::npos)
      bolster_vertical += log.accepted[static_cast<std::size_t>(i)];
  }
  railcar::IntegratorOptions tight = railcar::defaultIntegratorOptions(engine_name);
  tight.relative_tolerance = 1e-10;
  tight.absolute_tolerance = 1e-12;
  const Peaks ref = peaks(run(tight).series), got = peaks(r.series);
  double worst = 0.0;
  for (std::size_t i = 0; i < ref.hi.size(); ++i) {
    const double scale = std::max(std::fabs(ref.hi[i]), std::fabs(ref.lo[i]));
    if (scale < 1e-6) continue;
    worst = std::max(worst, std::max(std::fabs(ref.hi[i] - got.hi[i]), std::fabs(ref.lo[i] - got.lo[i])) / scale);
  }
  const double T = scenario.duration_s;
  const double steps = static_cast<double>(std::max<long>(1, passed));   // trials that passed the error test
  state.counters["evaluations_per_simulated_s"] = static_cast<double>(r.evaluations) / T;
  state.counters["steps_per_simulated_s"] = static_cast<double>(r.steps) / T;
  state.counters["velocity_limited_share"] = static_cast<double>(velocity) / steps;
  state.counters["bolster_vertical_rate_limited_share"] = static_cast<double>(bolster_vertical) / steps;
  state.counters["worst_peak_deviation"] = worst;
}

}  // namespace

#define STEP_LIMITS(ENGINE, SCEN)                                                                          \
  BENCHMARK_CAPTURE(step_limits, ENGINE##_##SCEN##_scalar, #ENGINE, #SCEN, false)                          \
      ->Unit(benchmark::kMillisecond)->Iterations(1);                                                      \
  BENCHMARK_CAPTURE(step_limits, ENGINE##_##SCEN##_velocity_atol, #ENGINE, #SCEN, true)                    \
      ->Unit(benchmark::kMillisecond)->Iterations(1)

STEP_LIMITS(closedform, rocking);
STEP_LIMITS(closedform, bounce);
STEP_LIMITS(compiled, rocking);
STEP_LIMITS(compiled, bounce);
