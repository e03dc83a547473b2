#pragma once
// Time integrators for y' = f(t, y): the paper's fixed-step fourth-order
// Runge-Kutta (section 5.6, subroutine RUNG) and an adaptive, error-controlled
// Dormand-Prince 5(4) method with dense output (Hairer, Norsett & Wanner,
// "Solving ODEs I", II.5, code DOPRI5). Both report the state at equally spaced
// output times and never step across a declared breakpoint (a known
// discontinuity of the inputs, e.g. the end of the bounce profile).
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/Error.h"

namespace railcar::solver {

using OdeFunction = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot)>;
/// Called at each output time t0, t0 + dt, ..., t_end with the state there.
using Observer = std::function<void(double t, const Eigen::VectorXd& y)>;

/// The integrator's continuous solution over one accepted step [t0, t1]: the dense output
/// of the method (Dormand-Prince: its 4th-order interpolant; RK4: linear between the step's
/// ends, whose steps are small, docs/numerics.md).
class DenseStep {
 public:
  virtual ~DenseStep() = default;
  double t0 = 0.0, t1 = 0.0;
  /// The state at t in [t0, t1].
  virtual void stateAt(double t, Eigen::VectorXd& y) const = 0;
};
/// Called after every accepted step, before the output times inside it are reported.
/// Returning false ends the integration at the step's end t1: the observer then gets a
/// last sample at t1 (unless t1 is an output time anyway), and the run stops there.
using StepObserver = std::function<bool(const DenseStep& step)>;

struct OutputGrid {
  double t0;
  double t_end;
  double dt;            // output interval; the last sample is at t_end
  int count() const;    // number of samples, including t0 and t_end
  double at(int k) const;
};

/// The progress guard of every run (docs/reliability.md "Run guards"): an integration stops with a
/// ProgressError instead of spinning when it would need more than
///   kMaxEvaluationsBase + kMaxEvaluationsPerSecond * (t_end - t0)
/// derivative evaluations (an average dopri5 step of 6 us; RK4 is checked before it starts), or
/// when the adaptive step falls below 1e-14 max(1, t) s (round-off: t + h == t). A larger floor
/// is no guard: the controller legitimately shrinks the first steps to 1e-12 s and recovers. The normal runs need 3e3 to 7e4
/// evaluations per simulated second (railcar bench).
inline constexpr double kMaxEvaluationsBase = 1.0e7;
inline constexpr double kMaxEvaluationsPerSecond = 1.0e6;
double maxEvaluations(const OutputGrid& grid);

/// The integration makes no progress (the model is too stiff for any affordable step).
class ProgressError : public Error {
 public:
  using Error::Error;
};

/// Witness functions of a model's switches (docs/numerics.md "Event location"): w_i(t, y) changes
/// sign exactly where the right-hand side switches (a clearance closes or opens: w = its gap).
/// dopri5 locates each sign change on its dense output to within `time_tolerance` and restarts
/// the step there, so that no step straddles a switch.
struct EventFunctions {
  int count = 0;                       // number of witnesses (0: no event location)
  std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& w)> evaluate;
  double time_tolerance = 1e-7;        // s: the located switch lies within this after the step's end
};

struct IntegrationStats {
  long steps = 0;
  long rejected_steps = 0;             // by the error control
  long events = 0;                     // switches located (steps ended at a sign change)
  long event_restarts = 0;             // trial steps cut back to a located switch
  long witness_evaluations = 0;
  long evaluations = 0;
  bool stopped_early = false;   // the step observer ended the run
  double t_final = 0.0;         // time of the last state reported
};

/// Classical RK4 with steps no larger than h, shortened to land on output times and
/// breakpoints. Throws railcar::Error if the state becomes non-finite, ProgressError if the
/// run would need more than maxEvaluations(grid).
IntegrationStats integrateRK4(const OdeFunction& f, const Eigen::VectorXd& y0, const OutputGrid& grid,
                              double h, const std::vector<double>& breakpoints, const Observer& observer,
                              const StepObserver& step_observer = {});

/// Which state components limit dopri5's steps (a diagnostic, docs/performance.md "Integrator and
/// sample path"): per component, the trial steps whose error norm's largest term is that
/// component's: those that pass the error test (accepted, or then cut back to a located switch)
/// and the rejected ones apart.
struct ErrorNormLog {
  std::vector<long> accepted, rejected;
};

struct AdaptiveOptions {
  double relative_tolerance = 1e-7;
  double absolute_tolerance = 1e-9;
  /// Per-component absolute tolerances in the state's units (size of the state); empty:
  /// absolute_tolerance for every component.
  Eigen::VectorXd absolute_tolerances;
  double initial_step = 1e-4;
  double max_step = 0.0;        // 0: unlimited
  ErrorNormLog* error_norm_log = nullptr;   // filled when set
};

/// Dormand-Prince 5(4) with PI step-size control and 4th-order dense output.
/// Throws railcar::Error on a non-finite state, ProgressError on a step below 1e-14 max(1, t) s or more
/// than maxEvaluations(grid) evaluations.
/// With `events` (count > 0): every trial step's end is checked for sign changes of the
/// witnesses; the earliest is located on the step's dense output (Illinois' regula falsi) and the
/// step is taken again to end just past it (an event restart, not a rejection).
IntegrationStats integrateDopri5(const OdeFunction& f, const Eigen::VectorXd& y0, const OutputGrid& grid,
                                 const AdaptiveOptions& options, const std::vector<double>& breakpoints,
                                 const Observer& observer, const StepObserver& step_observer = {},
                                 const EventFunctions& events = {});

}  // namespace railcar::solver
