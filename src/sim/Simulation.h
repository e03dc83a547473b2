#pragma once
// Runs an engine through a scenario and samples its channels.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/VehicleParameters.h"
#include "output/Summary.h"
#include "output/TimeSeries.h"
#include "scenario/Scenario.h"
#include "sim/Engine.h"
#include "sim/EngineSettings.h"
#include "solver/Integrators.h"

namespace railcar {

enum class IntegratorKind { RK4, DormandPrince45 };

struct IntegratorOptions {
  IntegratorKind kind = IntegratorKind::DormandPrince45;
  double rk4_step_s = 1.0e-4;          // fixed step of RK4 (docs/numerics.md)
  double relative_tolerance = 1.0e-7;  // adaptive method (docs/numerics.md)
  double absolute_tolerance = 1.0e-9;  // in the state's units (in, rad, in/s, rad/s)
  /// dopri5 locates the switches of the engine's clearances (Engine::witnesses), ends a step at
  /// each and stops at the rail inputs' kinks (docs/numerics.md "Event location"). On by
  /// default since issue 16 (fewer evaluations, almost no rejected steps, and the energy balance
  /// closes to round-off); false: the integrator steps over them (--no-event-location).
  bool locate_events = true;
  /// With locate_events, also the stick-slip wedges' branch switches (friction_wedge damping,
  /// Engine::numStickSlipWitnesses, docs/numerics.md "Event location"). Off by default: measured
  /// on the rocking case, it costs 1.5-2.2 times the evaluations for peaks 1.2-3.2x closer to the
  /// reference, and it does not bring Simbody's friction_wedge within 0.1% at rtol 1e-5
  /// (docs/performance.md); --locate-stick-slip.
  bool locate_stick_slip = false;
  /// dopri5's absolute tolerance per state component (the engine's stateSize() entries, in the
  /// state's units); empty: absolute_tolerance for every component.
  Eigen::VectorXd absolute_tolerances;
  /// Diagnostic: when set, dopri5 counts per state component the trial steps whose error norm's
  /// largest term is that component's (solver::ErrorNormLog; docs/performance.md "Integrator and
  /// sample path").
  solver::ErrorNormLog* error_norm_log = nullptr;
};

/// Called now and then with the fraction done (0..1) and the simulated time.
using ProgressCallback = std::function<void(double fraction, double time_s)>;

/// Run until the response is periodic (docs/analysis.md "Steady state"): after every
/// excitation period the amplitude (max - min within the period) of `channel` is noted;
/// the run stops once the last `cycles` amplitudes lie within `tolerance` x their mean of
/// each other, or at `max_duration_s` ("not settled").
struct SteadyStateOptions {
  bool enabled = false;
  double tolerance = 0.01;
  int cycles = 5;
  double max_duration_s = 120.0;
  std::string channel = "carbody_roll_deg";
};

/// How a run is driven beyond the scenario: the excitation period (for the metrics'
/// windows and the steady state), the steady-state stop, and a start state.
struct RunControl {
  /// Period of the track excitation (rail length / speed), s; 0 when the track is not
  /// periodic (then the peak-to-peak window is the default 1 s).
  double excitation_period_s = 0.0;
  /// The excitation repeats with that period for the whole run (rail joints only, without an
  /// amplitude ramp, an input end or a number of cycles): needed by the steady state.
  bool periodic_excitation = false;
  SteadyStateOptions steady_state;
  /// End the run on a whole number of excitation periods (the duration rounded up), so a
  /// following run can continue from its final state in phase with the track.
  bool end_on_whole_cycles = false;
  /// Start from this state instead of the static equilibrium (sweep --direction).
  std::optional<Eigen::VectorXd> initial_state;
  /// Channels recorded on the dense samples (RunResult::dense) besides summaryChannels(),
  /// e.g. what the criteria of src/studies evaluate; each must be one of the engine's.
  std::vector<std::string> extra_dense_channels;
};

/// The RunControl of a scenario on a vehicle: its excitation period (rail joints: rail
/// length / speed; a repeated-cosines perturbation: its wavelength / speed; else none) and
/// whether the excitation is periodic; nothing else set.
RunControl runControlFor(const Scenario& scenario, const VehicleParameters& vehicle);

struct SteadyStateResult {
  bool requested = false;
  bool settled = false;
  double settle_time_s = 0.0;           // time at the end of the last cycle examined
  double amplitude = 0.0;               // mean of the last `cycles` amplitudes (units of the channel)
  std::string channel;
  std::vector<double> cycle_amplitudes; // one per completed excitation period
};

struct RunResult {
  TimeSeries series;                   // the channels at the scenario's output interval
  /// The summary's channels (summaryChannels(), then RunControl::extra_dense_channels) at
  /// the integrator's own samples: the start,
  /// then every accepted step's midpoint (dense output) and end; independent of the
  /// output interval. The summary is computed from these.
  TimeSeries dense;
  SummaryOptions summary_options;      // the window and filter the summary uses
  SteadyStateResult steady_state;
  Eigen::VectorXd initial_state;       // [q; qdot] at t = 0 (the solved equilibrium)
  Eigen::VectorXd final_state;         // the state at the last sample
  long evaluations = 0;                // derivative() calls during the run
  long steps = 0;                      // accepted integration steps
  long rejected_steps = 0;
  long events = 0;                     // clearance switches located (steps ended at one)
  long event_restarts = 0;             // trial steps cut back to a switch
  double wall_time_s = 0.0;
};

/// The summary of a run (computeSummary of its dense samples with its options), with the
/// steady-state result under "steady_state" when one was requested.
nlohmann::json summarizeRun(const RunResult& result);

/// Integrates from the scenario's initial equilibrium to scenario.duration_s and
/// samples every scenario.output_interval_s. Throws railcar::Error if the run
/// diverges (non-finite state) or the integrator fails; never returns NaN data.
RunResult simulate(Engine& engine, const Scenario& scenario, const IntegratorOptions& options,
                   const ProgressCallback& progress = {}, const RunControl& control = {});

}  // namespace railcar

