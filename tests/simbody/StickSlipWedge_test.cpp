// The stick-slip friction wedge (src/simbody/forces/StickSlipWedge.h, docs/damping.md) alone,
// integrated by Simbody with its Z state: a slowly loaded wedge sticks below its limit (no
// relative motion beyond the bristle's elastic deflection, no drift under a held load) and
// slides at its limit, with different limits up and down; in harmonic motion it dissipates
// per cycle what the equivalent viscous damper of C-1's energy balance dissipates.
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "closedform/ClosedFormModel.h"
#include "core/Units.h"
#include "model/WedgeDamping.h"
#include "sim/Simulation.h"
#include "simbody/SimbodyModel.h"
#include "support/EnergyBalance.h"
#include "simbody/forces/StickSlipWedge.h"
#include "support/ShippedModels.h"

namespace railcar::simbody {
namespace {

using namespace SimTK;

/// A time-dependent vertical force on one body.
class RampForce : public Force::Custom::Implementation {
 public:
  RampForce(const MobilizedBody& body, std::function<double(double)> f) : body_(body), f_(std::move(f)) {}
  void calcForce(const State& s, Vector_<SpatialVec>& forces, Vector_<Vec3>&, Vector&) const override {
    forces[body_.getMobilizedBodyIndex()][1][2] += f_(s.getTime());
  }
  Real calcPotentialEnergy(const State&) const override { return 0.0; }

 private:
  MobilizedBody body_;
  std::function<double(double)> f_;
};

/// A bolster (1150 lb, C-4) sliding vertically on ground (the side frame), one wedge between.
struct WedgeRig {
  MultibodySystem sys;
  SimbodyMatterSubsystem matter{sys};
  GeneralForceSubsystem forces{sys};
  MobilizedBody::Slider bolster;
  StickSlipWedge* wedge = nullptr;
  State s;
  static constexpr double kMass = 1150.0 / 386.4;

  WedgeRig(const StickSlipLaw& law, const StickSlipWedge::Limits& limits, double free_offset_in = 0.0) {
    const Rotation x_to_z(-Pi / 2, YAxis);
    bolster = MobilizedBody::Slider(matter.updGround(), Transform(x_to_z), Body::Rigid(MassProperties(kMass, Vec3(0), Inertia(1.0))),
                                    Transform(x_to_z));
    wedge = new StickSlipWedge("wedge", PointPair(matter.updGround(), Vec3(0), bolster, Vec3(0), matter.updGround(),
                                                  UnitVec3(0, 0, 1)),
                               forces, law, limits);
    Force::Custom(forces, wedge);
    sys.realizeTopology();
    s = sys.getDefaultState();
    // the free length sits `free_offset_in` above q = 0 (so q = 0 is a compression of it)
    bolster.setOneQ(s, 0, free_offset_in);
    sys.realize(s, Stage::Position);
    wedge->setFreeConfiguration(s);
    bolster.setOneQ(s, 0, 0.0);
  }
  double x(const State& st) const { return bolster.getOneQ(st, 0); }
};

StickSlipLaw shippedLaw() {
  const DampingParameters d = test_support::loadShipped("rocking").vehicle.damping;
  return {d.stick_slip_stiffness_lb_per_in, d.stick_slip_damping_lb_s_per_in, d.stick_slip_breakaway_fraction};
}
StrokeForces shippedConstantForces() {
  return constantDampedForces(test_support::loadShipped("rocking").vehicle.damping);
}

/// Ramps a force to 0.9 of the limit in 10 s, then holds it: x at 11 s and 15 s.
TEST(StickSlipWedge, SlowlyLoadedWedgeSticksBelowTheLimit) {
  const StrokeForces F = shippedConstantForces();
  const StickSlipLaw law = shippedLaw();
  for (double sign : {+1.0, -1.0}) {
    const double limit = sign > 0 ? F.up_lb : F.down_lb, target = sign * 0.9 * limit;
    WedgeRig rig(law, {F.up_lb, F.down_lb, 0, 0});
    auto* f = new RampForce(rig.bolster, [target](double t) { return target * std::min(t / 10.0, 1.0); });
    Force::Custom(rig.forces, f);
    rig.sys.realizeTopology();
    State s0 = rig.sys.getDefaultState();
    rig.bolster.setOneQ(s0, 0, 0.0);
    RungeKuttaMersonIntegrator integ(rig.sys);
    integ.setAccuracy(1e-9);
    TimeStepper ts(rig.sys, integ);
    ts.initialize(s0);
    // (during the ramp c_b v offsets x by c_b (F/10 s) / k_b^2 = 7e-6 in; it settles in 0.1 s)
    ts.stepTo(11.0);
    const double x10 = rig.x(ts.getState()), z10 = rig.wedge->z(ts.getState());
    ts.stepTo(15.0);
    const double x15 = rig.x(ts.getState()), z15 = rig.wedge->z(ts.getState());
    // all the relative motion is the bristle's elastic deflection: no slip (x == z) and no drift
    EXPECT_NEAR(x10, target / law.stiffness_lb_per_in, 1e-3 * std::fabs(target) / law.stiffness_lb_per_in) << sign;
    EXPECT_NEAR(x10 - z10, 0.0, 1e-9) << sign;
    EXPECT_NEAR(x15 - z15, 0.0, 1e-9) << sign;
    EXPECT_NEAR(x15 - x10, 0.0, 1e-9) << sign;
    rig.sys.realize(ts.getState(), Stage::Dynamics);
    EXPECT_NEAR(rig.wedge->last().deflections[0].damper_force, target, 1e-4 * std::fabs(target)) << sign;
  }
}

/// Ramps a force past the limit: the bolster holds until the limit, then slides with the
/// wedge force at the limit (upstroke 3769 lb, downstroke 1323 lb: the geometry's asymmetry).
TEST(StickSlipWedge, SlipsAtTheLimitForceDifferentUpAndDown) {
  const StrokeForces F = shippedConstantForces();
  const StickSlipLaw law = shippedLaw();
  for (double sign : {+1.0, -1.0}) {
    const double limit = sign > 0 ? F.up_lb : F.down_lb;
    WedgeRig rig(law, {F.up_lb, F.down_lb, 0, 0});
    const double rate = sign * 0.12 * limit;   // lb/s: reaches 1.1 limit at 9.17 s
    Force::Custom(rig.forces, new RampForce(rig.bolster, [rate](double t) { return rate * t; }));
    rig.sys.realizeTopology();
    State s0 = rig.sys.getDefaultState();
    RungeKuttaMersonIntegrator integ(rig.sys);
    integ.setAccuracy(1e-9);
    TimeStepper ts(rig.sys, integ);
    ts.initialize(s0);
    // at 0.94 of the limit: still stuck
    ts.stepTo(0.94 / 0.12);
    EXPECT_NEAR(rig.x(ts.getState()) - rig.wedge->z(ts.getState()), 0.0, 1e-9) << sign;
    // past the limit: sliding, with the wedge force at the limit (no chatter: one sign)
    const double zss = limit / law.stiffness_lb_per_in;
    int samples = 0;
    for (double t = 1.0 / 0.12; t <= 1.1 / 0.12; t += 0.01) {
      ts.stepTo(t);
      const State& st = ts.getState();
      rig.sys.realize(st, Stage::Dynamics);
      const double slip = std::fabs(rig.x(st) - rig.wedge->z(st));
      if (slip < 5 * zss) continue;
      ++samples;
      EXPECT_NEAR(rig.wedge->last().deflections[0].damper_force, sign * limit, 0.01 * limit) << sign << " t " << t;
    }
    EXPECT_GT(samples, 3) << sign;
    EXPECT_GT(std::fabs(rig.x(ts.getState())), 50 * zss) << sign;   // it did slide
  }
}

/// The wedge alone in x = A sin(omega t): the energy of one cycle, the loop integral of F dx,
/// equals pi A^2 omega C with C = 2 (F_up + F_down) / (pi omega A), the equivalent viscous
/// coefficient (C-1's energy balance); constant-damped and variable-damped wedges.
TEST(StickSlipWedge, HarmonicCycleEnergyEqualsTheEquivalentViscousDampers) {
  auto shipped = test_support::loadShipped("rocking");
  VehicleParameters& v = shipped.vehicle;
  const StickSlipLaw law = shippedLaw();
  const double A = 3.0, f_hz = 1.0, omega = 2 * units::kPi * f_hz;
  for (TruckType type : {TruckType::ConstantDamped, TruckType::VariableDamped}) {
    v.damping.truck_type = type;
    StickSlipWedge::Limits lim;
    double offset = 0.0;   // the motion is about the static compression c_s (variable-damped)
    if (type == TruckType::ConstantDamped) {
      const StrokeForces F = constantDampedForces(v.damping);
      lim = {F.up_lb, F.down_lb, 0, 0};
    } else {
      const StrokeFactors k = wedgeStrokeFactors(v.damping);
      lim = {0, 0, k.up * wedgeSpringRate_lb_per_in(v.damping), k.down * wedgeSpringRate_lb_per_in(v.damping)};
      offset = staticSpringCompression_in(v);
    }
    WedgeRig rig(law, lim, offset);
    Motion::Sinusoid(rig.bolster, Motion::Position, A, omega, 0.0);
    rig.sys.realizeTopology();
    State s0 = rig.sys.getDefaultState();
    RungeKuttaMersonIntegrator integ(rig.sys);
    integ.setAccuracy(1e-8);
    TimeStepper ts(rig.sys, integ);
    ts.initialize(s0);
    ts.stepTo(1.0 / f_hz);   // one cycle to reach the periodic state
    double E = 0.0, F_prev = 0.0, x_prev = 0.0;
    const int n = 4000;
    for (int i = 0; i <= n; ++i) {
      ts.stepTo((1.0 + double(i) / n) / f_hz);
      const State& st = ts.getState();
      rig.sys.realize(st, Stage::Dynamics);
      const double F = rig.wedge->last().deflections[0].damper_force, x = rig.wedge->last().deflections[0].g;
      if (i > 0) E += 0.5 * (F + F_prev) * (x - x_prev);
      F_prev = F;
      x_prev = x;
    }
    const double C = equivalentViscous_lb_s_per_in(cycleWedgeForces(v, A), f_hz, A);
    const double E_viscous = units::kPi * A * A * omega * C;
    // the bristle's pre-slip (z_ss = F/k_b, 0.04 in of 3 in) takes about 1% of the loop:
    // measured E / E_viscous = 0.993 (constant-damped) and 0.991 (variable-damped)
    EXPECT_NEAR(E / E_viscous, 1.0, 0.02) << int(type) << ": E " << E << " viscous " << E_viscous;
    EXPECT_LT(E, E_viscous);
    if (type == TruckType::ConstantDamped) EXPECT_NEAR(C * f_hz, 172.0, 0.05);
  }
}

/// The whole car with stick-slip wedges (constant- and variable-damped): stored (bristles
/// included) + dissipated - input work stays at its initial value, and the Z states are
/// carried by the engine's state y.
TEST(StickSlipWedgeModel, EnergyBalanceHoldsInRocking) {
  for (TruckType type : {TruckType::ConstantDamped, TruckType::VariableDamped}) {
    auto f = test_support::loadShipped("rocking");
    f.vehicle.damping.truck_type = type;
    f.scenario.speed_mph = 18.0;
    f.scenario.duration_s = 1.0;
    SimbodyModel m(f.vehicle, f.scenario, {DampingModel::FrictionWedge});
    EXPECT_EQ(m.stateSize(), 2 * m.numCoordinates() + 2 + 16);   // 8 vertical + 8 lateral wedges
    IntegratorOptions io;
    io.relative_tolerance = 1e-9;
    io.absolute_tolerance = 1e-11;
    const RunResult r = simulate(m, f.scenario, io);
    const auto balance = test_support::energyBalance(r.series);
    const double worst = balance.worst_imbalance_in_lb, scale = balance.dissipated_in_lb;
    ASSERT_GT(scale, 1e3) << int(type);
    // measured 7.9e-6 (constant) and 7.5e-6 (variable) of the dissipated energy at rtol 1e-9:
    // integration error of the energy states; a wrong force or power term gives O(1)
    EXPECT_LT(worst, 4e-5 * scale) << int(type) << ": imbalance " << worst << " of dissipated " << scale;
  }
}

/// The two engines with the same stick-slip law (the closed form's bristle states since issue 16,
/// docs/damping.md D7): a short rocking run's peak-to-peak values agree between Simbody and the
/// closed form's corrected variant (the paper variant differs at first order where preloads act
/// through geometry, for every damping model: centre plate and wheels 12-16% here, as with
/// Coulomb wedges, docs/crosscheck.md). Measured ratios simbody / corrected: roll 0.9993, lateral
/// 0.9993, centre plate 1.0019, wheels 0.9978, bolster lateral 0.972, freight lateral 0.9953; the
/// Coulomb wedges' 0.9991-1.0008 (bolster lateral 0.993). Bounds about twice those: a regression
/// guard, set from the measurement. The bolster lateral gap is one brief gib contact that starts
/// 4 ms earlier in the closed form (the trucks' lateral positions differ by 1% before it), the same
/// at rtol 1e-8 (docs/damping.md D7 "The engines' bolster lateral gap").
TEST(StickSlipWedgeModel, ClosedFormAndSimbodyAgreeInShortRocking) {
  auto f = test_support::loadShipped("rocking");
  f.scenario.duration_s = 4.0;
  SimbodyModel sb(f.vehicle, f.scenario, {DampingModel::FrictionWedge});
  closedform::ClosedFormModel cf(f.vehicle, f.scenario, {DampingModel::FrictionWedge, ClosedFormVariant::Corrected});
  ASSERT_EQ(sb.stateSize(), cf.stateSize());
  const IntegratorOptions io;
  const RunResult rs = simulate(sb, f.scenario, io);
  const RunResult rc = simulate(cf, f.scenario, io);
  auto peakToPeak = [](const std::vector<double>& x) {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    return *hi - *lo;
  };
  const std::vector<std::pair<const char*, double>> bounds = {
      {"carbody_roll_deg", 0.01},      {"carbody_lateral_in", 0.01},       {"centerplate_front_lb", 0.01},
      {"wheels_front_left_lb", 0.01},  {"bolster_front_lateral_lb", 0.06}, {"freight_lateral_accel_g", 0.01}};
  for (const auto& [ch, bound] : bounds) {
    const double ps = peakToPeak(rs.series.column(ch)), pc = peakToPeak(rc.series.column(ch));
    ASSERT_GT(pc, 0.0) << ch;
    EXPECT_NEAR(ps / pc, 1.0, bound) << ch << ": simbody " << ps << ", closed form " << pc;
  }
}

}  // namespace
}  // namespace railcar::simbody
