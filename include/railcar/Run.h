#pragma once
// railcar's public C++ API (docs/library.md), part 3: a run of a model, as `railcar run` does it.
#include <optional>
#include <string>

#include "railcar/Engines.h"
#include "output/SummaryKeys.h"   // the table of summary.json's keys: SummaryKey, summaryKeyTable()
#include "sim/Simulation.h"   // RunResult, IntegratorOptions, SteadyStateOptions, summarizeRun()

namespace railcar {

/// The options of one run (the CLI's run options of the same names).
struct RunOptions {
  std::string engine = "simbody";                    // --engine: a name of engineNames()
  IntegratorKind integrator = IntegratorKind::DormandPrince45;   // --integrator
  double rk4_step_s = 1.0e-4;                        // --step-s
  /// --rtol; empty: the engine's default (engineInfo(engine).default_relative_tolerance). The
  /// absolute tolerance is relative / 100 in the state's units (in, rad).
  std::optional<double> relative_tolerance;
  /// --event-location / --no-event-location: end a step at every clearance switch and rail-input
  /// kink (docs/numerics.md "Event location"); on by default.
  bool locate_events = true;
  /// --locate-stick-slip: with event location, also the friction_wedge bristles' branch switches
  /// (IntegratorOptions::locate_stick_slip); off by default.
  bool locate_stick_slip = false;
  SteadyStateOptions steady_state;                   // --settle-*: run until periodic
};

/// The integrator options of `options` for its engine (the engine's one default tolerance).
IntegratorOptions integratorOptionsFor(const RunOptions& options);
/// The same for a model with `damping` (the vehicle's damping.model): the engine's default
/// tolerance for that damping model (defaultRelativeTolerance(engine, damping)) unless given.
IntegratorOptions integratorOptionsFor(const RunOptions& options, DampingModel damping);

/// Runs the model from its static equilibrium for the scenario's duration (or until steady)
/// on a new engine `options.engine` and returns the channels at the output interval, the dense
/// samples and the run's statistics; summarizeRun(result) gives summary.json's content. Safe to
/// call from many threads at once on one Model. Throws railcar::Error for an unknown engine,
/// a diverging run or a failing integrator.
RunResult runModel(const Model& model, const RunOptions& options = {}, const ProgressCallback& progress = {});

}  // namespace railcar
