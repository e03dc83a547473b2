// Integrators on problems with known solutions: convergence order of RK4 and
// error control of Dormand-Prince, dense output, breakpoints, divergence.
#include "solver/Integrators.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/Error.h"

namespace railcar::solver {
namespace {

// harmonic oscillator x'' = -w^2 x, x(0) = 1, x'(0) = 0: x = cos(w t)
const double w = 2.0 * M_PI * 1.3;
void oscillator(double, const Eigen::VectorXd& y, Eigen::VectorXd& yd) {
  yd.resize(2);
  yd << y[1], -w * w * y[0];
}
Eigen::VectorXd start() { return (Eigen::VectorXd(2) << 1.0, 0.0).finished(); }

double rk4Error(double h) {
  Eigen::VectorXd last;
  integrateRK4(oscillator, start(), OutputGrid{0.0, 2.0, 2.0}, h, {},
               [&](double, const Eigen::VectorXd& y) { last = y; });
  return std::fabs(last[0] - std::cos(w * 2.0));
}

TEST(RK4, FourthOrderConvergence) {
  const double e1 = rk4Error(4e-3), e2 = rk4Error(2e-3), e3 = rk4Error(1e-3);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.1);
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.1);
}

TEST(RK4, LandsOnOutputTimesAndBreakpoints) {
  std::vector<double> times;
  std::vector<double> seen;
  integrateRK4(
      [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& yd) {
        seen.push_back(t);
        oscillator(t, y, yd);
      },
      start(), OutputGrid{0.0, 0.1, 0.03}, 0.007, {0.05},
      [&](double t, const Eigen::VectorXd&) { times.push_back(t); });
  ASSERT_EQ(times.size(), 5u);   // 0, 0.03, 0.06, 0.09, 0.1
  EXPECT_DOUBLE_EQ(times.back(), 0.1);
  // a stage evaluated just below the breakpoint, none straddling it with an interior stage
  bool hit = false;
  for (double t : seen) hit |= std::fabs(t - 0.05) < 1e-12;
  EXPECT_TRUE(hit);
}

TEST(Dopri5, ErrorFollowsTolerance) {
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    AdaptiveOptions o;
    o.relative_tolerance = tol;
    o.absolute_tolerance = tol;
    double worst = 0.0;
    integrateDopri5(oscillator, start(), OutputGrid{0.0, 5.0, 0.01}, o, {},
                    [&](double t, const Eigen::VectorXd& y) {
                      worst = std::max(worst, std::fabs(y[0] - std::cos(w * t)));
                    });
    // global error of a few hundred steps, dense output included
    EXPECT_LT(worst, 200 * tol) << "tol " << tol;
    EXPECT_GT(worst, 1e-3 * tol) << "tol " << tol;
  }
}

TEST(Dopri5, DoesNotStepAcrossBreakpoint) {
  // y' = 1 for t < 1, y' = -1 after: exact solution has a kink at t = 1
  auto f = [](double t, const Eigen::VectorXd&, Eigen::VectorXd& yd) {
    yd.resize(1);
    yd[0] = t < 1.0 ? 1.0 : -1.0;
  };
  AdaptiveOptions o;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  IntegrationStats s;
  double at2 = 0.0;
  s = integrateDopri5(f, Eigen::VectorXd::Zero(1), OutputGrid{0.0, 2.0, 0.5}, o, {1.0},
                      [&](double t, const Eigen::VectorXd& y) { if (t == 2.0) at2 = y[0]; });
  EXPECT_NEAR(at2, 0.0, 1e-12);
  EXPECT_EQ(s.rejected_steps, 0);
}

// A fast oscillator (x, v) beside a slow decay z: the oscillator's error limits every step.
void fastAndSlow(double, const Eigen::VectorXd& y, Eigen::VectorXd& yd) {
  const double wf = 2.0 * M_PI * 5.0;
  yd.resize(3);
  yd << y[1], -wf * wf * y[0], -0.1 * y[2];
}
Eigen::VectorXd fastAndSlowStart() { return (Eigen::VectorXd(3) << 1.0, 0.0, 1.0).finished(); }

TEST(Dopri5, ErrorNormLogNamesTheLimitingComponent) {
  AdaptiveOptions o;
  o.relative_tolerance = 1e-8;
  o.absolute_tolerance = 1e-10;
  ErrorNormLog log;
  o.error_norm_log = &log;
  const auto s = integrateDopri5(fastAndSlow, fastAndSlowStart(), OutputGrid{0.0, 2.0, 0.1}, o, {},
                                 [](double, const Eigen::VectorXd&) {});
  ASSERT_EQ(log.accepted.size(), 3u);
  EXPECT_EQ(log.accepted[0] + log.accepted[1] + log.accepted[2], s.steps);
  EXPECT_EQ(log.rejected[0] + log.rejected[1] + log.rejected[2], s.rejected_steps);
  EXPECT_EQ(log.accepted[2], 0);   // the slow decay never limits a step
  EXPECT_GT(log.accepted[0] + log.accepted[1], 100);
}

TEST(Dopri5, PerComponentAbsoluteTolerances) {
  AdaptiveOptions scalar;
  scalar.relative_tolerance = 1e-8;
  scalar.absolute_tolerance = 1e-10;
  AdaptiveOptions same = scalar;
  same.absolute_tolerances = Eigen::VectorXd::Constant(3, 1e-10);
  std::vector<double> a, b;
  const auto sa = integrateDopri5(fastAndSlow, fastAndSlowStart(), OutputGrid{0.0, 2.0, 0.1}, scalar, {},
                                  [&](double, const Eigen::VectorXd& y) { a.push_back(y[0]); });
  const auto sb = integrateDopri5(fastAndSlow, fastAndSlowStart(), OutputGrid{0.0, 2.0, 0.1}, same, {},
                                  [&](double, const Eigen::VectorXd& y) { b.push_back(y[0]); });
  EXPECT_EQ(a, b);   // the same tolerances given per component: the same run
  EXPECT_EQ(sa.steps, sb.steps);
  // the oscillator's velocity, whose scale is w = 31 times its position's, given a tolerance 31
  // times looser (the same error in time): fewer steps
  AdaptiveOptions scaled = same;
  scaled.absolute_tolerances[1] = 31.4 * 1e-10;
  scaled.relative_tolerance = 0.0;
  AdaptiveOptions absolute = same;
  absolute.relative_tolerance = 0.0;
  const auto sc = integrateDopri5(fastAndSlow, fastAndSlowStart(), OutputGrid{0.0, 2.0, 0.1}, scaled, {},
                                  [](double, const Eigen::VectorXd&) {});
  const auto sd = integrateDopri5(fastAndSlow, fastAndSlowStart(), OutputGrid{0.0, 2.0, 0.1}, absolute, {},
                                  [](double, const Eigen::VectorXd&) {});
  EXPECT_LT(sc.steps, sd.steps);
  AdaptiveOptions wrong = scalar;
  wrong.absolute_tolerances = Eigen::VectorXd::Constant(2, 1e-10);
  EXPECT_THROW(integrateDopri5(fastAndSlow, fastAndSlowStart(), OutputGrid{0.0, 2.0, 0.1}, wrong, {},
                               [](double, const Eigen::VectorXd&) {}),
               railcar::Error);
  AdaptiveOptions zero = same;
  zero.absolute_tolerances[2] = 0.0;
  try {
    integrateDopri5(fastAndSlow, fastAndSlowStart(), OutputGrid{0.0, 2.0, 0.1}, zero, {},
                    [](double, const Eigen::VectorXd&) {});
    ADD_FAILURE() << "a zero absolute tolerance was accepted";
  } catch (const railcar::Error& e) {
    EXPECT_STREQ(e.what(), "integrator: the absolute tolerance of state component 2 is 0; expected a finite value > 0");
  }
}

TEST(Dopri5, DivergingRunThrowsInsteadOfReturningNaN) {
  auto f = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& yd) {
    yd.resize(1);
    yd[0] = y[0] * y[0];   // blows up at t = 1 for y(0) = 1
  };
  AdaptiveOptions o;
  EXPECT_THROW(integrateDopri5(f, Eigen::VectorXd::Ones(1), OutputGrid{0.0, 2.0, 0.1}, o, {},
                               [](double, const Eigen::VectorXd&) {}),
               railcar::Error);
}

TEST(OutputGrid, CountsIncludeBothEnds) {
  EXPECT_EQ((OutputGrid{0.0, 1.0, 0.25}).count(), 5);
  EXPECT_EQ((OutputGrid{0.0, 1.0, 0.3}).count(), 5);   // 0, .3, .6, .9, 1.0
  EXPECT_DOUBLE_EQ((OutputGrid{0.0, 1.0, 0.3}).at(4), 1.0);
}

}  // namespace
}  // namespace railcar::solver
