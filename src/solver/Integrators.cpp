#include "solver/Integrators.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/AllFinite.h"
#include "core/Error.h"
#include "core/NumberText.h"

namespace railcar::solver {

int OutputGrid::count() const {
  // samples at t0 + k dt while <= t_end (within round-off), plus t_end itself; counted in double
  // first: a cast of 1e12 to int is undefined (it gave one sample, issue 15)
  const double intervals = std::floor((t_end - t0) / dt + 1e-9);
  if (!(std::isfinite(t0) && std::isfinite(t_end) && dt > 0.0 && intervals >= 0.0 &&
        intervals <= static_cast<double>(std::numeric_limits<int>::max() - 2)))
    throw Error("output grid: " + roundTripText(t_end - t0) + " s at an interval of " + roundTripText(dt) +
                " s has no representable sample count (check duration_s and output_interval_s)");
  const int n = static_cast<int>(intervals);
  const bool ends_on_grid = std::fabs(t0 + n * dt - t_end) <= 1e-9 * std::max(1.0, t_end);
  return n + (ends_on_grid ? 1 : 2);
}

double maxEvaluations(const OutputGrid& grid) {
  return kMaxEvaluationsBase + kMaxEvaluationsPerSecond * (grid.t_end - grid.t0);
}

double OutputGrid::at(int k) const {
  const int n = count();
  return k == n - 1 ? t_end : t0 + k * dt;
}

namespace {

void checkFinite(const Eigen::VectorXd& y, double t) {
  if (!allFinite(y.data(), static_cast<std::size_t>(y.size())))
    throw Error("integrator: the state became non-finite at t = " + roundTripText(t) +
                " s (the run diverged)");
}

/// How far from a breakpoint b the stages that end or start a step there evaluate the right-hand
/// side: at b - d (the left limit) and b + d (the right limit). A breakpoint computed from a
/// formula (a rail joint's cusp at (pi k + phase) / omega) lies within a few ulps of the true
/// kink, and the inputs at exactly b (sin(pi k) ~ +-1e-16) fall on either side at random: 1e-12 s
/// (relative, above 1 s) is far outside that round-off and changes f by f' d, far below any
/// tolerance. Kinks closer together than this are one breakpoint (Track::kinkTimes).
double breakpointSide(double b) { return 1e-12 * std::max(1.0, std::fabs(b)); }

/// Next time the integrator must stop at: the next output time or breakpoint.
double nextStop(double t, double t_out, const std::vector<double>& breakpoints) {
  double stop = t_out;
  for (double b : breakpoints)
    if (b > t + 1e-12 && b < stop) stop = b;
  return stop;
}

/// RK4's dense output: linear between the ends of a step.
class LinearStep : public DenseStep {
 public:
  const Eigen::VectorXd* y0 = nullptr;
  const Eigen::VectorXd* y1 = nullptr;
  void stateAt(double t, Eigen::VectorXd& y) const override {
    const double th = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
    y = (1.0 - th) * (*y0) + th * (*y1);
  }
};

/// Dormand-Prince's continuous extension (Hairer's CONTD5) of a step of length h from t0; the
/// step reported may end a little past t0 + h (t1 > t0 + h: carried across a located switch,
/// docs/numerics.md "Event location"), where the polynomial is extrapolated.
class DopriStep : public DenseStep {
 public:
  const Eigen::VectorXd *r1 = nullptr, *r2 = nullptr, *r3 = nullptr, *r4 = nullptr, *r5 = nullptr,
                        *y_end = nullptr;   // r1: the step's start state
  double h = 0.0;   // the step the coefficients are for
  void stateAt(double t, Eigen::VectorXd& y) const override {
    if (t >= t1) {
      y = *y_end;
      return;
    }
    polynomialAt(t, y);
  }
  void polynomialAt(double t, Eigen::VectorXd& y) const {
    const double th = (t - t0) / h;
    const double th1 = 1.0 - th;
    y = *r1 + th * (*r2 + th1 * (*r3 + th * (*r4 + th1 * *r5)));
  }
};

/// Whether any witness has left the side (w < 0 or not) it had in `w0`.
bool anySwitched(const Eigen::VectorXd& w0, const Eigen::VectorXd& w) {
  for (Eigen::Index i = 0; i < w0.size(); ++i)
    if ((w0[i] < 0.0) != (w[i] < 0.0)) return true;
  return false;
}

/// A located switch: no witness has switched at a, one has at b, b - a <= the time tolerance.
struct SwitchBracket {
  double a, b;
};

/// The earliest switch of the witnesses inside a step, given their values w0 at its start and w1
/// at its end (some switched): the bracket [a, b] around it (Illinois' regula falsi on the
/// earliest linear root estimate, halving when one end stalls).
SwitchBracket locateSwitch(const EventFunctions& events, const DenseStep& step, const Eigen::VectorXd& w0,
                           const Eigen::VectorXd& w1, Eigen::VectorXd& y, Eigen::VectorXd& w, long& evaluations) {
  double a = step.t0, b = step.t1;
  Eigen::VectorXd wa = w0, wb = w1;
  int stalled_a = 0, stalled_b = 0;   // consecutive moves of the other end
  while (b - a > events.time_tolerance) {
    double tc = b;
    for (Eigen::Index i = 0; i < w0.size(); ++i) {
      if ((wa[i] < 0.0) == (wb[i] < 0.0)) continue;
      double fa = wa[i], fb = wb[i];
      if (stalled_a >= 2) fa *= 0.5;   // Illinois: the end that does not move gets half its weight
      if (stalled_b >= 2) fb *= 0.5;
      tc = std::min(tc, a + (b - a) * fa / (fa - fb));
    }
    const double margin = 0.25 * events.time_tolerance;
    tc = std::clamp(tc, a + margin, b - margin);
    if (stalled_a >= 4 || stalled_b >= 4) tc = 0.5 * (a + b);   // safeguard: bisect
    step.stateAt(tc, y);
    events.evaluate(tc, y, w);
    ++evaluations;
    if (anySwitched(wa, w)) {
      b = tc;
      wb = w;
      ++stalled_a;
      stalled_b = 0;
    } else {
      a = tc;
      wa = w;
      ++stalled_b;
      stalled_a = 0;
    }
  }
  return {a, b};
}

}  // namespace

IntegrationStats integrateRK4(const OdeFunction& f, const Eigen::VectorXd& y0, const OutputGrid& grid,
                              double h, const std::vector<double>& breakpoints, const Observer& observer,
                              const StepObserver& step_observer) {
  IntegrationStats stats;
  const double needed = 4.0 * std::ceil((grid.t_end - grid.t0) / h);
  if (!(h > 0.0) || !(needed <= maxEvaluations(grid)))
    throw Error("integrator: RK4 at a step of " + roundTripText(h) + " s over " +
                        roundTripText(grid.t_end - grid.t0) + " s needs " + roundTripText(needed) +
                        " evaluations, more than the limit of " + roundTripText(maxEvaluations(grid)) +
                        " (a larger step, or dopri5)");
  Eigen::VectorXd y = y0, y_prev, k1, k2, k3, k4, tmp;
  double t = grid.t0;
  observer(t, y);
  stats.t_final = t;
  const int n_out = grid.count();
  LinearStep step;
  for (int k = 1; k < n_out; ++k) {
    const double t_out = grid.at(k);
    while (t < t_out - 1e-12) {
      const double stop = nextStop(t, t_out, breakpoints);
      const int n = std::max(1, static_cast<int>(std::ceil((stop - t) / h - 1e-9)));
      const double hh = (stop - t) / n;
      for (int i = 0; i < n; ++i) {
        // section 5.6: y+ = y + h/6 (K1 + 2 K2 + 2 K3 + K4)
        f(t, y, k1);
        tmp = y + 0.5 * hh * k1;
        f(t + 0.5 * hh, tmp, k2);
        tmp = y + 0.5 * hh * k2;
        f(t + 0.5 * hh, tmp, k3);
        tmp = y + hh * k3;
        // at a breakpoint, the last stage takes the left limit of the inputs
        const bool at_stop = i == n - 1;
        f(at_stop ? std::nextafter(stop, t) : t + hh, tmp, k4);
        y_prev = y;
        const double t_prev = t;
        y += (hh / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        t = (i == n - 1) ? stop : t + hh;
        stats.evaluations += 4;
        ++stats.steps;
        checkFinite(y, t);
        if (step_observer) {
          step.t0 = t_prev;
          step.t1 = t;
          step.y0 = &y_prev;
          step.y1 = &y;
          if (!step_observer(step)) {
            observer(t, y);
            stats.stopped_early = true;
            stats.t_final = t;
            return stats;
          }
        }
      }
    }
    observer(t_out, y);
    stats.t_final = t_out;
  }
  return stats;
}

IntegrationStats integrateDopri5(const OdeFunction& f, const Eigen::VectorXd& y0, const OutputGrid& grid,
                                 const AdaptiveOptions& opt, const std::vector<double>& breakpoints,
                                 const Observer& observer, const StepObserver& step_observer,
                                 const EventFunctions& events) {
  // Butcher tableau of Dormand & Prince (1980).
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                   a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                   a76 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  // dense output (Hairer's CONTD5)
  constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                   d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                   d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

  IntegrationStats stats;
  const Eigen::Index n = y0.size();
  Eigen::VectorXd y = y0, y_new(n), k1(n), k2(n), k3(n), k4(n), k5(n), k6(n), k7(n), tmp(n);
  Eigen::VectorXd r2(n), r3(n), r4(n), r5(n);
  const bool per_component_atol = opt.absolute_tolerances.size() > 0;
  if (per_component_atol && opt.absolute_tolerances.size() != n)
    throw Error("integrator: " + std::to_string(opt.absolute_tolerances.size()) +
                " absolute tolerances for a state of " + std::to_string(n) + " components");
  for (Eigen::Index i = 0; per_component_atol && i < n; ++i)
    if (!(std::isfinite(opt.absolute_tolerances[i]) && opt.absolute_tolerances[i] > 0.0))
      // a zero one would divide by zero where the component passes through 0
      throw Error("integrator: the absolute tolerance of state component " + std::to_string(i) + " is " +
                  roundTripText(opt.absolute_tolerances[i]) + "; expected a finite value > 0");
  if (opt.error_norm_log) {
    opt.error_norm_log->accepted.assign(static_cast<std::size_t>(n), 0);
    opt.error_norm_log->rejected.assign(static_cast<std::size_t>(n), 0);
  }
  double t = grid.t0;
  double h = opt.initial_step;
  double err_prev = 1e-4;
  observer(t, y);
  stats.t_final = t;
  DopriStep dense;
  dense.r1 = &y;   // y changes only after the step's last use of its dense output
  dense.r2 = &r2;
  dense.r3 = &r3;
  dense.r4 = &r4;
  dense.r5 = &r5;
  dense.y_end = &y_new;
  // the right limit at the start, which may be a kink of the inputs (a rail joint's cusp at t = 0)
  f(t + breakpointSide(t), y, k1);
  ++stats.evaluations;
  // event location: the witnesses at the last accepted state and at the trial step's end
  const bool locate = events.count > 0;
  Eigen::VectorXd w_old, w_new, w_tmp, y_tmp;
  if (locate) {
    events.evaluate(t, y, w_old);
    ++stats.witness_evaluations;
  }
  int k_out = 1;
  const int n_out = grid.count();
  // the output times as OutputGrid::at gives them, without recounting the grid per call
  auto outputTime = [&](int k) { return k == n_out - 1 ? grid.t_end : grid.t0 + k * grid.dt; };
  double h_resume = 0.0;   // the step a cut-back trial step had, resumed after the switch
  double carry_to = 0.0;   // > t: the trial is a cut-back step, to be carried across the switch to here
  // report the output times in (t, to] from an interpolant
  auto reportOutputs = [&](double to_end, const DopriStep& step) {
    while (k_out < n_out && outputTime(k_out) <= to_end + 1e-12) {
      const double to = outputTime(k_out);
      if (std::fabs(to - to_end) <= 1e-12) {
        tmp = *step.y_end;
      } else {
        step.polynomialAt(to, tmp);
      }
      checkFinite(tmp, to);
      observer(to, tmp);
      stats.t_final = to;
      ++k_out;
    }
  };
  const double t_end = grid.t_end;
  const double max_evaluations = maxEvaluations(grid);
  while (k_out < n_out) {
    // never step across a breakpoint: land on it exactly
    double stop = t_end;
    for (double b : breakpoints)
      if (b > t + 1e-12 && b < stop) stop = b;
    if (opt.max_step > 0.0) h = std::min(h, opt.max_step);
    bool lands = false;
    if (t + h >= stop - 1e-12 * std::max(1.0, std::fabs(stop))) {
      // with event location, the step after a breakpoint resumes the controller's step
      if (locate && stop < t_end) h_resume = std::max(h_resume, h);
      h = stop - t;
      lands = true;
    }
    if (h < 1e-14 * std::max(1.0, std::fabs(t)))
      throw ProgressError("integrator: step size underflow (" + roundTripText(h) + " s) at t = " +
                          roundTripText(t) + " s: the run is too stiff or diverged");
    if (static_cast<double>(stats.evaluations) > max_evaluations)
      throw ProgressError("integrator: no progress: " + std::to_string(stats.evaluations) +
                          " evaluations reached at t = " + roundTripText(t) + " s of " + roundTripText(t_end) +
                          " s (mean step " + roundTripText((t - grid.t0) / static_cast<double>(std::max<long>(1, stats.steps))) +
                          " s; limit " + roundTripText(max_evaluations) + "): the run is too stiff");
    // the stage sums, the step folded into the coefficients (one vectorized loop each, no temporaries)
    tmp = y + (h * a21) * k1;
    f(t + c2 * h, tmp, k2);
    tmp = y + (h * a31) * k1 + (h * a32) * k2;
    f(t + c3 * h, tmp, k3);
    tmp = y + (h * a41) * k1 + (h * a42) * k2 + (h * a43) * k3;
    f(t + c4 * h, tmp, k4);
    tmp = y + (h * a51) * k1 + (h * a52) * k2 + (h * a53) * k3 + (h * a54) * k4;
    f(t + c5 * h, tmp, k5);
    // stages 6 and 7 sit at the end of the step: at a breakpoint they take the left
    // limit of the inputs, so no stage sees the other side of a discontinuity
    const double t_new = lands ? stop : t + h;
    const double t_end_stage = lands && stop < t_end ? t_new - std::min(breakpointSide(t_new), 0.5 * h) : t_new;
    tmp = y + (h * a61) * k1 + (h * a62) * k2 + (h * a63) * k3 + (h * a64) * k4 + (h * a65) * k5;
    f(t_end_stage, tmp, k6);
    y_new = y + (h * a71) * k1 + (h * a73) * k3 + (h * a74) * k4 + (h * a75) * k5 + (h * a76) * k6;
    f(t_end_stage, y_new, k7);
    stats.evaluations += 6;
    // the error estimate h (e1 k1 + ... + e7 k7) over its scale atol + rtol max(|y|, |y_new|)
    const double rtol = opt.relative_tolerance;
    tmp = (h * e1) * k1 + (h * e3) * k3 + (h * e4) * k4 + (h * e5) * k5 + (h * e6) * k6 + (h * e7) * k7;
    if (per_component_atol)
      tmp.array() /= opt.absolute_tolerances.array() + rtol * y.cwiseAbs().cwiseMax(y_new.cwiseAbs()).array();
    else
      tmp.array() /= opt.absolute_tolerance + rtol * y.cwiseAbs().cwiseMax(y_new.cwiseAbs()).array();
    const double sum = tmp.squaredNorm();
    const double err_norm = std::sqrt(sum / static_cast<double>(n));
    if (!std::isfinite(err_norm)) {
      // a trial stage left the region where the model is finite: retry smaller
      h *= 0.1;
      ++stats.rejected_steps;
      continue;
    }
    if (opt.error_norm_log) {
      Eigen::Index limiting = 0;
      tmp.cwiseAbs().maxCoeff(&limiting);
      ++(err_norm <= 1.0 ? opt.error_norm_log->accepted : opt.error_norm_log->rejected)[static_cast<std::size_t>(limiting)];
    }
    // dense output coefficients of the trial step (Hairer's CONTD5 with r1 = y), only where they
    // are used: an accepted step's samples, or a switch located inside the trial
    bool have_dense = false;
    auto denseCoefficients = [&] {
      if (have_dense) return;
      r2 = y_new - y;
      r3 = h * k1 - r2;
      r4 = r2 - h * k7 - r3;
      r5 = (h * d1) * k1 + (h * d3) * k3 + (h * d4) * k4 + (h * d5) * k5 + (h * d6) * k6 + (h * d7) * k7;
      have_dense = true;
    };
    dense.t0 = t;
    dense.t1 = t_new;
    dense.h = h;
    bool event_at_end = false;
    const double carry_target = carry_to;
    const bool cut_back = carry_target > t_new;
    carry_to = 0.0;
    double t_acc = t_new;   // where the step ends if accepted (past t_new when carried across a switch)
    if (locate) {
      events.evaluate(t_end_stage, y_new, w_new);   // where k7 was evaluated (engines may reuse it)
      ++stats.witness_evaluations;
      if (anySwitched(w_old, w_new) && !(cut_back && err_norm > 1.0)) {
        // (a cut-back step that fails the error control is rejected as any step: no second cut)
        denseCoefficients();
        const SwitchBracket s = locateSwitch(events, dense, w_old, w_new, y_tmp, w_tmp, stats.witness_evaluations);
        const double tol = events.time_tolerance;
        if (s.b >= t_new - tol) {
          event_at_end = true;   // the step ends on the far side, within tol of the switch
        } else if (s.a - t <= tol) {
          // the switch within tol after the step's start: step over it on the trial's interpolant
          // (accurate so near its start), so that the trial, taken again from there, has every
          // stage on the far side; then, as on a breakpoint, the derivative anew
          dense.t1 = s.b;
          dense.polynomialAt(s.b, y_tmp);
          dense.y_end = &y_tmp;
          reportOutputs(s.b, dense);
          dense.y_end = &y_new;
          t = s.b;
          y = y_tmp;
          checkFinite(y, t);
          f(t, y, k1);
          ++stats.evaluations;
          events.evaluate(t, y, w_old);
          ++stats.witness_evaluations;
          ++stats.events;
          ++stats.event_restarts;
          continue;
        } else {
          // take the step again to end just before the switch, every stage on the near side;
          // once accepted it is carried across to just past it (below)
          h_resume = std::max(h_resume, err_norm <= 1.0 ? h : h * std::max(0.2, 0.9 * std::pow(err_norm, -0.2)));
          h = s.a - t;
          carry_to = s.b;
          ++stats.event_restarts;
          continue;
        }
      }
      if (cut_back && err_norm <= 1.0 && !event_at_end) {
        // the cut-back step, accepted, ends just before the switch: carry it across on its own
        // polynomial to the bracket's far end (the two lie within tol); the derivative there
        // is evaluated anew on the far side (below)
        t_acc = carry_target;
        denseCoefficients();
        dense.t1 = t_acc;
        dense.polynomialAt(t_acc, y_tmp);
        y_new.swap(y_tmp);
      }
    }
    if (err_norm <= 1.0) {
      denseCoefficients();
      // report every output time inside (t, t_acc]
      bool go_on = true;
      if (step_observer) go_on = step_observer(dense);
      reportOutputs(t_acc, dense);
      const bool carried = t_acc > t_new;
      t = t_acc;
      y.swap(y_new);   // y_new is written anew by the next trial
      checkFinite(y, t);
      if (locate) {
        if (carried) {
          f(t, y, k7);   // k1 of the next step, on the far side of the switch
          ++stats.evaluations;
          events.evaluate(t, y, w_new);
          ++stats.witness_evaluations;
          event_at_end = anySwitched(w_old, w_new);
        }
        w_old.swap(w_new);
        if (event_at_end) ++stats.events;
      }
      if (!go_on) {
        if (stats.t_final < t) {
          observer(t, y);
          stats.t_final = t;
        }
        stats.stopped_early = true;
        ++stats.steps;
        return stats;
      }
      k1.swap(k7);   // first same as last (k7 is written anew by the next trial)
      ++stats.steps;
      // PI step control (Hairer II.4, beta = 0.04)
      const double e = std::max(err_norm, 1e-10);
      double fac = 0.9 * std::pow(e, -0.7 / 5.0) * std::pow(err_prev, 0.04);
      fac = std::clamp(fac, 0.2, 5.0);
      err_prev = std::max(err_norm, 1e-4);
      if (lands && stop < t_end) {
        // restart after a breakpoint: the derivative may jump there (its right limit)
        f(t + breakpointSide(t), y, k1);
        ++stats.evaluations;
      }
      h *= fac;
      if (h_resume > 0.0) {   // past a located switch: back to the step the controller had chosen
        h = std::max(h, h_resume);
        h_resume = 0.0;
      }
    } else {
      ++stats.rejected_steps;
      h *= std::max(0.2, 0.9 * std::pow(err_norm, -0.2));
    }
  }
  return stats;
}

}  // namespace railcar::solver
