// Event location of dopri5 (solver/Integrators.h EventFunctions): a ball that falls freely
// (x'' = -g above x = 0) onto a linear spring (x'' = -k x below), a clearance that closes and
// opens. Hand solution: from rest at x0 = 1 (g = 1) it reaches the spring at t = sqrt(2) with
// speed sqrt(2), leaves it after half a period pi / sqrt(k) with the same speed upward, flies for
// 2 sqrt(2) and lands again.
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

BallRun run(double rtol, bool locate) {
  BallRun r;
  EventFunctions events;
  if (locate) {
    events.count = 1;
    events.evaluate = [](double, const Eigen::VectorXd& y, Eigen::VectorXd& w) {
      w.resize(1);
      w[0] = -y[0];   // < 0 while in flight: the sign convention of a clearance (closed while < 0) mirrored
    };
  }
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
  // measured: 2.5e-3 against 1.0e-2 (and 36 rejected steps against 88)
  EXPECT_LT(e_located, 0.5 * e_straddled);
  EXPECT_LT(located.stats.rejected_steps, straddled.stats.rejected_steps / 2);
  EXPECT_EQ(straddled.stats.events, 0);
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
