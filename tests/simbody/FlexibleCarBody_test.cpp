// Flexible car bodies (docs/flexible.md): the segments' mass properties sum to the rigid
// body's, the free body's torsion and bending frequencies in Simbody match the analytic
// values for the springs and inertias, the stiff limit reproduces the rigid car, and the
// energy balance closes with the joint springs and dampers.
#include "engines/EngineRegistry.h"
#include "simbody/CarBody.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "core/Error.h"
#include "sim/Simulation.h"
#include "simbody/SimbodyModel.h"
#include "support/EnergyBalance.h"
#include "support/ShippedModels.h"

namespace railcar::simbody {
namespace {

using namespace SimTK;
using Fixture = railcar::test_support::ShippedCase;

Fixture flexible(CarBodyModel model, bool bending = true, int segments = 4) {
  Fixture f = railcar::test_support::loadShipped("rocking");
  f.vehicle.carbody.model = model;
  f.vehicle.carbody.flexibility.vertical_bending = bending;
  f.vehicle.carbody.flexibility.segments = segments;
  return f;
}

/// The car body alone in a Simbody system: segment 0 on a Bushing (6 free coordinates) from
/// ground, the others hanging from it, the joint springs, no gravity.
struct FreeBody {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
  CarBodySegments segments;
  explicit FreeBody(const CarBodyLayout& layout) {
    MobilizedBody::Bushing reference(matter.updGround(), Transform(),
                                     Body::Rigid(layout.segments[0].massProperties()), Transform());
    segments.build(matter, reference, layout);
    for (SegmentJointSpring* e : segments.createSprings(layout)) Force::Custom(forces, e);
    system.realizeTopology();
  }
  /// Natural frequencies (Hz) of the linearization about rest: -d(udot)/dq by central
  /// differences (u = 0, so the dampers do not enter), its positive eigenvalues.
  std::vector<double> frequenciesHz() {
    State s = system.getDefaultState();
    const int n = s.getNU();
    Eigen::MatrixXd A(n, n);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd col(n);
      for (int side : {1, -1}) {
        s.updQ() = 0;
        s.updU() = 0;
        s.updQ()[j] = side * h;
        system.realize(s, Stage::Acceleration);
        for (int i = 0; i < n; ++i) col[i] = (side == 1 ? 1.0 : -1.0) * s.getUDot()[i];
        if (side == 1) A.col(j) = col;
        else A.col(j) += col;
      }
      A.col(j) /= 2.0 * h;
    }
    Eigen::EigenSolver<Eigen::MatrixXd> eig(-A);
    std::vector<double> f;
    for (int i = 0; i < n; ++i)
      if (eig.eigenvalues()[i].real() > 1e-3) f.push_back(std::sqrt(eig.eigenvalues()[i].real()) / (2.0 * Pi));
    std::sort(f.begin(), f.end());
    return f;
  }
};

std::vector<double> analytic(const CarBodyLayout& layout) {
  const FreeBodyModes m = freeBodyModes(layout);
  std::vector<double> f = m.torsion_hz;
  f.insert(f.end(), m.bending_hz.begin(), m.bending_hz.end());
  std::sort(f.begin(), f.end());
  return f;
}

TEST(CarBodyLayout, SegmentsSumToTheRigidBodyExactly) {
  for (int n : {2, 3, 4, 6}) {   // from 7 the section factor raises pitch and yaw (BeamSegments_test)
    const Fixture f = flexible(CarBodyModel::Beam, true, n);
    const CarBodyLayout L = carBodyLayout(f.vehicle);
    ASSERT_EQ(L.numSegments(), n);
    ASSERT_EQ(int(L.joints.size()), n - 1);
    double m = 0, my = 0, Ix = 0, Iy = 0, Iz = 0;
    for (const CarBodySegment& s : L.segments) {
      EXPECT_GT(s.pitch_inertia_lb_in_s2, 0.0);
      EXPECT_GT(s.yaw_inertia_lb_in_s2, 0.0);
      m += s.mass_lb_s2_per_in;
      my += s.mass_lb_s2_per_in * s.cg_y_in;
      Ix += s.pitch_inertia_lb_in_s2 + s.mass_lb_s2_per_in * s.cg_y_in * s.cg_y_in;
      Iy += s.roll_inertia_lb_in_s2;
      Iz += s.yaw_inertia_lb_in_s2 + s.mass_lb_s2_per_in * s.cg_y_in * s.cg_y_in;
    }
    const auto& c = f.vehicle.carbody;
    EXPECT_NEAR(m, f.vehicle.carbodyMass(), 1e-12 * m);
    EXPECT_NEAR(my, 0.0, 1e-9);
    EXPECT_NEAR(Ix, c.pitch_inertia_lb_in_s2, 1e-12 * Ix) << n;
    EXPECT_NEAR(Iy, c.roll_inertia_lb_in_s2, 1e-12 * Iy) << n;
    EXPECT_NEAR(Iz, c.yaw_inertia_lb_in_s2, 1e-12 * Iz) << n;
    // springs from GJ and EI over one segment length, joints on the center-plate line
    const double l = c.flexibility.mass_length_in / n;
    EXPECT_DOUBLE_EQ(L.joints[0].torsion_stiffness_in_lb_per_rad, c.flexibility.torsional_rigidity_lb_in2 / l);
    EXPECT_DOUBLE_EQ(L.joints[0].bending_stiffness_in_lb_per_rad, c.flexibility.vertical_bending_rigidity_lb_in2 / l);
    EXPECT_DOUBLE_EQ(L.joints[0].location_in[2], -c.cg_above_centerplate_in);
  }
  // the two-mass model is the N = 2 beam; the center plates lie on the end segments
  const CarBodyLayout two = carBodyLayout(flexible(CarBodyModel::TorsionalTwoMass, false).vehicle);
  EXPECT_EQ(two.numSegments(), 2);
  EXPECT_EQ(two.numJointCoordinates(), 1);
  EXPECT_EQ(two.segmentAt(237.0), 0);
  EXPECT_EQ(two.segmentAt(-237.0), 1);
  EXPECT_EQ(two.segmentAt(-331.2), 1);   // T5000 rear end, beyond the mass length
}

/// With the joint on the segments' CG line the two-mass frequencies are closed-form: by
/// symmetry each half turns about its own CG, so w^2 = 2 k / (I_roll / 2) in torsion and
/// w^2 = 2 k_b / I_half in bending (I_half: a half's pitch inertia about its CG).
TEST(FreeCarBody, TwoMassFrequenciesMatchTheClosedForm) {
  CarBodyLayout L = carBodyLayout(flexible(CarBodyModel::TorsionalTwoMass, true).vehicle);
  L.joints[0].location_in[2] = 0.0;
  const double kt = L.joints[0].torsion_stiffness_in_lb_per_rad, kb = L.joints[0].bending_stiffness_in_lb_per_rad;
  const double ft = std::sqrt(2.0 * kt / L.segments[0].roll_inertia_lb_in_s2) / (2.0 * Pi);
  const double fb = std::sqrt(2.0 * kb / L.segments[0].pitch_inertia_lb_in_s2) / (2.0 * Pi);
  const FreeBodyModes m = freeBodyModes(L);
  ASSERT_EQ(m.torsion_hz.size(), 1u);
  ASSERT_EQ(m.bending_hz.size(), 1u);
  EXPECT_NEAR(m.torsion_hz[0], ft, 1e-9 * ft);
  EXPECT_NEAR(m.bending_hz[0], fb, 1e-9 * fb);
  FreeBody body(L);
  const std::vector<double> f = body.frequenciesHz();
  ASSERT_EQ(f.size(), 2u);
  EXPECT_NEAR(f[0], std::min(ft, fb), 1e-6 * f[0]);
  EXPECT_NEAR(f[1], std::max(ft, fb), 1e-6 * f[1]);
}

/// The shipped layouts (joints on the center-plate line, 72.5 in below the CGs, so torsion
/// couples with lateral and yaw motion and bending with longitudinal motion): Simbody's
/// free body against the independent linear model of freeBodyModes().
TEST(FreeCarBody, FrequenciesMatchTheLinearModelOfTheSpringsAndInertias) {
  for (const auto& [model, n] : {std::pair{CarBodyModel::TorsionalTwoMass, 2}, std::pair{CarBodyModel::Beam, 4}}) {
    const CarBodyLayout L = carBodyLayout(flexible(model, true, n).vehicle);
    const std::vector<double> expected = analytic(L);
    ASSERT_EQ(int(expected.size()), 2 * (n - 1));
    FreeBody body(L);
    const std::vector<double> f = body.frequenciesHz();
    ASSERT_EQ(f.size(), expected.size());
    for (std::size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(f[i], expected[i], 1e-6 * expected[i]) << n << " " << i;
    const FreeBodyModes m = freeBodyModes(L);
    std::printf("N = %d: torsion %.3f Hz, bending %.3f Hz (first free-body modes); simbody", n, m.torsion_hz[0],
                m.bending_hz[0]);
    for (double x : f) std::printf(" %.4f", x);
    std::printf("\n");
  }
}

/// The joint elements' applied torques do exactly the power -sum (k g + c gdot) gdot, at random
/// states with large angles (the element conserves energy for any rotation).
TEST(FreeCarBody, JointTorquesDoThePowerOfTheirDeflectionRates) {
  const CarBodyLayout L = carBodyLayout(flexible(CarBodyModel::Beam, true, 3).vehicle);
  FreeBody body(L);
  State s = body.system.getDefaultState();
  std::srand(7);
  auto rnd = [] { return 2.0 * std::rand() / RAND_MAX - 1.0; };
  for (int trial = 0; trial < 5; ++trial) {
    for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = 0.3 * rnd();
    for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = rnd();
    body.system.realize(s, Stage::Dynamics);
    const auto& F = body.system.getRigidBodyForces(s, Stage::Dynamics);
    double power = 0.0;
    for (MobilizedBodyIndex b(0); b < body.matter.getNumBodies(); ++b) {
      const MobilizedBody& mb = body.matter.getMobilizedBody(b);
      power += ~F[b][0] * mb.getBodyAngularVelocity(s) + ~F[b][1] * mb.getBodyOriginVelocity(s);
    }
    double expected = 0.0;
    for (SegmentJointSpring* e : body.segments.createSprings(L)) {
      const ElementReport r = e->report(s);
      expected -= (r.deflections[0].spring_force + r.deflections[0].damper_force) * r.deflections[0].gdot;
      delete e;
    }
    EXPECT_NEAR(power, expected, 1e-9 * std::fabs(expected)) << trial;
  }
}

/// Peak-to-peak of a channel.
double pp(const TimeSeries& s, const std::string& name) {
  const auto& x = s.column(name);
  return *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end());
}

/// Stiff limit: with GJ and EI 1000 times the shipped values the 4-segment beam reproduces
/// the rigid car (same coordinates, same channels) over a 1-s rocking run. The difference
/// falls as 1/stiffness (measured in docs/flexible.md); the bounds here are for x1000.
TEST(FlexibleCarBody, StiffLimitReproducesTheRigidCar) {
  Fixture rigid = railcar::test_support::loadShipped("rocking");
  rigid.scenario.duration_s = 1.0;
  Fixture stiff = flexible(CarBodyModel::Beam, true, 4);
  stiff.scenario.duration_s = 1.0;
  stiff.vehicle.carbody.flexibility.torsional_rigidity_lb_in2 *= 1000.0;
  stiff.vehicle.carbody.flexibility.vertical_bending_rigidity_lb_in2 *= 1000.0;
  SimbodyModel a(rigid.vehicle, rigid.scenario, {DampingModel::Viscous});
  SimbodyModel b(stiff.vehicle, stiff.scenario, {DampingModel::Viscous});
  EXPECT_EQ(a.numCoordinates(), 27);
  EXPECT_EQ(b.numCoordinates(), 27 + 6);
  const RunResult ra = simulate(a, rigid.scenario, IntegratorOptions{});
  const RunResult rb = simulate(b, stiff.scenario, IntegratorOptions{});
  ASSERT_EQ(ra.series.size(), rb.series.size());
  // every channel within 1e-3 of its peak-to-peak plus 1e-4 of its unit (in, deg, g) or 1 lb
  // (the clearance switches may flip a sample apart: not compared). Measured: 2.3e-6 in on the
  // neutral y1 (p-p 1e-4 in), 1.4e-5 deg of pitch (the static sag; p-p 0.0024 deg), below 6e-4 of
  // the p-p elsewhere.
  double worst = 0.0;
  std::string worst_name;
  for (const std::string& name : ra.series.channelNames()) {
    if (name.rfind("energy_", 0) == 0 || name.find("_closed") != std::string::npos ||
        name.find("_solid") != std::string::npos)
      continue;
    const auto& x = ra.series.column(name);
    const auto& y = rb.series.column(name);
    const double scale = pp(ra.series, name);
    double d = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, std::fabs(x[i] - y[i]));
    const bool force = name.size() > 3 && name.compare(name.size() - 3, 3, "_lb") == 0;
    const double allowed = 1e-3 * scale + (force ? 1.0 : 1e-4);
    EXPECT_LE(d, allowed) << name << " peak-to-peak " << scale;
    if (scale > 0.0 && d / scale > worst) {
      worst = d / scale;
      worst_name = name;
    }
  }
  EXPECT_NEAR(pp(rb.series, "carbody_roll_deg"), pp(ra.series, "carbody_roll_deg"),
              1e-4 * pp(ra.series, "carbody_roll_deg"));
  EXPECT_LT(pp(rb.series, "carbody_twist_deg"), 1e-3 * pp(ra.series, "carbody_roll_deg"));
  std::printf("stiff limit x1000: worst channel %s max|diff|/pp = %.3g; roll p-p %.6f / %.6f deg\n",
              worst_name.c_str(), worst, pp(rb.series, "carbody_roll_deg"), pp(ra.series, "carbody_roll_deg"));
}

/// E + V + dissipated - input work is constant with the joint springs and dampers in the
/// books (a 1-s rocking run at 18 mph, the 4-segment beam with bending, GJ and EI a hundredth
/// of the shipped values so that the joints twist and bend visibly and their dampers dissipate).
TEST(FlexibleCarBody, EnergyBalanceCloses) {
  Fixture f = flexible(CarBodyModel::Beam, true, 4);
  f.vehicle.carbody.flexibility.torsional_rigidity_lb_in2 /= 100.0;
  f.vehicle.carbody.flexibility.vertical_bending_rigidity_lb_in2 /= 100.0;
  f.scenario.speed_mph = 18.0;
  f.scenario.duration_s = 1.0;
  SimbodyModel m(f.vehicle, f.scenario, {DampingModel::Viscous});
  IntegratorOptions io;
  // the imbalance is the integration error (it converges with the tolerance; docs/flexible.md)
  io.relative_tolerance = 1e-10;
  io.absolute_tolerance = 1e-12;
  const RunResult r = simulate(m, f.scenario, io);
  const auto balance = test_support::energyBalance(r.series);
  ASSERT_GT(balance.dissipated_in_lb, 1e3);
  EXPECT_LT(balance.worst_imbalance_in_lb, 1e-5 * balance.dissipated_in_lb)
      << "imbalance " << balance.worst_imbalance_in_lb << " of dissipated " << balance.dissipated_in_lb;
  EXPECT_GT(pp(r.series, "carbody_twist_deg"), 1e-4);   // the body did twist
  std::printf("energy: imbalance %.3g in*lb of %.6g dissipated, twist p-p %.4g deg\n", balance.worst_imbalance_in_lb,
              balance.dissipated_in_lb, pp(r.series, "carbody_twist_deg"));
}

TEST(FlexibleCarBody, ChannelsAndCoordinates) {
  const Fixture f = flexible(CarBodyModel::TorsionalTwoMass, false);
  SimbodyModel m(f.vehicle, f.scenario, {DampingModel::Viscous});
  EXPECT_EQ(m.numCoordinates(), 28);
  EXPECT_EQ(m.stateSize(), 2 * 28 + 2);
  EXPECT_EQ(m.numBodies(), 7);
  const auto& names = m.channelNames();
  for (const char* c : {"carbody_joint1_twist_deg", "carbody_twist_deg", "carbody_seg0_roll_deg",
                        "carbody_seg1_roll_deg", "carbody_seg1_roof_lateral_accel_g"})
    EXPECT_NE(std::find(names.begin(), names.end(), c), names.end()) << c;
  // the paper state round-trips with a twist; the rear segment's roll = front roll + twist
  Eigen::VectorXd q = Eigen::VectorXd::Zero(28), qd = Eigen::VectorXd::Zero(28);
  q[3] = 0.01;    // car-body roll psi1 (segment 0)
  q[27] = 0.002;  // twist
  qd[27] = 0.05;
  m.setPaperState(0.0, q, qd);
  m.system().realize(m.state(), Stage::Velocity);
  Eigen::VectorXd q2, qd2;
  m.paperState(q2, qd2);
  EXPECT_NEAR((q2 - q).norm(), 0.0, 1e-12);
  EXPECT_NEAR((qd2 - qd).norm(), 0.0, 1e-12);
  Eigen::VectorXd y = m.stateAtRest(q);
  std::vector<double> values;
  m.channels(0.0, y, values);
  ASSERT_EQ(values.size(), names.size());
  auto at = [&](const std::string& c) { return values[std::find(names.begin(), names.end(), c) - names.begin()]; };
  EXPECT_NEAR(at("carbody_twist_deg"), 0.002 * 180 / Pi, 1e-12);
  EXPECT_NEAR(at("carbody_seg0_roll_deg"), 0.01 * 180 / Pi, 1e-9);
  EXPECT_NEAR(at("carbody_seg1_roll_deg"), 0.012 * 180 / Pi, 1e-9);
}

TEST(FlexibleCarBody, TheClosedFormEngineRejectsIt) {
  const Fixture f = flexible(CarBodyModel::Beam);
  try {
    makeEngine("closedform", f.vehicle, f.scenario);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), f.vehicle.source_file +
                                         ": carbody.model: the closedform engine models the rigid car body only, "
                                         "got beam (from the file or carbody; use engine = simbody, or carbody = rigid)");
  }
}

}  // namespace
}  // namespace railcar::simbody
