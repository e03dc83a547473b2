#include "sim/Simulation.h"

#include "output/SummaryKeys.h"

#include <chrono>
#include <algorithm>
#include <cmath>

#include "core/AllFinite.h"
#include "core/Error.h"
#include "core/Units.h"
#include "core/NumberText.h"
#include "solver/Integrators.h"

namespace railcar {

const char* variantName(ClosedFormVariant v) {
  return v == ClosedFormVariant::Corrected ? "corrected" : "paper";
}

ClosedFormVariant parseVariant(const std::string& text, const std::string& what) {
  if (text == "paper") return ClosedFormVariant::Paper;
  if (text == "corrected") return ClosedFormVariant::Corrected;
  throw Error(what + ": expected paper or corrected, got '" + text + "'");
}

RunControl runControlFor(const Scenario& scenario, const VehicleParameters& vehicle) {
  RunControl c;
  const double v = scenario.speed_mph * units::kInPerSecPerMph;
  const double wavelength = scenario.track.excitationWavelengthIn(vehicle.track.rail_length_in);
  if (v > 0.0 && wavelength > 0.0) c.excitation_period_s = wavelength / v;
  c.periodic_excitation = scenario.track.periodic();
  return c;
}

nlohmann::json summarizeRun(const RunResult& r) {
  nlohmann::json s = computeSummary(r.dense, r.summary_options);
  if (r.steady_state.requested) {
    const SteadyStateResult& ss = r.steady_state;
    s[summaryKeyName(SummaryKey::SteadyState)] = {{"channel", ss.channel},
                         {"settled", ss.settled},
                         {"settle_time_s", ss.settle_time_s},
                         {"amplitude", ss.amplitude},
                         {"cycle_amplitudes", ss.cycle_amplitudes}};
    s["definitions"]["steady_state"] =
        "per excitation period, max - min of the channel; settled once the last cycles' "
        "amplitudes lie within the tolerance x their mean; amplitude = their mean";
  }
  return s;
}

namespace {

/// Follows the per-cycle amplitude of one channel and decides when it has settled.
class SettleMonitor {
 public:
  SettleMonitor(const SteadyStateOptions& o, double period) : o_(o), period_(period) {}
  /// A dense sample; returns true once settled (at a cycle boundary).
  bool add(double t, double x) {
    const long cycle = static_cast<long>(std::floor(t / period_ * (1.0 + 1e-12)));
    if (cycle != cycle_ && have_) {
      amplitudes_.push_back(hi_ - lo_);
      last_boundary_ = static_cast<double>(cycle) * period_;
      have_ = false;
      if (settledNow()) return true;
    }
    cycle_ = cycle;
    if (!have_) {
      hi_ = lo_ = x;
      have_ = true;
    }
    hi_ = std::max(hi_, x);
    lo_ = std::min(lo_, x);
    return false;
  }
  const std::vector<double>& amplitudes() const { return amplitudes_; }
  double lastBoundary() const { return last_boundary_; }
  bool settled() const { return settled_; }
  double amplitude() const {
    const std::size_t m = std::min<std::size_t>(amplitudes_.size(), static_cast<std::size_t>(o_.cycles));
    if (m == 0) return 0.0;
    double sum = 0.0;
    for (std::size_t i = amplitudes_.size() - m; i < amplitudes_.size(); ++i) sum += amplitudes_[i];
    return sum / static_cast<double>(m);
  }

 private:
  bool settledNow() {
    // the first cycle holds the start transient of the record's first samples; need
    // `cycles` amplitudes after it
    if (amplitudes_.size() < static_cast<std::size_t>(o_.cycles) + 1) return false;
    double mx = -1e300, mn = 1e300;
    for (std::size_t i = amplitudes_.size() - o_.cycles; i < amplitudes_.size(); ++i) {
      mx = std::max(mx, amplitudes_[i]);
      mn = std::min(mn, amplitudes_[i]);
    }
    const double mean = amplitude();
    settled_ = mx - mn <= o_.tolerance * std::fabs(mean);
    return settled_;
  }
  SteadyStateOptions o_;
  double period_;
  long cycle_ = 0;
  bool have_ = false;
  double hi_ = 0.0, lo_ = 0.0;
  double last_boundary_ = 0.0;
  bool settled_ = false;
  std::vector<double> amplitudes_;
};

}  // namespace

RunResult simulate(Engine& engine, const Scenario& scenario, const IntegratorOptions& options,
                   const ProgressCallback& progress, const RunControl& control) {
  const auto wall_start = std::chrono::steady_clock::now();
  const long evals_before = engine.evaluationCount();
  RunResult result;
  result.series = TimeSeries(engine.channelNames());
  std::vector<std::string> dense_names = summaryChannels();
  for (const std::string& c : control.extra_dense_channels)
    if (std::find(dense_names.begin(), dense_names.end(), c) == dense_names.end()) dense_names.push_back(c);
  result.dense = TimeSeries(dense_names);
  const double period = control.excitation_period_s;
  if (period > 0.0) {
    result.summary_options.pp_window_s = period;
    result.summary_options.pp_window_source = "one excitation period: rail length / speed";
  }
  const SteadyStateOptions& ss = control.steady_state;
  if (ss.enabled || control.end_on_whole_cycles) {
    if (!(period > 0.0) || !control.periodic_excitation)
      throw Error(std::string(ss.enabled ? "steady state" : "continuing from a previous run") +
                  " needs a periodic track excitation (rail joints without an amplitude ramp or an input end); "
                  "scenario '" + scenario.name + "' has none");
    RAILCAR_CHECK(std::isfinite(ss.tolerance) && ss.tolerance > 0.0, "steady state",
                  "the settle tolerance must be positive");
    RAILCAR_CHECK(ss.cycles >= 2, "steady state", "at least 2 cycles must agree");
  }

  if (control.initial_state) {
    RAILCAR_CHECK(control.initial_state->size() == engine.stateSize(), "simulate",
                  "the start state has " + std::to_string(control.initial_state->size()) +
                      " entries; the engine's state has " + std::to_string(engine.stateSize()));
    result.initial_state = *control.initial_state;
  } else {
    // Section 4.2: the simulation starts from the static equilibrium, here solved on the
    // track under the car at t = 0, or on level track (the listing's start), docs/model.md.
    const RailInputs start = scenario.initial_equilibrium == InitialEquilibrium::TrackAtStart
                                 ? engine.railInputs(0.0)
                                 : RailInputs{};
    result.initial_state = engine.stateAtRest(engine.staticEquilibrium(start));
  }

  double t_end = ss.enabled ? ss.max_duration_s : scenario.duration_s;
  if (control.end_on_whole_cycles || ss.enabled)
    t_end = std::ceil(t_end / period - 1e-9) * period;
  solver::OutputGrid grid{0.0, t_end, scenario.output_interval_s};
  std::vector<double> breakpoints;
  for (double t : scenario.track.breakpoints_s())
    if (t < t_end) breakpoints.push_back(t);
  if (options.locate_events && options.kind == IntegratorKind::DormandPrince45) {
    // the rail inputs' kinks: no step straddles one (docs/numerics.md "Event location")
    for (double t : engine.inputKinkTimes(t_end)) breakpoints.push_back(t);
  }
  if (ss.enabled || control.end_on_whole_cycles) {
    // land on every cycle boundary, so a settled run ends exactly on one
    for (long c = 1; static_cast<double>(c) * period < t_end - 1e-9 * period; ++c)
      breakpoints.push_back(static_cast<double>(c) * period);
  }

  const std::vector<std::string>& names = engine.channelNames();
  std::vector<std::size_t> dense_index;
  for (const auto& c : dense_names) {
    const auto it = std::find(names.begin(), names.end(), c);
    RAILCAR_CHECK(it != names.end(), "simulate", "the engine has no channel '" + c + "' the dense samples need (summary, criteria)");
    dense_index.push_back(static_cast<std::size_t>(it - names.begin()));
  }
  std::size_t settle_index = 0;
  if (ss.enabled) {
    const auto it = std::find(names.begin(), names.end(), ss.channel);
    RAILCAR_CHECK(it != names.end(), "steady state", "no channel '" + ss.channel + "'");
    settle_index = static_cast<std::size_t>(it - names.begin());
  }
  SettleMonitor monitor(ss, period > 0.0 ? period : 1.0);

  std::vector<double> values, dense_values(dense_index.size());
  auto checkValues = [&](double t) {
    if (allFinite(values.data(), values.size())) return;   // only then the loop that names it
    for (std::size_t i = 0; i < values.size(); ++i)
      if (!std::isfinite(values[i]))
        throw Error("run diverged: channel " + names[i] + " is not finite at t = " + std::to_string(t) + " s");
  };
  auto recordDense = [&](double t, const Eigen::VectorXd& y) {
    engine.channels(t, y, values);
    checkValues(t);
    for (std::size_t i = 0; i < dense_index.size(); ++i) dense_values[i] = values[dense_index[i]];
    result.dense.append(t, dense_values);
    return ss.enabled && monitor.add(t, values[settle_index]);
  };
  recordDense(0.0, result.initial_state);

  const int n_out = grid.count();
  result.series.reserve(static_cast<std::size_t>(n_out));
  int k = 0;
  auto observer = [&](double t, const Eigen::VectorXd& y) {
    engine.channels(t, y, values);
    checkValues(t);
    result.series.append(t, values);
    result.final_state = y;
    ++k;
    if (progress && (k % 20 == 0 || k == n_out)) progress(double(k) / n_out, t);
  };
  Eigen::VectorXd mid;
  auto step_observer = [&](const solver::DenseStep& step) {
    const double tm = 0.5 * (step.t0 + step.t1);
    step.stateAt(tm, mid);
    recordDense(tm, mid);
    step.stateAt(step.t1, mid);
    return !recordDense(step.t1, mid);
  };
  auto f = [&engine](double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
    engine.derivative(t, y, ydot);
  };
  solver::IntegrationStats stats;
  try {
    if (options.kind == IntegratorKind::RK4) {
      stats = solver::integrateRK4(f, result.initial_state, grid, options.rk4_step_s, breakpoints, observer,
                                   step_observer);
    } else {
      solver::AdaptiveOptions ao;
      ao.relative_tolerance = options.relative_tolerance;
      ao.absolute_tolerance = options.absolute_tolerance;
      ao.absolute_tolerances = options.absolute_tolerances;
      ao.error_norm_log = options.error_norm_log;
      solver::EventFunctions events;
      if (options.locate_events) {
        // the stick-slip witnesses are the last ones: left off unless asked for
        events.count = engine.numWitnesses() - (options.locate_stick_slip ? 0 : engine.numStickSlipWitnesses());
        const int count = events.count;
        if (count == engine.numWitnesses()) {
          events.evaluate = [&engine](double t, const Eigen::VectorXd& y, Eigen::VectorXd& w) {
            engine.witnesses(t, y, w);
          };
        } else {   // the first `count` of them, through a kept buffer (no allocation per call)
          events.evaluate = [&engine, count, all = Eigen::VectorXd()](double t, const Eigen::VectorXd& y,
                                                                      Eigen::VectorXd& w) mutable {
            engine.witnesses(t, y, all);
            w = all.head(count);
          };
        }
      }
      stats = solver::integrateDopri5(f, result.initial_state, grid, ao, breakpoints, observer, step_observer,
                                      events);
    }
  } catch (const solver::ProgressError& e) {
    // the guard of docs/reliability.md "Run guards": name what usually makes a run this stiff
    throw Error(std::string(e.what()) + ". Likely causes (vehicle file keys; scenario " + scenario.source_file +
                "): a very stiff element (a *_stiffness_lb_per_in much above the shipped car's; "
                "damping.stick_slip_stiffness_lb_per_in with friction_wedge damping), a small "
                "damping.coulomb_regularization_velocity_in_per_s with coulomb damping, or the C-1 "
                "equivalent viscous damping C = 172/f at a low speed_mph (" +
                roundTripText(scenario.speed_mph) + " mph) with viscous damping");
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    // an engine's own exception (SimTK) never reaches a user without the context
    throw Error("the " + engine.name() + " engine failed during the run of " + scenario.source_file + ": " + e.what());
  }
  if (ss.enabled) {
    result.steady_state.requested = true;
    result.steady_state.settled = monitor.settled();
    result.steady_state.settle_time_s = monitor.settled() ? monitor.lastBoundary() : stats.t_final;
    result.steady_state.amplitude = monitor.amplitude();
    result.steady_state.channel = ss.channel;
    result.steady_state.cycle_amplitudes = monitor.amplitudes();
  }
  if (progress && stats.stopped_early) progress(1.0, stats.t_final);
  result.steps = stats.steps;
  result.rejected_steps = stats.rejected_steps;
  result.events = stats.events;
  result.event_restarts = stats.event_restarts;
  result.evaluations = engine.evaluationCount() - evals_before;
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace railcar
