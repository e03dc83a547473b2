#pragma once
// Runs an engine through a scenario and samples its channels.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "model/VehicleParameters.h"
#include "output/TimeSeries.h"
#include "scenario/Scenario.h"
#include "sim/Engine.h"
#include "sim/EngineSettings.h"

namespace railcar {

enum class IntegratorKind { RK4, DormandPrince45 };

struct IntegratorOptions {
  IntegratorKind kind = IntegratorKind::DormandPrince45;
  double rk4_step_s = 1.0e-4;          // fixed step of RK4 (docs/numerics.md)
  double relative_tolerance = 1.0e-7;  // adaptive method (docs/numerics.md)
  double absolute_tolerance = 1.0e-9;  // in the state's units (in, rad, in/s, rad/s)
};

/// Called now and then with the fraction done (0..1) and the simulated time.
using ProgressCallback = std::function<void(double fraction, double time_s)>;

struct RunResult {
  TimeSeries series;
  Eigen::VectorXd initial_state;       // [q; qdot] at t = 0 (the solved equilibrium)
  long evaluations = 0;                // derivative() calls during the run
  double wall_time_s = 0.0;
};

/// The engine's default dopri5 relative tolerance, the cheapest that meets the 0.1%
/// headline-output accuracy on the rocking, bounce and Coulomb cases (docs/performance.md):
/// 1e-7 for the closed form (its cost hardly depends on it), 1e-5 for Simbody.
double defaultRelativeTolerance(const std::string& engine_name);
/// IntegratorOptions{} with the engine's default tolerances (absolute = relative / 100).
IntegratorOptions defaultIntegratorOptions(const std::string& engine_name);

/// Names makeEngine() accepts: "closedform" (the paper's equations, src/closedform/) and
/// "simbody" (the Simbody multibody model, src/simbody/).
const std::vector<std::string>& engineNames();

/// Builds the engine named `engine_name` ("closedform" or "simbody") for a vehicle and
/// scenario; `settings` chooses the closed-form variant. Throws railcar::Error for an unknown
/// engine.
std::unique_ptr<Engine> makeEngine(const std::string& engine_name, const VehicleParameters& vehicle,
                                   const Scenario& scenario, const EngineSettings& settings = {});

/// Integrates from the scenario's initial equilibrium to scenario.duration_s and
/// samples every scenario.output_interval_s. Throws railcar::Error if the run
/// diverges (non-finite state) or the integrator fails; never returns NaN data.
RunResult simulate(Engine& engine, const Scenario& scenario, const IntegratorOptions& options,
                   const ProgressCallback& progress = {});

}  // namespace railcar
