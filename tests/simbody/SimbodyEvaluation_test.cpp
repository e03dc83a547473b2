// The Simbody engine's evaluation shortcuts (issue 16, docs/performance.md "Simbody engine"):
// the one body-kinematics pass per evaluation that the elements share, and the channels that
// reuse the realization of the last derivative. Both must give exactly the values of the
// plain evaluation (bit for bit), for every damping model, and must not outlive a change of
// the forces.
#include <string>

#include <gtest/gtest.h>

#include "sim/Simulation.h"
#include "simbody/SimbodyModel.h"
#include "simbody/forces/Gravity.h"
#include "support/ShippedModels.h"

namespace railcar::simbody {
namespace {

enum Q : int { PSI1 = 3, X4 = 14 };

struct Point {
  double t = 0.0;
  Eigen::VectorXd y;
};

/// A state of the rocking run at 17.5 mph after 0.1 s, pushed so that side bearings and gibs
/// close (their clearance branches are then evaluated too).
Point rockingPoint(SimbodyModel& m, const Scenario& scenario) {
  Scenario s = scenario;
  s.duration_s = 0.1;
  const RunResult r = simulate(m, s, IntegratorOptions{});
  Point p{0.1, r.final_state};
  p.y[PSI1] += 0.04;
  p.y[X4] += 1.5;
  return p;
}

test_support::ShippedCase rocking(DampingModel damping) {
  test_support::ShippedCase c = test_support::loadShipped("rocking");
  c.scenario.speed_mph = 17.5;
  c.vehicle.damping.model = damping;
  return c;
}

class EachDamping : public ::testing::TestWithParam<DampingModel> {};

TEST_P(EachDamping, SharedBodyKinematicsGiveBitIdenticalDerivativesWitnessesAndChannels) {
  const auto c = rocking(GetParam());
  SimbodyModel shared(c.vehicle, c.scenario, {GetParam()});
  SimbodyModel own(c.vehicle, c.scenario, {GetParam()});
  own.shareBodyKinematics(false);
  const Point p = rockingPoint(own, c.scenario);
  Eigen::VectorXd a, b, wa, wb;
  shared.derivative(p.t, p.y, a);
  own.derivative(p.t, p.y, b);
  ASSERT_EQ(a.size(), b.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "ydot[" << i << "]";
  shared.witnesses(p.t + 1e-3, p.y, wa);   // a new point: realized to Dynamics
  own.witnesses(p.t + 1e-3, p.y, wb);
  ASSERT_EQ(wa.size(), wb.size());
  for (Eigen::Index i = 0; i < wa.size(); ++i) EXPECT_EQ(wa[i], wb[i]) << "witness " << i;
  std::vector<double> ca, cb;
  shared.channels(p.t, p.y, ca);
  own.channels(p.t, p.y, cb);
  EXPECT_EQ(ca, cb);
  // the elements' energy reports too (the energy balance's terms)
  EXPECT_EQ(shared.potentialEnergy(), own.potentialEnergy());
  EXPECT_EQ(shared.dissipatedPower(), own.dissipatedPower());
}

TEST_P(EachDamping, ChannelsAtTheLastDerivativeReuseItsRealizationBitForBit) {
  const auto c = rocking(GetParam());
  SimbodyModel m(c.vehicle, c.scenario, {GetParam()});
  SimbodyModel fresh(c.vehicle, c.scenario, {GetParam()});   // no derivative(): realizes each point
  const Point end = rockingPoint(m, c.scenario);
  Point mid = end;
  mid.t -= 5e-4;
  mid.y.head(m.numCoordinates()) -= 5e-4 * mid.y.segment(m.numCoordinates(), m.numCoordinates());
  Eigen::VectorXd ydot;
  std::vector<double> at_mid, at_end, expected_mid, expected_end;
  // as an integrator's accepted step: its last stage at the end, then the run samples the
  // midpoint and the end
  m.derivative(end.t, end.y, ydot);
  const long e0 = m.evaluationCount();
  m.channels(mid.t, mid.y, at_mid);
  m.channels(end.t, end.y, at_end);
  EXPECT_EQ(m.evaluationCount(), e0 + 1) << "the end's channels realized the state again";
  fresh.channels(mid.t, mid.y, expected_mid);
  fresh.channels(end.t, end.y, expected_end);
  EXPECT_EQ(at_mid, expected_mid);
  EXPECT_EQ(at_end, expected_end);
  // the same point's channels straight after its derivative: no realization either
  m.derivative(mid.t, mid.y, ydot);
  const long e1 = m.evaluationCount();
  m.channels(mid.t, mid.y, at_mid);
  EXPECT_EQ(m.evaluationCount(), e1);
  EXPECT_EQ(at_mid, expected_mid);
}

INSTANTIATE_TEST_SUITE_P(SimbodyEvaluation, EachDamping,
                         ::testing::Values(DampingModel::Viscous, DampingModel::Coulomb, DampingModel::FrictionWedge),
                         [](const ::testing::TestParamInfo<DampingModel>& info) {
                           return std::string(info.param == DampingModel::Viscous   ? "viscous"
                                              : info.param == DampingModel::Coulomb ? "coulomb"
                                                                                    : "stick_slip");
                         });

TEST(SimbodyEvaluation, KeptChannelsAreDroppedWhenTheForcesChange) {
  const auto c = rocking(DampingModel::Viscous);
  SimbodyModel m(c.vehicle, c.scenario, {DampingModel::Viscous});
  SimbodyModel fresh(c.vehicle, c.scenario, {DampingModel::Viscous});
  const Point p = rockingPoint(fresh, c.scenario);
  Eigen::VectorXd ydot;
  std::vector<double> with_gravity, without_gravity, expected, other;
  m.derivative(p.t, p.y, ydot);
  m.channels(p.t + 1e-3, p.y, other);   // keeps the derivative's channels
  m.channels(p.t, p.y, with_gravity);
  m.derivative(p.t, p.y, ydot);
  m.channels(p.t + 1e-3, p.y, other);
  m.setForceGroupEnabled("gravity", false);
  m.channels(p.t, p.y, without_gravity);
  fresh.setForceGroupEnabled("gravity", false);
  fresh.channels(p.t, p.y, expected);
  EXPECT_EQ(without_gravity, expected);
  EXPECT_NE(without_gravity, with_gravity);
  // frozen inputs change the forces of the same state too
  m.setForceGroupEnabled("gravity", true);
  m.derivative(p.t, p.y, ydot);
  m.channels(p.t + 1e-3, p.y, other);
  m.freezeInputs(RailInputs{});
  std::vector<double> frozen, frozen_expected;
  m.channels(p.t, p.y, frozen);
  fresh.setForceGroupEnabled("gravity", true);
  fresh.freezeInputs(RailInputs{});
  fresh.channels(p.t, p.y, frozen_expected);
  EXPECT_EQ(frozen, frozen_expected);
  EXPECT_NE(frozen, with_gravity);
}

TEST(SimbodyEvaluation, GravityEqualsSimbodysUniformGravityBitForBit) {
  // a body with its mass center off the origin, a massless link and a point mass, turned
  using namespace SimTK;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  const Vec3 g(0.3, -0.2, -386.4);
  MobilizedBody::Gimbal a(matter.updGround(), Transform(Vec3(1, 2, 3)),
                          Body::Rigid(MassProperties(7.5, Vec3(0.4, -1.1, 2.5),
                                                     Inertia(3, 4, 5).shiftFromMassCenter(Vec3(0.4, -1.1, 2.5), 7.5))),
                          Transform());
  MobilizedBody::Pin link(a, Transform(Vec3(0, 0, -2)), Body::Massless(), Transform());
  MobilizedBody::Translation p(link, Transform(Vec3(1, 0, 0)), Body::Rigid(MassProperties(2.25, Vec3(0), Inertia(0))),
                               Transform());
  const Force::UniformGravity simbody(forces, matter, g);
  auto* ours_impl = new Gravity(matter, g);
  const Force::Custom ours(forces, ours_impl);
  system.realizeTopology();
  ours_impl->setBodies(nullptr);
  State s = system.getDefaultState();
  for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = 0.1 * (i + 1) - 0.35;
  system.realize(s, Stage::Velocity);
  Vector_<SpatialVec> fa(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0))), fb = fa;
  Vector_<Vec3> particles;
  Vector mobility(s.getNU(), 0.0);
  simbody.calcForceContribution(s, fa, particles, mobility);
  ours.calcForceContribution(s, fb, particles, mobility);
  for (int i = 0; i < matter.getNumBodies(); ++i) {
    if (matter.getMobilizedBody(MobilizedBodyIndex(i)).getBody().getDefaultRigidBodyMassProperties().getMass() == 0.0)
      continue;   // ours adds nothing there, UniformGravity adds zeros
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 3; ++j) EXPECT_EQ(fa[i][k][j], fb[i][k][j]) << "body " << i;
  }
  EXPECT_NE(fb[1][0][0], 0.0);   // the off-center mass gives a moment
  EXPECT_NEAR(ours.calcPotentialEnergyContribution(s), simbody.calcPotentialEnergyContribution(s),
              1e-12 * std::fabs(simbody.calcPotentialEnergyContribution(s)));
}

}  // namespace
}  // namespace railcar::simbody
