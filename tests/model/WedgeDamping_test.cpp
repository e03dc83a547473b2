// The friction wedge's free body and its equivalent viscous coefficient (App. C-1,
// docs/damping.md): C-1's numbers are reproduced from its free body, the element's stroke
// factors satisfy the shoe's equilibrium, and the energy balance gives C = 172/f.
#include <cmath>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "core/Units.h"
#include "model/StickSlipFriction.h"
#include "model/WedgeDamping.h"
#include "support/ShippedModels.h"

namespace railcar {
namespace {

constexpr double kDeg = units::kPi / 180.0;

DampingParameters shippedDamping() { return test_support::loadShipped("rocking").vehicle.damping; }

TEST(WedgeFreeBody, C1UpstrokeReproducesThePapersForces) {
  // C-1: mu1 = 0.5, mu2 = 0.37, theta = 35 deg, P = 3220 lb -> N1 = 2730, N2 = 1452 lb,
  // F1 cos(theta) = 1118 lb, F2 = 537 lb, F_u = 1655 lb, F = 1655/0.65 = 2546 lb
  const ShoeForces f = c1UpstrokeShoeForces(3220, 35, 0.5, 0.37);
  EXPECT_NEAR(f.slope_normal_lb, 2730, 2.0);
  EXPECT_NEAR(f.column_normal_lb, 1452, 1.0);
  EXPECT_NEAR(f.slope_friction_lb * std::cos(35 * kDeg), 1118, 1.0);
  EXPECT_NEAR(f.column_friction_lb, 537, 1.0);
  // the equations it solves: eqs (2) and (3)
  const double c = std::cos(35 * kDeg), s = std::sin(35 * kDeg);
  EXPECT_NEAR(f.slope_normal_lb * c - f.slope_friction_lb * s - f.column_normal_lb, 0.0, 1e-9);
  EXPECT_NEAR(3220 - f.column_friction_lb - f.slope_normal_lb * s - f.slope_friction_lb * c, 0.0, 1e-9);
  const DampingParameters d = shippedDamping();
  EXPECT_NEAR(c1UpstrokeFrictionForce_lb(d), 1655, 0.5);
  EXPECT_NEAR(c1CycleFrictionForce_lb(d), 2546, 0.5);
  // the shipped file types C-1's printed value; `c1_free_body` computes it (BadVehicle.FrictionWedge)
  EXPECT_NEAR(d.wedge_friction_force_lb, c1CycleFrictionForce_lb(d), 0.5);
}

TEST(WedgeFreeBody, NaiveDownstrokeSelfLocks) {
  // Mirroring C-1's upstroke (both frictions opposing the shoe's motion on the downstroke):
  // P = N1 [sin(theta)(1 - mu1 mu2) - (mu1 + mu2) cos(theta)], whose bracket is negative:
  // no positive N1 carries P, the shoe would lock (docs/damping.md "Wedge free body").
  const double c = std::cos(35 * kDeg), s = std::sin(35 * kDeg);
  EXPECT_LT(s * (1 - 0.5 * 0.37) - (0.5 + 0.37) * c, 0.0);
  EXPECT_NEAR(s * (1 - 0.5 * 0.37) - (0.5 + 0.37) * c, -0.245, 0.001);
}

/// The element's stroke factors: with the slope friction opposing the slip that the column
/// friction drives (upstroke: up the slope on the shoe; downstroke: down the slope), the shoe
/// is in equilibrium, and the factor is its column friction per unit spring force.
TEST(WedgeFreeBody, StrokeFactorsSatisfyTheShoeEquilibrium) {
  const double th = 35 * kDeg, c = std::cos(th), s = std::sin(th), mu1 = 0.5, mu2 = 0.37, P = 1.0;
  const StrokeFactors k = wedgeStrokeFactors(35, mu1, mu2);
  for (int stroke : {+1, -1}) {   // +1: bolster rising relative to the side frame
    const double kappa = stroke > 0 ? k.up : k.down;
    const double N2 = kappa * P / mu2;                       // column normal force
    const double sigma = stroke > 0 ? -1.0 : 1.0;             // slope friction along -t (down-slope) = +1
    const double N1 = N2 / (c - sigma * mu1 * s);             // sum Fx = 0
    // sum Fy = 0: P - stroke mu2 N2 - N1 sin - sigma mu1 N1 cos = 0
    EXPECT_NEAR(P - stroke * mu2 * N2 - N1 * s - sigma * mu1 * N1 * c, 0.0, 1e-12) << stroke;
    EXPECT_GT(N1, 0.0);
    EXPECT_GT(N2, 0.0);
  }
  EXPECT_NEAR(k.up, 0.7139, 1e-4);
  EXPECT_NEAR(k.down, 0.2505, 1e-4);
  // the geometry makes the strokes differ: the upstroke takes 74% of the cycle (C-1: 65%)
  EXPECT_NEAR(k.up / (k.up + k.down), 0.740, 0.001);
}

TEST(WedgeFreeBody, SelfLockingGeometryIsRejected) {
  EXPECT_THROW(wedgeStrokeFactors(10, 0.5, 0.1), Error);    // upstroke denominator < 0
  EXPECT_THROW(wedgeStrokeFactors(70, 0.5, 0.37), Error);   // cos < mu1 sin: leaves the column
  EXPECT_NO_THROW(wedgeStrokeFactors(35, 0.5, 0.37));
}

TEST(WedgeFreeBody, NoFrictionGivesTheSymmetricSplitNotZeroOverZero) {
  // issue 15: both coefficients 0 made kappa_u / (kappa_u + kappa_d) = 0/0, a NaN friction limit
  auto v = test_support::loadShipped("rocking").vehicle;
  v.damping.slope_friction_coefficient = 0.0;
  v.damping.column_friction_coefficient = 0.0;
  const StrokeFactors k = wedgeStrokeFactors(v.damping);
  EXPECT_EQ(k.up, 0.0);
  EXPECT_EQ(k.down, 0.0);
  EXPECT_EQ(upstrokeShare(k), 0.5);
  v.damping.truck_type = TruckType::ConstantDamped;
  const StrokeForces constant = constantDampedForces(v.damping);
  EXPECT_DOUBLE_EQ(constant.up_lb, v.damping.wedge_friction_force_lb);   // the paper's symmetric F
  EXPECT_DOUBLE_EQ(constant.down_lb, v.damping.wedge_friction_force_lb);
  v.damping.truck_type = TruckType::VariableDamped;
  const WedgeElementLimits limits = wedgeElementLimits(v);   // no column friction: no friction at all
  EXPECT_EQ(limits.vertical_per_in.up_lb, 0.0);
  EXPECT_EQ(limits.vertical_per_in.down_lb, 0.0);
  EXPECT_EQ(limits.lateral_lb, 0.0);
}

TEST(TruckTypes, ConstantDampedKeepsC1sCycleForceVariableFollowsTheSpring) {
  DampingParameters d = shippedDamping();
  const StrokeFactors k = wedgeStrokeFactors(d);
  const StrokeForces cst = constantDampedForces(d);
  EXPECT_NEAR(cst.mean(), d.wedge_friction_force_lb, 1e-9);
  EXPECT_NEAR(cst.up_lb / cst.down_lb, k.up / k.down, 1e-12);
  EXPECT_NEAR(cst.up_lb, 3769, 1.0);
  EXPECT_NEAR(cst.down_lb, 1323, 1.0);
  // variable: P = 3220 lb at 2.29 in (C-1), proportional to the compression, none when extended
  const StrokeForces at_c1 = variableDampedForces(d, 2.29);
  EXPECT_NEAR(at_c1.up_lb, k.up * 3220, 1e-9);
  EXPECT_NEAR(at_c1.down_lb, k.down * 3220, 1e-9);
  EXPECT_NEAR(variableDampedForces(d, 1.145).up_lb, 0.5 * at_c1.up_lb, 1e-9);
  EXPECT_EQ(variableDampedForces(d, -0.5).up_lb, 0.0);
}

TEST(EquivalentViscous, ReproducesC1s172OverF) {
  auto shipped = test_support::loadShipped("rocking");
  VehicleParameters& v = shipped.vehicle;
  ASSERT_EQ(v.damping.truck_type, TruckType::ConstantDamped);
  for (double f : {0.5, 0.658, 1.0, 2.256}) {
    v.damping.equivalent_frequency_hz = f;
    EXPECT_NEAR(wedgeEquivalentViscous_lb_s_per_in(v, 17.5) * f, 172.0, 0.05) << f;
    EXPECT_NEAR(equivalentViscous_lb_s_per_in(cycleWedgeForces(v, 3.0), f, 3.0) * f, 172.0, 0.05) << f;
  }
  // f = V/RL at 17.5 mph: 0.658 Hz, C = 261.3 lb s/in (docs/model.md choice 11)
  v.damping.equivalent_frequency_hz = 0.0;
  EXPECT_NEAR(wedgeEquivalentViscous_lb_s_per_in(v, 17.5), 261.3, 0.1);
  // variable-damped, A = 3 in > the static compression c_s = 2.50 in: the friction vanishes
  // over the part of the stroke past the free length, I = (c_s + A)^2 / 2
  v.damping.truck_type = TruckType::VariableDamped;
  const double cs = staticSpringCompression_in(v);
  EXPECT_NEAR(cs, 2.5006, 1e-4);
  const StrokeFactors k = wedgeStrokeFactors(v.damping);
  const double E = (k.up + k.down) * (3220 / 2.29) * 0.5 * (cs + 3.0) * (cs + 3.0);
  EXPECT_NEAR(equivalentViscous_lb_s_per_in(cycleWedgeForces(v, 3.0), 1.0, 3.0),
              E / (units::kPi * 3.0 * 3.0 * 2.0 * units::kPi), 1e-9);
  // A below c_s: E = 2 A c_s (kappa_u + kappa_d) P/deflection, the static limits' cycle
  EXPECT_NEAR(cycleWedgeForces(v, 1.0).up_lb, staticWedgeForces(v).up_lb, 1e-9);
}

/// The stick-slip law by itself: elastic below beta F_lim (zdot = v), sliding at the limit,
/// and following a limit that falls under the bristle's force.
TEST(StickSlipLaw, ElasticBelowTheLimitSlidingAtIt) {
  const StickSlipLaw law{1e5, 0.0, 0.95};
  const double F = 2000, zss = F / 1e5;
  EXPECT_EQ(law.evaluate(0.9 * zss, 1.0, F, 0).zdot, 1.0);     // stick: all the motion is elastic
  EXPECT_EQ(law.evaluate(0.9 * zss, -1.0, F, 0).zdot, -1.0);   // unloading is elastic
  EXPECT_NEAR(law.evaluate(zss * (1 - 1e-12), 1.0, F, 0).zdot, 0.0, 1e-9);   // slip: z stays at z_ss
  EXPECT_EQ(law.evaluate(0.3 * zss, 0.0, F, 0).zdot, 0.0);     // no motion, no drift
  // a slow motion through 10 z_ss: the force approaches F_lim from below and stays there
  double z = 0.0;
  const double h = 1e-6;
  for (double x = 0.0; x < 0.2; x += h) z += h * law.evaluate(z, 1.0, F, 0).zdot;
  EXPECT_NEAR(law.evaluate(z, 1.0, F, 0).force_lb, F, 1e-3 * F);
  EXPECT_LE(law.evaluate(z, 1.0, F, 0).force_lb, F * (1 + 1e-12));
  // the limit halves (a variable-damped spring unloading): the force follows it at once
  const StickSlipLaw::Result r = law.evaluate(zss, 1.0, 0.5 * F, 0);
  EXPECT_DOUBLE_EQ(r.force_lb, 0.5 * F);
  EXPECT_LT(r.zdot, 0.0);                                      // the excess relaxes
  EXPECT_GE(law.evaluate(0.5 * zss, 1.0, F, 0).dissipated_power_in_lb_per_s, 0.0);
}

}  // namespace
/// The law's branch switches as witnesses (docs/numerics.md "Event location"): w[0] >= 0 exactly
/// on the loading slip branch (alpha > 0), w[1] >= 0 exactly on the limit branch, at the up and
/// the down limit; no loading branch without a limit.
TEST(StickSlipLaw, WitnessesChangeSignWhereTheBranchesChange) {
  const StickSlipLaw law{1e5, 200.0, 0.95};
  const StickSlipLimits L{3000.0, 1000.0, 0.0, 0.0};
  for (double sgn : {1.0, -1.0}) {   // z >= 0: the up limit; z < 0: the down one
    const double zss = (sgn > 0 ? 3000.0 : 1000.0) / 1e5;
    double w[StickSlipLaw::kNumWitnesses];
    auto at = [&](double a, double v) { law.witnesses(sgn * a, 0.0, sgn * v, L, w); };
    at(0.94 * zss, 1.0);   // stick, loading
    EXPECT_LT(w[0], 0.0);
    EXPECT_LT(w[1], 0.0);
    EXPECT_EQ(law.alpha(0.94 * zss, true, zss), 0.0);
    at(0.96 * zss, 1.0);   // loading past beta z_ss: the slip branch
    EXPECT_GE(w[0], 0.0);
    EXPECT_GT(law.alpha(0.96 * zss, true, zss), 0.0);
    at(0.96 * zss, -1.0);  // the same deflection unloading: elastic again
    EXPECT_LT(w[0], 0.0);
    at(1.01 * zss, 1.0);   // past z_ss: the limit branch
    EXPECT_GE(w[1], 0.0);
    at(0.99 * zss, 1.0);
    EXPECT_LT(w[1], 0.0);
  }
  // no limit (a variable-damped spring past its free length): no slip branch to enter
  double w[StickSlipLaw::kNumWitnesses];
  law.witnesses(1e-3, 0.5, 1.0, StickSlipLimits{0.0, 0.0, 1000.0, 1000.0}, w);
  EXPECT_EQ(w[0], -1.0);
  EXPECT_GE(w[1], 0.0);
}

}  // namespace railcar
