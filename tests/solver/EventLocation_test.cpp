// Event location of dopri5 (solver/Integrators.h EventFunctions): a ball that falls freely
// (x'' = -g above x = 0) onto a linear spring (x'' = -k x below), a clearance that closes and
// opens. Hand solution: from rest at x0 = 1 (g = 1) it reaches the spring at t = sqrt(2) with
// speed sqrt(2), leaves it after half a period pi / sqrt(k) with the same speed upward, flies for
// 2 sqrt(2) and lands again.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "solver/Integrators.h"

namespace railcar::solver {
namespace {

constexpr double kG = 1.0, kK = 400.0;   // contact period 2 pi / 20 s

void ball(double, const Eigen::VectorXd& y, Eigen::VectorXd& yd) {
  yd.resize(2);
  yd << y[1], y[0] > 0.0 ? -kG : -kK * y[0];
}

/// The switch times in [0, t_end]: in, out, in, out, ...
std::vector<double> switchTimes(double t_end) {
  std::vector<double> t;
  const double fall = std::sqrt(2.0), contact = M_PI / std::sqrt(kK);
  double s = fall;
  for (bool in = true; s < t_end; in = !in) {
    t.push_back(s);
    s += in ? contact : 2.0 * fall;
  }
  return t;
}

struct BallRun {
  IntegrationStats stats;
  std::vector<double> step_ends;
  Eigen::VectorXd last;
};

/// One witness w = x0 - y[0], negative once the position has passed x0 (a clearance's sign
/// convention: closed while < 0); none unless `locate`.
EventFunctions positionWitness(bool locate, double x0) {
  EventFunctions events;
  if (!locate) return events;
  events.count = 1;
  events.evaluate = [x0](double, const Eigen::VectorXd& y, Eigen::VectorXd& w) {
    w.resize(1);
    w[0] = x0 - y[0];
  };
  return events;
}

BallRun run(double rtol, bool locate) {
  BallRun r;
  const EventFunctions events = positionWitness(locate, 0.0);   // < 0 while in flight
  AdaptiveOptions o;
  o.relative_tolerance = rtol;
  o.absolute_tolerance = rtol;
  r.stats = integrateDopri5(
      ball, (Eigen::VectorXd(2) << 1.0, 0.0).finished(), OutputGrid{0.0, 10.0, 10.0}, o, {},
      [&](double, const Eigen::VectorXd& y) { r.last = y; },
      [&](const DenseStep& s) {
        r.step_ends.push_back(s.t1);
        return true;
      },
      events);
  return r;
}

TEST(EventLocation, EndsAStepJustPastEverySwitch) {
  const BallRun r = run(1e-10, true);
  const auto expected = switchTimes(10.0);
  ASSERT_EQ(expected.size(), 6u);
  EXPECT_EQ(r.stats.events, static_cast<long>(expected.size()));
  for (double ts : expected) {
    // the first switch to the location's 1e-7 s and the interpolant's error; the later ones also
    // carry the run's global error in time (measured: under 1e-6 s at rtol 1e-10)
    const double within = ts == expected.front() ? 2e-7 : 2e-6;
    bool found = false;
    for (double te : r.step_ends) found = found || std::fabs(te - ts) <= within;
    EXPECT_TRUE(found) << "no step ends at the switch at t = " << ts;
  }
}

TEST(EventLocation, IsMoreAccurateThanSteppingOverTheSwitches) {
  // the exact state at t = 10 s: the phase within the cycle after the last switch
  const auto sw = switchTimes(10.0);
  const double tau = 10.0 - sw.back();   // in flight since the last exit (6 switches: in, out x3)
  const double x_exact = std::sqrt(2.0) * tau - 0.5 * kG * tau * tau;
  const BallRun located = run(1e-6, true), straddled = run(1e-6, false);
  const double e_located = std::fabs(located.last[0] - x_exact), e_straddled = std::fabs(straddled.last[0] - x_exact);
  // measured: 2.8e-5 against 1.0e-2 (and 21 rejected steps against 88). The force jumps at
  // contact (-g in flight, -k x = 0 on the spring): a step that ended past the switch had its last
  // stages on the far side (the error of the first event location, 2.5e-3); now the step ends
  // before it, every stage on the near side, and is carried across on its polynomial
  EXPECT_LT(e_located, 0.01 * e_straddled);
  EXPECT_LT(located.stats.rejected_steps, straddled.stats.rejected_steps / 2);
  EXPECT_EQ(straddled.stats.events, 0);
}

/// y' = omega cos(omega t) sgn(sin(omega t)), y(0) = 0: y(t) = |sin(omega t)|, a rail joint's
/// rectified sine. Its rate jumps at every cusp t_k = k pi / omega (breakpoints, computed as a
/// rail joint's are), where sin(omega t_k) is +-1e-16 and its sign, at exactly t_k, a coin toss;
/// at t = 0 the sign function is 0. Each step next to a cusp must take its stages from its own
/// side (a step taken at the cusp's other side errs by h / 10 times the jump, 2 omega).
TEST(EventLocation, BreakpointsTakeEachSideOfAKink) {
  const double omega = 2.0 * M_PI * 0.6583;   // the rocking case's rail joints at 17.5 mph
  std::vector<double> cusps;
  for (int k = 1; k * M_PI / omega < 10.0; ++k) cusps.push_back(k * M_PI / omega);
  auto f = [omega](double t, const Eigen::VectorXd&, Eigen::VectorXd& yd) {
    const double s = std::sin(omega * t);
    yd.resize(1);
    yd[0] = omega * std::cos(omega * t) * static_cast<double>((s > 0.0) - (s < 0.0));
  };
  AdaptiveOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = 1e-10;
  double worst = 0.0;
  const auto stats = integrateDopri5(f, Eigen::VectorXd::Zero(1), OutputGrid{0.0, 10.0, 0.01}, o, cusps,
                                     [&](double t, const Eigen::VectorXd& y) {
                                       worst = std::max(worst, std::fabs(y[0] - std::fabs(std::sin(omega * t))));
                                     });
  // measured: 7.7e-8 and 11 rejected steps of 246 (with the stages at exactly the cusps the error
  // control caught the wrong sides, at the cost of 285 rejected steps of 734)
  EXPECT_LT(worst, 2e-7);
  EXPECT_LT(stats.rejected_steps, 30);
}

/// A continuous clearance (the model's kind: F = k2 (x - c) once x > c, zero before): x'' = -k1 x
/// - k2 (x - c)+ from x = 0 at speed v0. It closes at t1 = asin(c / A) / w1 (A = v0 / w1, w1 =
/// sqrt(k1)); E = v^2/2 + k1 x^2/2 + k2 (x - c)+^2/2 is conserved.
TEST(EventLocation, AContinuousClearanceIsLocatedAndConservesEnergy) {
  constexpr double k1 = 100.0, k2 = 1e4, c = 0.5, v0 = 10.0;
  auto f = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& yd) {
    yd.resize(2);
    yd << y[1], -k1 * y[0] - (y[0] > c ? k2 * (y[0] - c) : 0.0);
  };
  auto energy = [](const Eigen::VectorXd& y) {
    const double open = std::max(y[0] - c, 0.0);
    return 0.5 * y[1] * y[1] + 0.5 * k1 * y[0] * y[0] + 0.5 * k2 * open * open;
  };
  const double w1 = std::sqrt(k1), t1 = std::asin(c * w1 / v0) / w1;
  const double e0 = 0.5 * v0 * v0;
  struct Run {
    IntegrationStats stats;
    double drift = 0.0;
    std::vector<double> step_ends;
  };
  auto run = [&](bool locate) {
    Run r;
    const EventFunctions events = positionWitness(locate, c);
    AdaptiveOptions o;
    o.relative_tolerance = 1e-7;
    o.absolute_tolerance = 1e-9;
    r.stats = integrateDopri5(
        f, (Eigen::VectorXd(2) << 0.0, v0).finished(), OutputGrid{0.0, 5.0, 0.01}, o, {},
        [&](double, const Eigen::VectorXd& y) { r.drift = std::max(r.drift, std::fabs(energy(y) - e0)); },
        [&](const DenseStep& s) {
          r.step_ends.push_back(s.t1);
          return true;
        },
        events);
    return r;
  };
  const Run located = run(true), stepped = run(false);
  // the first closing, where no error has accumulated yet: a step ends within the location's
  // tolerance past it
  bool found = false;
  for (double te : located.step_ends) found = found || (te >= t1 - 1e-9 && te <= t1 + 2e-7);
  EXPECT_TRUE(found) << "no step ends at the closing at t = " << t1;
  // it closes and opens twice per period of the stiff oscillation: every switch located once,
  // with about one cut-back step each (the error control then needs almost no rejections)
  EXPECT_GT(located.stats.events, 10);
  EXPECT_LE(located.stats.event_restarts, 2 * located.stats.events);
  EXPECT_LT(located.stats.rejected_steps, stepped.stats.rejected_steps / 2);
  // measured: energy drift 8.8e-5 against 1.6e-3 stepping over (of 50), 23 events, 43 cut-back
  // steps, 30 rejected steps against 213
  EXPECT_LT(located.drift, 0.2 * stepped.drift);
}

TEST(EventLocation, NoWitnessesIsThePlainIntegrator) {
  const BallRun a = run(1e-6, false);
  AdaptiveOptions o;
  o.relative_tolerance = o.absolute_tolerance = 1e-6;
  Eigen::VectorXd last;
  const auto stats = integrateDopri5(ball, (Eigen::VectorXd(2) << 1.0, 0.0).finished(), OutputGrid{0.0, 10.0, 10.0},
                                     o, {}, [&](double, const Eigen::VectorXd& y) { last = y; });
  EXPECT_EQ(a.stats.steps, stats.steps);
  EXPECT_EQ(a.last, last);   // bit-identical
}

}  // namespace
}  // namespace railcar::solver
