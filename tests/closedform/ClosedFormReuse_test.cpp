// channels() and witnesses() at the time and state of the last derivative() (a step's end, the
// integrator's first-same-as-last stage) reuse that evaluation (issue 16): the same values as a
// model that evaluates afresh, bit for bit, one evaluation fewer; and a force group switched off
// after the derivative is not answered from the stale evaluation.
#include <vector>

#include <gtest/gtest.h>

#include "closedform/ClosedFormModel.h"
#include "engines/EngineRegistry.h"
#include "sim/Simulation.h"
#include "support/ShippedModels.h"

namespace railcar::closedform {
namespace {

struct Point {
  double t;
  Eigen::VectorXd y;
};

TEST(ClosedFormReuse, ChannelsAndWitnessesAtTheLastDerivativeAreTheFreshOnesBitForBit) {
  auto c = test_support::loadShipped("rocking");
  c.scenario.duration_s = 1.0;
  ClosedFormModel run(c.vehicle, c.scenario, {c.vehicle.damping.model});
  const Point end{1.0, simulate(run, c.scenario, defaultIntegratorOptions("closedform")).final_state};
  Point mid = end;
  mid.t -= 5e-4;
  mid.y.head(kN) -= 5e-4 * mid.y.segment(kN, kN);

  ClosedFormModel m(c.vehicle, c.scenario, {c.vehicle.damping.model});
  ClosedFormModel fresh(c.vehicle, c.scenario, {c.vehicle.damping.model});   // no derivative() before
  Eigen::VectorXd ydot, w, w_fresh;
  std::vector<double> at_mid, at_end, expected_mid, expected_end;
  m.derivative(end.t, end.y, ydot);   // an accepted step's last stage, then the samples
  const long e0 = m.evaluationCount();
  m.witnesses(end.t, end.y, w);
  m.channels(mid.t, mid.y, at_mid);
  m.channels(end.t, end.y, at_end);
  EXPECT_EQ(m.evaluationCount(), e0 + 1) << "only the midpoint's channels evaluate";
  fresh.witnesses(end.t, end.y, w_fresh);
  fresh.channels(mid.t, mid.y, expected_mid);
  fresh.channels(end.t, end.y, expected_end);
  EXPECT_EQ(w, w_fresh);
  EXPECT_EQ(at_mid, expected_mid);
  EXPECT_EQ(at_end, expected_end);

  // a group switched off after the derivative: the channels see it (no stale reuse)
  m.derivative(end.t, end.y, ydot);
  m.setForceGroupEnabled("center_plates", false);
  fresh.setForceGroupEnabled("center_plates", false);
  m.channels(end.t, end.y, at_end);
  fresh.channels(end.t, end.y, expected_end);
  EXPECT_EQ(at_end, expected_end);
  // and a state that differs in one velocity only is evaluated anew
  Point other = end;
  other.y[kN + 2] += 1e-3;
  m.derivative(end.t, end.y, ydot);
  m.channels(other.t, other.y, at_end);
  fresh.channels(other.t, other.y, expected_end);
  EXPECT_EQ(at_end, expected_end);
}

}  // namespace
}  // namespace railcar::closedform
