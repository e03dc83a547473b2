// Each Simbody force element against its analytic force law on a constructed
// configuration of two free bodies (hand-computable), its parameter validation, and the
// power identity that makes it energy-consistent (the couples of body-fixed lines of action).
#include <cmath>
#include <functional>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "simbody/Frames.h"
#include "simbody/forces/BolsterTruckAngularSpring.h"
#include "simbody/forces/CenterPlate.h"
#include "simbody/forces/Coupler.h"
#include "simbody/forces/FreightCushion.h"
#include "simbody/forces/FrictionWedge.h"
#include "simbody/forces/GibClearance.h"
#include "simbody/forces/LateralSuspensionSpring.h"
#include "simbody/forces/SideBearing.h"
#include "simbody/forces/SuspensionSpringGroup.h"
#include "simbody/forces/TrackSpring.h"
#include "support/ShippedModels.h"

namespace railcar::simbody {
namespace {

using namespace SimTK;

/// Two unit-mass bodies on Bushings from ground, no gravity: A at a0, B at b0.
struct Rig {
  MultibodySystem sys;
  SimbodyMatterSubsystem matter{sys};
  GeneralForceSubsystem forces{sys};
  MobilizedBody::Bushing a, b;
  State s;
  Element* element = nullptr;
  Rig(const Vec3& a0, const Vec3& b0) {
    const Body::Rigid body(MassProperties(1.0, Vec3(0), Inertia(1.0)));
    a = MobilizedBody::Bushing(matter.updGround(), Transform(a0), body, Transform());
    b = MobilizedBody::Bushing(matter.updGround(), Transform(b0), body, Transform());
  }
  template <class E>
  E* install(E* impl) {
    Force::Custom(forces, impl);
    element = impl;
    sys.realizeTopology();
    s = sys.getDefaultState();
    sys.realize(s, Stage::Position);
    impl->setFreeConfiguration(s);
    return impl;
  }
  /// Pose (XYZ angles, translation) and velocity (XYZ rates, velocity) of a body.
  void set(MobilizedBody::Bushing& m, const Vec3& rot, const Vec3& tr, const Vec3& rotd = Vec3(0),
           const Vec3& v = Vec3(0)) {
    for (int k = 0; k < 3; ++k) {
      m.setOneQ(s, k, rot[k]);
      m.setOneQ(s, 3 + k, tr[k]);
      m.setOneU(s, k, rotd[k]);
      m.setOneU(s, 3 + k, v[k]);
    }
  }
  const ElementReport& evaluate() {
    sys.realize(s, Stage::Dynamics);
    return element->last();
  }
  Vec3 force(const MobilizedBody& m) const { return sys.getRigidBodyForces(s, Stage::Dynamics)[m.getMobilizedBodyIndex()][1]; }
  Vec3 torque(const MobilizedBody& m) const { return sys.getRigidBodyForces(s, Stage::Dynamics)[m.getMobilizedBodyIndex()][0]; }
  /// Power of the applied body forces.
  double appliedPower() const {
    const auto& F = sys.getRigidBodyForces(s, Stage::Dynamics);
    double P = 0.0;
    for (const MobilizedBody* m : {&a, &b}) {
      const SpatialVec& f = F[m->getMobilizedBodyIndex()];
      P += ~f[0] * m->getBodyAngularVelocity(s) + ~f[1] * m->getBodyOriginVelocity(s);
    }
    return P;
  }
};

constexpr double kTol = 1e-9;

std::shared_ptr<InputSource> inputSource() {
  const auto c = railcar::test_support::loadShipped("rocking");
  return std::make_shared<InputSource>(TrackInput(c.scenario, c.vehicle));
}

// ------------------------------------------------------------------ center plate

TEST(CenterPlateElement, TwoVerticalSpringsAtPlusMinusE) {
  Rig r(Vec3(0, 0, 10), Vec3(0, 0, 10));   // car A, bolster B, plates at the body origins
  const double k = 666000, e = 7;
  r.install(new CenterPlate("cp", r.a, Vec3(0), r.b, Vec3(0), e, k, false, "cp_l", "cp_r"));
  // car up by 0.01 in: both springs extend by 0.01, the car is pulled down by 2 k 0.01
  r.set(r.a, Vec3(0), Vec3(0, 0, 0.01));
  const ElementReport& rep = r.evaluate();
  EXPECT_NEAR(rep.deflections[0].g, 0.01, kTol);
  EXPECT_NEAR(rep.deflections[1].g, 0.01, kTol);
  EXPECT_NEAR(r.force(r.a)[2], -2 * k * 0.01, 1e-6);
  EXPECT_NEAR(r.force(r.b)[2], 2 * k * 0.01, 1e-6);
  EXPECT_NEAR(rep.potential_energy_in_lb, k * 0.01 * 0.01, 1e-9);
  // car rolled by theta about Simbody Y (paper roll psi = -theta): left (paper +x, X = -e)
  // rises by e sin(theta), right sinks; restoring couple -2 k e^2 sin cos about Y
  const double th = 0.02;
  r.set(r.a, Vec3(0, th, 0), Vec3(0));
  const ElementReport& rep2 = r.evaluate();
  EXPECT_NEAR(rep2.deflections[0].g, e * std::sin(th), kTol);
  EXPECT_NEAR(rep2.deflections[1].g, -e * std::sin(th), kTol);
  EXPECT_NEAR(r.torque(r.a)[1], -2 * k * e * e * std::sin(th) * std::cos(th), 1e-6);
  EXPECT_NEAR(r.force(r.a).norm(), 0.0, 1e-6);
}

TEST(CenterPlateElement, CompressionOnlyPlateSeparatesInsteadOfPulling) {
  Rig r(Vec3(0, 0, 10), Vec3(0, 0, 10));
  const double k = 666000, e = 7;
  r.install(new CenterPlate("cp", r.a, Vec3(0), r.b, Vec3(0), e, k, /*compression_only=*/true, "cp_l", "cp_r"));
  r.set(r.a, Vec3(0), Vec3(0, 0, 0.01));   // car lifted off its plate: no force, no energy
  const ElementReport& up = r.evaluate();
  EXPECT_FALSE(up.deflections[0].engaged);
  EXPECT_EQ(up.deflections[0].spring_force, 0.0);
  EXPECT_NEAR(r.force(r.a).norm(), 0.0, 1e-12);
  EXPECT_EQ(up.potential_energy_in_lb, 0.0);
  r.set(r.a, Vec3(0), Vec3(0, 0, -0.01));  // pressed down: the two springs push the car up
  const ElementReport& down = r.evaluate();
  EXPECT_TRUE(down.deflections[1].engaged);
  EXPECT_NEAR(r.force(r.a)[2], 2 * k * 0.01, 1e-6);
}

// ------------------------------------------------------------------ side bearing

TEST(SideBearingElement, ClearanceSpringClosesAtTheGap) {
  Rig r(Vec3(0, 0, 10), Vec3(0, 0, 10));
  const double k = 666000, gap = 0.3, g1 = 25;
  const Vec3 pad = fromPaper(g1, 0, 0);
  r.install(new SideBearing("sb", r.a, pad, r.b, pad, gap, k));
  r.set(r.a, Vec3(0), Vec3(0, 0, -0.2));   // 0.1 in of clearance left: open
  EXPECT_FALSE(r.evaluate().deflections[0].engaged);
  EXPECT_NEAR(r.evaluate().deflections[0].g, 0.1, kTol);
  EXPECT_NEAR(r.force(r.a).norm(), 0.0, 1e-12);
  r.set(r.a, Vec3(0), Vec3(0, 0, -0.4));   // 0.1 in of overlap: pushes the car up
  const ElementReport& rep = r.evaluate();
  EXPECT_TRUE(rep.deflections[0].engaged);
  EXPECT_NEAR(rep.deflections[0].spring_force, -0.1 * k, 1e-6);
  EXPECT_NEAR(r.force(r.a)[2], 0.1 * k, 1e-6);
  EXPECT_NEAR(r.force(r.b)[2], -0.1 * k, 1e-6);
  EXPECT_NEAR(rep.potential_energy_in_lb, 0.5 * k * 0.01, 1e-6);
  // the pad is at lateral +g1 (paper): the push is a roll moment on the car about Y of
  // r x F = (-g1, 0, 0) x (0, 0, 0.1 k) -> Y component +g1 0.1 k
  EXPECT_NEAR(r.torque(r.a)[1], g1 * 0.1 * k, 1e-4);
  // continuous at contact
  r.set(r.a, Vec3(0), Vec3(0, 0, -0.3 + 1e-9));
  EXPECT_NEAR(r.evaluate().deflections[0].spring_force, 0.0, 1e-12);
}

// ------------------------------------------------------------------ suspension group

TEST(SuspensionSpringGroupElement, SpringsAndBottoming) {
  Rig r(Vec3(0, 0, 0), Vec3(0, 0, 4));   // truck A (seat 4 in above its CG), bolster B
  const double k = 10420, tl = 1.0, kbom = 666000;
  SuspensionSpringGroup::Geometry geo{Vec3(0), Vec3(0, 0, 4), 6, 6};
  r.install(new SuspensionSpringGroup("g", r.b, r.a, geo, k, tl, kbom, {"fwd", "aft", "bottom"}));
  r.set(r.b, Vec3(0), Vec3(0, 0, -0.5));   // bolster down 0.5 in: both springs compressed
  const ElementReport& rep = r.evaluate();
  EXPECT_NEAR(rep.deflections[0].g, -0.5, kTol);
  EXPECT_NEAR(rep.deflections[1].g, -0.5, kTol);
  EXPECT_FALSE(rep.deflections[2].engaged);
  EXPECT_NEAR(tl - rep.deflections[2].g, 0.5, kTol);   // compression from the free length
  EXPECT_NEAR(r.force(r.b)[2], 2 * k * 0.5, 1e-6);
  r.set(r.b, Vec3(0), Vec3(0, 0, -1.5));   // 0.5 in beyond solid
  const ElementReport& rep2 = r.evaluate();
  EXPECT_TRUE(rep2.deflections[2].engaged);
  EXPECT_NEAR(r.force(r.b)[2], 2 * k * 1.5 + kbom * 0.5, 1e-5);
  EXPECT_NEAR(r.force(r.a)[2], -(2 * k * 1.5 + kbom * 0.5), 1e-5);
  EXPECT_NEAR(rep2.potential_energy_in_lb, k * 1.5 * 1.5 + 0.5 * kbom * 0.25, 1e-6);
  // bolster pitched by theta about X: fwd spring (+6 in) extends by 6 sin(theta), aft compresses
  const double th = 0.01;
  r.set(r.b, Vec3(th, 0, 0), Vec3(0));
  const ElementReport& rep3 = r.evaluate();
  EXPECT_NEAR(rep3.deflections[0].g, 6 * std::sin(th), kTol);
  EXPECT_NEAR(rep3.deflections[1].g, -6 * std::sin(th), kTol);
}

// ------------------------------------------------------------------ friction wedge

TEST(FrictionWedgeElement, ViscousAndCoulombLaws) {
  for (auto law : {FrictionWedge::Law::Viscous, FrictionWedge::Law::Coulomb}) {
    Rig r(Vec3(0, 0, 0), Vec3(0, 0, 4));
    const double c = 261.3, f0 = 2546, veps = 0.1;
    auto* w = r.install(new FrictionWedge("w", PointPair(r.a, Vec3(0, 0, 4), r.b, Vec3(0), r.a, UnitVec3(0, 0, 1)),
                                          law, c, f0, veps));
    const double v = 0.05;   // bolster rising at 0.05 in/s relative to the truck
    r.set(r.b, Vec3(0), Vec3(0), Vec3(0), Vec3(0, 0, v));
    const ElementReport& rep = r.evaluate();
    const double F = law == FrictionWedge::Law::Viscous ? c * v : f0 * std::tanh(v / veps);
    EXPECT_NEAR(w->force(v), F, 1e-12);
    EXPECT_NEAR(rep.deflections[0].damper_force, F, 1e-9);
    EXPECT_NEAR(r.force(r.b)[2], -F, 1e-9);   // resists the motion
    EXPECT_NEAR(rep.dissipated_power_in_lb_per_s, F * v, 1e-9);
    EXPECT_EQ(rep.potential_energy_in_lb, 0.0);
  }
}

// ------------------------------------------------------------------ lateral spring, gibs

TEST(LateralSuspensionSpringElement, LinearAlongTheTrackLateral) {
  Rig r(Vec3(0, 0, 0), Vec3(0, 0, 4));
  const double k = 4425;
  r.install(new LateralSuspensionSpring(
      "lat", PointPair(r.a, Vec3(0, 0, 4), r.b, Vec3(0), r.matter.getGround(), paperLateral()), k));
  r.set(r.b, Vec3(0), fromPaper(0.1, 0, 0));   // bolster 0.1 in toward +x (left)
  const ElementReport& rep = r.evaluate();
  EXPECT_NEAR(rep.deflections[0].g, 0.1, kTol);
  EXPECT_NEAR(toPaper(r.force(r.b))[0], -0.1 * k, 1e-9);
  EXPECT_NEAR(toPaper(r.force(r.a))[0], 0.1 * k, 1e-9);
  // a truck roll moves its seat (4 in above its CG) by 4 sin(psi) toward +x (paper)
  r.set(r.b, Vec3(0), Vec3(0));
  r.set(r.a, anglesFromPaper(0.01, 0, 0), Vec3(0));
  EXPECT_NEAR(r.evaluate().deflections[0].g, -4 * std::sin(0.01), kTol);
}

TEST(GibClearanceElement, LeftAndRightGibs) {
  for (auto side : {GibClearance::Side::Left, GibClearance::Side::Right}) {
    Rig r(Vec3(0, 0, 0), Vec3(0, 0, 9));   // truck A, bolster B
    const double k = 1332000, gib = 0.375;
    r.install(new GibClearance("gib", r.b, Vec3(0), r.a, Vec3(0), side, gib, k));
    r.set(r.b, Vec3(0), fromPaper(0.5, 0, 0));   // bolster 0.5 in toward +x
    const ElementReport& rep = r.evaluate();
    if (side == GibClearance::Side::Left) {
      EXPECT_TRUE(rep.deflections[0].engaged);
      EXPECT_NEAR(rep.deflections[0].g, gib - 0.5, kTol);
      EXPECT_NEAR(toPaper(r.force(r.b))[0], -k * (0.5 - gib), 1e-6);   // pushed back
    } else {
      EXPECT_FALSE(rep.deflections[0].engaged);
      EXPECT_NEAR(rep.deflections[0].g, gib + 0.5, kTol);
      EXPECT_NEAR(r.force(r.b).norm(), 0.0, 1e-12);
    }
  }
}

// ------------------------------------------------------------------ yaw and pitch springs

TEST(BolsterTruckAngularSpringElement, YawAndPitch) {
  const double k = 6730425;
  {
    Rig r(Vec3(0), Vec3(0, 0, 9));   // truck A, bolster B
    r.install(new BolsterTruckAngularSpring("yaw", r.b, r.a, BolsterTruckAngularSpring::Axis::Yaw, k));
    r.set(r.b, anglesFromPaper(0, 0, 0.01), Vec3(0));   // bolster yaw alpha2 = 0.01
    const ElementReport& rep = r.evaluate();
    EXPECT_NEAR(rep.deflections[0].g, 0.01, kTol);
    EXPECT_NEAR(r.torque(r.b)[2], k * 0.01, 1e-6);     // about Z = -alpha: restoring
    EXPECT_NEAR(r.torque(r.a)[2], -k * 0.01, 1e-6);
    EXPECT_NEAR(rep.potential_energy_in_lb, 0.5 * k * 1e-4, 1e-9);
  }
  {
    Rig r(Vec3(0), Vec3(0, 0, 9));
    r.install(new BolsterTruckAngularSpring("pitch", r.b, r.a, BolsterTruckAngularSpring::Axis::Pitch, k));
    r.set(r.a, anglesFromPaper(0, 0.02, 0), Vec3(0));   // truck pitched phi4 = 0.02
    const ElementReport& rep = r.evaluate();
    EXPECT_NEAR(rep.deflections[0].g, -0.02, kTol);
    EXPECT_NEAR(r.torque(r.a)[0], -k * 0.02, 1e-6);
    EXPECT_NEAR(r.torque(r.b)[0], k * 0.02, 1e-6);
  }
}

// ------------------------------------------------------------------ track springs

TEST(TrackSpringElement, VerticalAndLateralWithRailInputs) {
  const double kv = 105000, kl = 70000;
  RailInputs in;
  in.v[0] = 0.3;     // V1: left lead rail 0.3 in up, rising at 1 in/s
  in.v_dot[0] = 1.0;
  in.r[0] = 0.2;     // R9: left rail head 0.2 in toward the centerline
  in.r[1] = 0.2;     // R10 (right rail) for the right-rail case
  auto src = inputSource();
  src->freeze(in, true);
  {
    Rig r(Vec3(0, 0, 16.9), Vec3(0, 0, 30));   // truck A
    r.install(new TrackSpring("t", r.a, Vec3(0, 0, -16.9), Vec3(0), TrackSpring::Direction::Vertical,
                              TrackSpring::Rail::Left, 0, kv, src));
    const ElementReport& rep = r.evaluate();
    EXPECT_NEAR(rep.deflections[0].g, -0.3, kTol);
    EXPECT_NEAR(r.force(r.a)[2], 0.3 * kv, 1e-6);                 // wheel load 31,500 lb
    EXPECT_NEAR(rep.input_power_in_lb_per_s, 0.3 * kv * 1.0, 1e-6);  // the rail pushes up
    r.set(r.a, Vec3(0), Vec3(0, 0, 0.1));                           // truck 0.1 in up
    EXPECT_NEAR(r.evaluate().deflections[0].g, -0.2, kTol);
  }
  for (auto rail : {TrackSpring::Rail::Left, TrackSpring::Rail::Right}) {
    Rig r(Vec3(0, 0, 16.9), Vec3(0, 0, 30));
    const int index = rail == TrackSpring::Rail::Left ? 0 : 1;
    r.install(new TrackSpring("tl", r.a, Vec3(0, 0, -16.9), Vec3(0), TrackSpring::Direction::Lateral, rail,
                              index, kl, src));
    const ElementReport& rep = r.evaluate();
    const double g = rail == TrackSpring::Rail::Left ? 0.2 : -0.2;   // x4 + R9, x4 - R10
    EXPECT_NEAR(rep.deflections[0].g, g, kTol);
    EXPECT_NEAR(toPaper(r.force(r.a))[0], -kl * g, 1e-6);
  }
}

// ------------------------------------------------------------------ freight, coupler

TEST(FreightCushionElement, ThreeAxesSpringDamper) {
  Rig r(Vec3(0, 0, 98.5), Vec3(0, 0, 98.5));   // car A, freight B at the attachment point
  const double kf = 200, cf = 18;
  r.install(new FreightCushion("freight", r.a, Vec3(0), r.b, kf, cf));
  r.set(r.b, Vec3(0), fromPaper(0.1, 0.2, -0.3), Vec3(0), fromPaper(0, 0, 1.0));
  const ElementReport& rep = r.evaluate();
  const Vec3 f = toPaper(r.force(r.b));
  EXPECT_NEAR(f[0], -kf * 0.1, 1e-9);
  EXPECT_NEAR(f[1], -kf * 0.2, 1e-9);
  EXPECT_NEAR(f[2], kf * 0.3 - cf * 1.0, 1e-9);
  EXPECT_NEAR(rep.potential_energy_in_lb, 0.5 * kf * (0.01 + 0.04 + 0.09), 1e-9);
  EXPECT_NEAR(rep.dissipated_power_in_lb_per_s, cf * 1.0, 1e-9);
}

TEST(CouplerElement, SpringDamperWithInput) {
  auto src = inputSource();
  RailInputs in;
  in.coupler_in = 0.25;
  in.coupler_dot_in_per_s = 2.0;
  src->freeze(in, true);
  Rig r(Vec3(0, 0, 98.5), Vec3(0, 0, 0));
  const double kc = 1000, cc = 10;
  r.install(new Coupler("coupler", r.a, Vec3(0, 0, 98.5), kc, cc, src));
  r.set(r.a, Vec3(0), Vec3(0, 1.0, 0));
  const ElementReport& rep = r.evaluate();
  EXPECT_NEAR(rep.deflections[0].g, 0.75, kTol);
  EXPECT_NEAR(rep.deflections[0].gdot, -2.0, kTol);
  EXPECT_NEAR(r.force(r.a)[1], -(kc * 0.75 - cc * 2.0), 1e-9);
  EXPECT_NEAR(rep.input_power_in_lb_per_s, (kc * 0.75 - cc * 2.0) * -2.0, 1e-9);
  EXPECT_NEAR(rep.dissipated_power_in_lb_per_s, cc * 4.0, 1e-9);
}

// ------------------------------------------------------------------ validation

template <class F>
void expectError(F make, const std::string& element, const std::string& parameter) {
  try {
    make();
    FAIL() << "no error for " << element << " " << parameter;
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("simbody element " + element), std::string::npos) << m;
    EXPECT_NE(m.find(parameter), std::string::npos) << m;
  }
}

TEST(ElementValidation, NamesTheElementAndTheParameter) {
  Rig r(Vec3(0), Vec3(0));
  auto src = inputSource();
  const PointPair pp(r.a, Vec3(0), r.b, Vec3(0), r.a, UnitVec3(0, 0, 1));
  expectError([&] { CenterPlate("cp_front", r.a, Vec3(0), r.b, Vec3(0), 7, -1, false, "l", "r"); }, "cp_front",
              "centerplate.stiffness_lb_per_in");
  expectError([&] { CenterPlate("cp_front", r.a, Vec3(0), r.b, Vec3(0), 0, 1, false, "l", "r"); }, "cp_front",
              "centerplate.radius_in");
  expectError([&] { SideBearing("sb_x", r.a, Vec3(0), r.b, Vec3(0), -0.1, 1); }, "sb_x", "gap");
  expectError([&] { SideBearing("sb_x", r.a, Vec3(0), r.b, Vec3(0), 0.1, NAN); }, "sb_x",
              "side_bearing.stiffness_lb_per_in");
  expectError([&] { SuspensionSpringGroup("g", r.b, r.a, {Vec3(0), Vec3(0), 6, 6}, 1, 0, 1, {"a", "b", "c"}); },
              "g", "suspension.travel_to_solid_in");
  expectError([&] { FrictionWedge("w", pp, FrictionWedge::Law::Coulomb, 0, 2546, 0); }, "w",
              "damping.coulomb_regularization_velocity_in_per_s");
  expectError([&] { FrictionWedge("w", pp, FrictionWedge::Law::Viscous, -1, 0, 0.1); }, "w", "damping coefficient");
  expectError([&] { LateralSuspensionSpring("lat", pp, -5); }, "lat", "suspension.lateral_stiffness_lb_per_in");
  expectError([&] { GibClearance("gib", r.b, Vec3(0), r.a, Vec3(0), GibClearance::Side::Left, -1, 1); }, "gib",
              "suspension.gib_clearance_in");
  expectError([&] { BolsterTruckAngularSpring("yaw", r.b, r.a, BolsterTruckAngularSpring::Axis::Yaw, -1); }, "yaw",
              "suspension.yaw_stiffness_in_lb_per_rad");
  expectError([&] { TrackSpring("t", r.a, Vec3(0), Vec3(0), TrackSpring::Direction::Vertical, TrackSpring::Rail::Left, 8, 1, src); },
              "t", "rail input index");
  expectError([&] { FreightCushion("freight", r.a, Vec3(0), r.b, 200, -18); }, "freight",
              "freight.cushion_damping_lb_s_per_in");
  expectError([&] { Coupler("coupler", r.a, Vec3(0), -1, 0, src); }, "coupler", "coupler.stiffness_lb_per_in");
}

// ------------------------------------------------------------------ energy consistency

/// For every element at random poses and velocities: the power of the body forces and
/// couples it applies equals -sum F (gdot - dg/dt|inputs), so that the element's V, its
/// dissipated power and its input power close the energy balance (a missing couple fails).
TEST(ElementEnergy, AppliedPowerMatchesTheDeflectionRates) {
  auto src = inputSource();
  RailInputs in;
  in.v[2] = 0.2;
  in.v_dot[2] = 0.7;
  in.r[2] = 0.1;
  in.r_dot[2] = -0.4;
  src->freeze(in, true);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  using Maker = std::function<Element*(Rig&)>;
  const std::vector<std::pair<std::string, Maker>> makers = {
      {"center plate", [](Rig& r) { return new CenterPlate("cp", r.a, Vec3(0, 237, -72.5), r.b, Vec3(0, 0, 4.5), 7, 666000, false, "l", "r"); }},
      {"side bearing", [](Rig& r) { return new SideBearing("sb", r.a, Vec3(-25, 237, -72.5), r.b, Vec3(-25, 0, 4.5), 0.0, 666000); }},
      {"spring group", [](Rig& r) { return new SuspensionSpringGroup("g", r.b, r.a, {Vec3(-39, 0, 0), Vec3(-39, 0, 9.5), 6, 6}, 10420, 0.01, 666000, {"a", "b", "c"}); }},
      {"wedge", [](Rig& r) { return new FrictionWedge("w", PointPair(r.a, Vec3(-39, 6, 9.5), r.b, Vec3(-39, 6, 0), r.a, UnitVec3(0, 0, 1)), FrictionWedge::Law::Coulomb, 0, 2546, 0.1); }},
      {"lateral", [](Rig& r) { return new LateralSuspensionSpring("lat", PointPair(r.a, Vec3(-39, 6, 9.5), r.b, Vec3(-39, 6, 0), r.matter.getGround(), paperLateral()), 4425); }},
      {"gib", [](Rig& r) { return new GibClearance("gib", r.b, Vec3(0, 0, 4.5), r.a, Vec3(0), GibClearance::Side::Left, 0.0, 1332000); }},
      {"yaw", [](Rig& r) { return new BolsterTruckAngularSpring("yaw", r.b, r.a, BolsterTruckAngularSpring::Axis::Yaw, 6730425); }},
      {"pitch", [](Rig& r) { return new BolsterTruckAngularSpring("pitch", r.b, r.a, BolsterTruckAngularSpring::Axis::Pitch, 4200000); }},
      {"track", [&src](Rig& r) { return new TrackSpring("t", r.a, Vec3(-39, 34, -16.9), Vec3(-39, 34, 0), TrackSpring::Direction::Vertical, TrackSpring::Rail::Left, 2, 105000, src); }},
      {"track lateral", [&src](Rig& r) { return new TrackSpring("tl", r.a, Vec3(-39, 34, -16.9), Vec3(-39, 34, 0), TrackSpring::Direction::Lateral, TrackSpring::Rail::Left, 2, 70000, src); }},
      {"freight", [](Rig& r) { return new FreightCushion("freight", r.a, Vec3(0, 0, 48), r.b, 200, 18); }},
  };
  for (const auto& [label, make] : makers) {
    for (int trial = 0; trial < 3; ++trial) {
      Rig r(Vec3(0, 0, 16.9), Vec3(0, 0, 21.5));
      r.install(make(r));
      auto rnd = [&](double s) { return Vec3(u(rng), u(rng), u(rng)) * s; };
      r.set(r.a, rnd(0.05), rnd(0.5), rnd(0.3), rnd(3.0));
      r.set(r.b, rnd(0.05), rnd(0.5), rnd(0.3), rnd(3.0));
      const ElementReport& rep = r.evaluate();
      double expected = 0.0;
      for (const auto& d : rep.deflections) expected -= (d.spring_force + d.damper_force) * (d.gdot - d.g_input_rate);
      EXPECT_NEAR(r.appliedPower(), expected, 1e-9 * (1.0 + std::fabs(expected))) << label << " " << trial;
    }
  }
}

/// The potential energy's rate along a motion is sum F_spring gdot (finite differences).
TEST(ElementEnergy, PotentialEnergyRateIsSpringForceTimesRate) {
  Rig r(Vec3(0, 0, 16.9), Vec3(0, 0, 21.5));
  r.install(new CenterPlate("cp", r.a, Vec3(0, 237, -72.5), r.b, Vec3(0, 0, 4.5), 7, 666000, false, "l", "r"));
  const Vec3 rot(0.01, -0.02, 0.03), tr(0.1, -0.2, 0.05), w(0.2, -0.1, 0.3), v(1.0, 2.0, -0.5);
  r.set(r.a, rot, tr, w, v);
  const ElementReport rep = r.evaluate();
  double rate = 0.0;
  for (const auto& d : rep.deflections) rate += d.spring_force * d.gdot;
  const double h = 1e-6;
  r.set(r.a, rot + h * w, tr + h * v, w, v);
  const double Vp = r.evaluate().potential_energy_in_lb;
  r.set(r.a, rot - h * w, tr - h * v, w, v);
  const double Vm = r.evaluate().potential_energy_in_lb;
  EXPECT_NEAR((Vp - Vm) / (2 * h), rate, 1e-5 * std::fabs(rate));
}

}  // namespace
}  // namespace railcar::simbody
