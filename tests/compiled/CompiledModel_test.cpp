// The exact compiled engine (src/compiled/, docs/compiled.md) against the Simbody model it is
// generated from: accelerations at random states far from and near the equilibrium (every force
// group, the inertia and velocity terms), the acceleration audit at amplitudes 1e-6..1e-1, the
// static equilibrium, a short time history, energy conservation of its generated kinematics, and
// the cases it declines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/Audit.h"
#include "compiled/CompiledModel.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "model/SwitchingElements.h"
#include "sim/ForceGroups.h"
#include "support/ShippedModels.h"

namespace railcar::compiled {
namespace {

using test_support::loadShipped;

/// Per degree of freedom, max |a - b| / max |a| over random states (q0 + A U, A U) with U uniform in
/// [-1, 1]: the audit's measure, on the plain accelerations (no subtraction).
double maxRelativeDifference(Engine& a, Engine& b, const Eigen::VectorXd& q0, double amplitude, int states) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(kN), diff = Eigen::VectorXd::Zero(kN);
  for (int k = 0; k < states; ++k) {
    Eigen::VectorXd dq(kN), qd(kN);
    for (int i = 0; i < kN; ++i) dq[i] = amplitude * U(rng);
    for (int i = 0; i < kN; ++i) qd[i] = amplitude * U(rng);
    const Eigen::VectorXd aa = a.accelerationsAt(q0 + dq, qd, {}), ab = b.accelerationsAt(q0 + dq, qd, {});
    scale = scale.cwiseMax(aa.cwiseAbs());
    diff = diff.cwiseMax((ab - aa).cwiseAbs());
  }
  // a coordinate whose accelerations are round-off zeros in both (1e-12 of the largest) is skipped
  const double floor = 1e-12 * scale.maxCoeff();
  double worst = 0.0;
  for (int i = 0; i < kN; ++i)
    if (scale[i] > floor) worst = std::max(worst, diff[i] / scale[i]);
  return worst;
}

TEST(CompiledEngine, AccelerationsAgreeWithSimbodyAtLargeRandomStates) {
  // 0.1 in and rad (5.7 deg) on every coordinate, 0.1 in/s and rad/s on every rate: clearances
  // closed, the kinematics far from linear; each force group alone, then none (the inertia and
  // velocity terms alone), then all
  const auto c = loadShipped("rocking");
  auto sb = makeEngine("simbody", c.vehicle, c.scenario);
  auto cc = makeEngine("compiled", c.vehicle, c.scenario);
  const Eigen::VectorXd q0 = cc->staticEquilibrium({});
  std::vector<std::string> cases = forceGroups();
  cases.push_back("none");
  cases.push_back("all");
  for (const std::string& only : cases) {
    for (const std::string& g : forceGroups()) {
      const bool on = only == "all" || g == only;
      sb->setForceGroupEnabled(g, on);
      cc->setForceGroupEnabled(g, on);
    }
    EXPECT_LT(maxRelativeDifference(*sb, *cc, q0, 0.1, 4), 1e-9) << only;
  }
}

TEST(CompiledEngine, CoulombWedgesAgreeWithSimbody) {
  // the regularized Coulomb law F0 tanh(gdot / v_eps) on the same deflection rates
  auto c = loadShipped("rocking");
  c.vehicle.damping.model = DampingModel::Coulomb;
  auto sb = makeEngine("simbody", c.vehicle, c.scenario);
  auto cc = makeEngine("compiled", c.vehicle, c.scenario);
  const Eigen::VectorXd q0 = cc->staticEquilibrium({});
  for (double A : {1e-3, 0.1}) EXPECT_LT(maxRelativeDifference(*sb, *cc, q0, A, 4), 1e-9) << A;
}

TEST(CompiledEngine, AuditAgainstSimbodyAtEveryAmplitude) {
  // railcar audit --engines simbody,compiled: the perturbation responses a(q0 + dq) - a(q0).
  // Above 1e-4 they agree to 1e-9 relative. Below, the difference is an absolute floor of about
  // 1e-10 in/s^2 on the vertical coordinates, the round-off of the separations of points 100 in
  // above the rail times plate stiffnesses of 2.7e6 lb/in (Simbody's own evaluation noise there is
  // 3.5e-11 in/s^2, docs/compiled.md): so the relative difference grows as 1/A, bounded here by
  // 5e-14 / A.
  auto c = loadShipped("rocking");
  c.scenario.freight.lateral_in = c.scenario.freight.longitudinal_in = 0.0;
  auto sb = makeEngine("simbody", c.vehicle, c.scenario);
  auto cc = makeEngine("compiled", c.vehicle, c.scenario);
  for (double A : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1}) {
    for (bool first_order : {false, true}) {
      analysis::AuditOptions o;
      o.amplitude = A;
      o.first_order = first_order;
      const analysis::AuditResult r = analysis::runAudit(*sb, *cc, o);
      EXPECT_LT(r.max_rel_diff, std::max(1e-9, 5e-14 / A)) << "amplitude " << A << (first_order ? " first order" : "");
      if (A >= 1e-4) EXPECT_LT(r.max_rel_diff, 1e-9) << A;
    }
  }
}

TEST(CompiledEngine, StaticEquilibriumAgreesWithSimbody) {
  const auto c = loadShipped("rocking");
  auto sb = makeEngine("simbody", c.vehicle, c.scenario);
  auto cc = makeEngine("compiled", c.vehicle, c.scenario);
  for (const RailInputs& in : {RailInputs{}, cc->railInputs(0.0)}) {   // level, and the rocking track's start
    const Eigen::VectorXd a = sb->staticEquilibrium(in), b = cc->staticEquilibrium(in);
    // y1 and y6 (q2, q26) are unrestrained together (the car and its freight slide on the plates;
    // the solver takes minimum-norm steps there), so only their difference is determined
    for (int i = 0; i < kN; ++i)
      if (i != 1 && i != 25) EXPECT_LT(std::fabs(a[i] - b[i]), 1e-9) << "q" << i + 1;
    EXPECT_LT(std::fabs((a[25] - a[1]) - (b[25] - b[1])), 1e-9);
  }
}

TEST(CompiledEngine, KineticEnergyIsConservedWithoutForces) {
  // every force off: dT/dt = 0 along the motion (central difference of the kinetic-energy channel
  // over +-h along q(t), qd(t) from the engine's accelerations): M and the velocity terms belong to
  // the same generated kinematics
  const auto c = loadShipped("rocking");
  auto free_engine = makeEngine("compiled", c.vehicle, c.scenario);
  auto energy = makeEngine("compiled", c.vehicle, c.scenario);
  for (const std::string& g : forceGroups()) free_engine->setForceGroupEnabled(g, false);
  int ke = -1;
  for (int i = 0; i < static_cast<int>(energy->channelNames().size()); ++i)
    if (energy->channelNames()[i] == "energy_kinetic_in_lb") ke = i;
  ASSERT_GE(ke, 0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd q(kN), qd(kN);
  for (int i = 0; i < kN; ++i) q[i] = 0.1 * U(rng);
  for (int i = 0; i < kN; ++i) qd[i] = 0.1 * U(rng);
  const Eigen::VectorXd a = free_engine->accelerationsAt(q, qd, {});
  const double h = 1e-4;
  auto T = [&](double s) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(energy->stateSize());
    y.head(kN) = q + s * qd + 0.5 * s * s * a;
    y.segment(kN, kN) = qd + s * a;
    std::vector<double> out;
    energy->channels(0.0, y, out);
    return out[ke];
  };
  const double T0 = T(0.0), rate = (T(h) - T(-h)) / (2.0 * h);
  ASSERT_GT(T0, 1e3);
  EXPECT_LT(std::fabs(rate), 1e-10 * T0) << "T " << T0 << " in lb, dT/dt " << rate << " in lb/s";
}

double peakToPeak(const std::vector<double>& x) {
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  return *hi - *lo;
}

TEST(CompiledEngine, ShortRockingRunAgreesWithSimbodyToIntegrationTolerance) {
  // 2 s of the paper's rocking case at 17.5 mph, both engines at rtol 1e-8: every channel's
  // largest difference within 1e-4 of its peak-to-peak (the integration error of both runs)
  auto c = loadShipped("rocking");
  c.scenario.duration_s = 2.0;
  auto sb = makeEngine("simbody", c.vehicle, c.scenario);
  auto cc = makeEngine("compiled", c.vehicle, c.scenario);
  IntegratorOptions io;
  io.relative_tolerance = 1e-8;
  io.absolute_tolerance = 1e-10;
  const RunResult rs = simulate(*sb, c.scenario, io), rc = simulate(*cc, c.scenario, io);
  ASSERT_EQ(rs.series.size(), rc.series.size());
  int compared = 0;
  for (const std::string& ch : sb->channelNames()) {
    std::vector<double> a = rs.series.column(ch), b = rc.series.column(ch);
    if (ch.find("longitudinal_in") != std::string::npos)   // the unrestrained y1, y6: from their start
      for (std::size_t k = a.size(); k-- > 0;) {
        a[k] -= a[0];
        b[k] -= b[0];
      }
    const double pp = peakToPeak(a);
    if (pp < 1e-9) continue;   // constant channels (switches never closing)
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::fabs(a[k] - b[k]));
    EXPECT_LT(worst / pp, 1e-4) << ch << ": max |diff| " << worst << ", p-p " << pp;
    ++compared;
  }
  EXPECT_GT(compared, 50);
}

TEST(CompiledEngine, ChannelsAtTheLastDerivativePointReuseItsEvaluation) {
  // channels() right after derivative() at the same point (a step's end) reuse that evaluation: the
  // same values as a fresh engine's, and one evaluation fewer
  const auto c = loadShipped("rocking");
  auto a = makeEngine("compiled", c.vehicle, c.scenario);
  auto b = makeEngine("compiled", c.vehicle, c.scenario);
  Eigen::VectorXd y = a->stateAtRest(a->staticEquilibrium(a->railInputs(0.3)));
  for (int i = 0; i < kN; ++i) y[kN + i] = 0.01 * std::sin(1.0 + i);
  Eigen::VectorXd ydot;
  a->derivative(0.3, y, ydot);
  const long before = a->evaluationCount();
  std::vector<double> va, vb;
  a->channels(0.3, y, va);
  EXPECT_EQ(a->evaluationCount(), before);
  b->channels(0.3, y, vb);
  EXPECT_EQ(va, vb);
  a->channels(0.31, y, va);   // another point: evaluated anew
  EXPECT_EQ(a->evaluationCount(), before + 1);
}

TEST(CompiledEngine, WitnessesAreTheEvaluationsSwitchingDeflections) {
  // witnesses() measures the switching deflections without forces or solve: the same values as a
  // full evaluation's (bit for bit, rail inputs included), and it is no force evaluation
  const auto c = loadShipped("rocking");
  CompiledModel m(c.vehicle, c.scenario, c.vehicle.damping.model);
  Eigen::VectorXd y = m.stateAtRest(m.staticEquilibrium(m.railInputs(2.0)));
  for (int i = 0; i < kN; ++i) y[i] += 0.05 * std::sin(2.0 + i);   // bearings, gibs, springs closing
  for (int i = 0; i < kN; ++i) y[kN + i] = 0.3 * std::cos(1.0 + i);
  Evaluation ev;
  m.evaluate(2.0, y.head(kN), y.segment(kN, kN), ev);
  const long before = m.evaluationCount();
  Eigen::VectorXd w;
  m.witnesses(2.0, y, w);
  EXPECT_EQ(m.evaluationCount(), before);
  ASSERT_EQ(w.size(), m.numWitnesses());
  int k = 0, negative = 0;
  for (int r = 0; r < static_cast<int>(m.deflections().size()); ++r) {
    if (!switchesAtZeroDeflection(m.deflections()[r].name, c.vehicle)) continue;
    ASSERT_LT(k, w.size());
    EXPECT_EQ(w[k], ev.g[r]) << m.deflections()[r].name;
    negative += w[k] < 0.0;
    ++k;
  }
  EXPECT_EQ(k, w.size());
  EXPECT_GT(negative, 0);   // the state closes some clearances: the values are not all alike
}

TEST(CompiledEngine, WitnessesAtTheLastDerivativePointReuseItsDeflections) {
  // witnesses() right after derivative() at the same point (a step's end) take that evaluation's
  // deflections: bit for bit a fresh engine's, and again computed at another point
  const auto c = loadShipped("rocking");
  auto a = makeEngine("compiled", c.vehicle, c.scenario);
  auto b = makeEngine("compiled", c.vehicle, c.scenario);
  Eigen::VectorXd y = a->stateAtRest(a->staticEquilibrium(a->railInputs(2.0)));
  for (int i = 0; i < kN; ++i) y[i] += 0.05 * std::sin(2.0 + i);   // bearings, gibs, springs closing
  for (int i = 0; i < kN; ++i) y[kN + i] = 0.3 * std::cos(1.0 + i);
  Eigen::VectorXd ydot, wa, wb;
  a->derivative(2.0, y, ydot);
  a->witnesses(2.0, y, wa);
  b->witnesses(2.0, y, wb);
  ASSERT_EQ(wa.size(), b->numWitnesses());
  for (int i = 0; i < wa.size(); ++i) EXPECT_EQ(wa[i], wb[i]) << i;
  a->witnesses(2.01, y, wa);   // another time: the rail inputs moved
  b->witnesses(2.01, y, wb);
  for (int i = 0; i < wa.size(); ++i) EXPECT_EQ(wa[i], wb[i]) << i;
}

TEST(CompiledEngine, DeclinesWhatItDoesNotModel) {
  auto c = loadShipped("rocking");
  c.vehicle.damping.model = DampingModel::FrictionWedge;
  try {
    makeEngine("compiled", c.vehicle, c.scenario);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("damping.model: the compiled engine takes viscous or coulomb damping"),
              std::string::npos)
        << e.what();
  }
  c = loadShipped("rocking");
  c.vehicle.carbody.model = CarBodyModel::Beam;
  EXPECT_THROW(makeEngine("compiled", c.vehicle, c.scenario), Error);
}

}  // namespace
}  // namespace railcar::compiled
