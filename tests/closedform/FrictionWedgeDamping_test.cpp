// The closed-form engine's friction_wedge damping (docs/damping.md D7): the stick-slip bristle law
// of model/StickSlipFriction.h with one state per wedge (closedform/WedgeStates.h), the Simbody
// engine's law, limits and state layout: the wedge force at a bristle deflection (constant- and
// variable-damped limits), true stick of a bolster kicked below the limit, slip at the limit, and
// the energy balance of a rocking run.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "closedform/ClosedFormModel.h"
#include "model/WedgeDamping.h"
#include "sim/Simulation.h"
#include "solver/Integrators.h"
#include "support/EnergyBalance.h"
#include "support/ShippedModels.h"

namespace railcar::closedform {
namespace {

constexpr int kZ2 = 6;          // front bolster vertical (paper q7)
constexpr int kZ0 = 2 * kN + 2; // the first bristle deflection in y

TEST(ClosedFormFrictionWedge, StateLayoutIsTheSimbodyEngines) {
  auto f = test_support::loadShipped("rocking");
  ClosedFormModel m(f.vehicle, f.scenario, {DampingModel::FrictionWedge});
  EXPECT_EQ(m.stateSize(), 2 * kN + 2 + 16);   // 8 vertical + 8 lateral wedges, as SimbodyModel
  ASSERT_EQ(m.wedges().count(), 16);
  // Simbody's order: per end, side, fwd/aft the vertical wedge, then the lateral one
  EXPECT_EQ(m.elements()[m.wedges().element(0)].name, "susp_front_left_fwd");
  EXPECT_EQ(m.elements()[m.wedges().element(1)].name, "lat_front_fwd");
  EXPECT_EQ(m.elements()[m.wedges().element(2)].name, "susp_front_left_aft");
  EXPECT_EQ(m.elements()[m.wedges().element(15)].name, "lat_rear_aft");
  ClosedFormModel viscous(f.vehicle, f.scenario, {DampingModel::Viscous});
  EXPECT_EQ(viscous.stateSize(), 2 * kN + 2);
  EXPECT_EQ(viscous.numWitnesses() + 2 * 16, m.numWitnesses());
}

TEST(ClosedFormFrictionWedge, WedgeForceAtTheBristleDeflection) {
  for (TruckType type : {TruckType::ConstantDamped, TruckType::VariableDamped}) {
    auto f = test_support::loadShipped("rocking");
    f.vehicle.damping.truck_type = type;
    const auto& d = f.vehicle.damping;
    ClosedFormModel m(f.vehicle, f.scenario, {DampingModel::FrictionWedge});
    const Eigen::VectorXd q = m.staticEquilibrium(RailInputs{});
    const int k = m.elementIndex("susp_front_left_fwd");   // wedge 0
    for (double v : {+0.5, -0.5}) {   // front bolster rising / falling relative to its truck
      Eigen::VectorXd qd = Eigen::VectorXd::Zero(kN);
      qd[kZ2] = v;
      Evaluation ev;
      m.evaluate(0.0, q, qd, ev);
      ASSERT_NEAR(ev.gdot[k], v, 1e-9);
      const StrokeForces F = type == TruckType::ConstantDamped ? constantDampedForces(d)
                                                               : variableDampedForces(d, -ev.g[k]);
      const double limit = v > 0 ? F.up_lb : F.down_lb, zss = limit / d.stick_slip_stiffness_lb_per_in;
      std::vector<double> z(16, 0.0);
      // stuck at half the limit, loading: all the motion is the bristle's, F = k_b z + c_b v
      z[0] = std::copysign(0.5 * zss, v);
      m.evaluate(0.0, q, qd, ev, nullptr, z.data());
      EXPECT_EQ(ev.zdot[0], v);
      EXPECT_NEAR(ev.damper_force_lb[k], d.stick_slip_stiffness_lb_per_in * z[0] + d.stick_slip_damping_lb_s_per_in * v,
                  1e-9 * limit);
      // at the slip deflection, loading: the limit of the wedge geometry, z_ss held
      z[0] = std::copysign(zss, v);
      m.evaluate(0.0, q, qd, ev, nullptr, z.data());
      EXPECT_NEAR(ev.damper_force_lb[k], std::copysign(limit, v), 1e-9 * limit) << int(type) << " " << v;
      EXPECT_NEAR(ev.zdot[0], 0.0, 1e-9);
      // unloaded bristles (the static state): only c_b v
      m.evaluate(0.0, q, qd, ev);
      EXPECT_NEAR(ev.damper_force_lb[k], d.stick_slip_damping_lb_s_per_in * v, 1e-9);
    }
  }
}

/// The car standing on level track (inputs frozen at zero), its front bolster given the upward
/// velocity v0 at the static equilibrium: the states every `dt_s` for `duration_s`.
std::vector<Eigen::VectorXd> kickFrontBolster(const ClosedFormModel& m, double v0, double duration_s,
                                              double dt_s = 1e-3) {
  const RailInputs level{};
  Eigen::VectorXd y0 = m.stateAtRest(const_cast<ClosedFormModel&>(m).staticEquilibrium(level));
  y0[kN + kZ2] = v0;
  const solver::OdeFunction f = [&](double, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
    Evaluation ev;
    m.evaluate(0.0, y.head(kN), y.segment(kN, kN), ev, &level, y.data() + kZ0);
    ydot.setZero(y.size());
    ydot.head(kN) = ev.qd;
    ydot.segment(kN, kN) = ev.qdd;
    for (int i = 0; i < m.wedges().count(); ++i) ydot[kZ0 + i] = ev.zdot[i];
  };
  solver::AdaptiveOptions o;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  std::vector<Eigen::VectorXd> out;
  solver::integrateDopri5(f, y0, {0.0, duration_s, dt_s}, o, {},
                          [&](double, const Eigen::VectorXd& y) { out.push_back(y); });
  return out;
}

/// Below beta F_lim the wedges stick: a bolster kicked at 2 in/s rings on its bristles and its
/// springs, and every vertical wedge's motion is its bristle's elastic deflection, z - (g - g0) = 0
/// (the regularized law of before crept at 0.147 in/s under 90% of its limit).
TEST(ClosedFormFrictionWedge, KickedBolsterSticksBelowTheLimit) {
  auto f = test_support::loadShipped("rocking");
  ClosedFormModel m(f.vehicle, f.scenario, {DampingModel::FrictionWedge});
  const auto ys = kickFrontBolster(m, 2.0, 0.3);
  const StrokeForces F = constantDampedForces(f.vehicle.damping);
  const double beta = f.vehicle.damping.stick_slip_breakaway_fraction;
  Evaluation ev0, ev;
  m.evaluate(0.0, ys[0].head(kN), ys[0].segment(kN, kN), ev0, nullptr, ys[0].data() + kZ0);
  double worst_creep = 0.0, peak_force = 0.0;
  for (const Eigen::VectorXd& y : ys) {
    m.evaluate(0.0, y.head(kN), y.segment(kN, kN), ev, nullptr, y.data() + kZ0);
    for (int i = 0; i < 16; i += 2) {   // the vertical wedges
      const int k = m.wedges().element(i);
      worst_creep = std::max(worst_creep, std::fabs(y[kZ0 + i] - (ev.g[k] - ev0.g[k])));
      peak_force = std::max(peak_force, std::fabs(ev.damper_force_lb[k]));
      // the bristle force stays below beta times the limit of its direction
      EXPECT_LT(f.vehicle.damping.stick_slip_stiffness_lb_per_in * std::fabs(y[kZ0 + i]),
                beta * (y[kZ0 + i] >= 0 ? F.up_lb : F.down_lb));
    }
  }
  EXPECT_GT(peak_force, 100.0);        // the wedges were loaded
  EXPECT_LT(worst_creep, 1e-9);        // in: no slip at all
}

/// At the limit the wedges slip: a bolster kicked at 40 in/s slides on its wedges at the limit
/// force (within 1% while the bristle is at z_ss) and keeps a permanent set g - g0 - z.
TEST(ClosedFormFrictionWedge, KickedBolsterSlipsAtTheLimit) {
  auto f = test_support::loadShipped("rocking");
  ClosedFormModel m(f.vehicle, f.scenario, {DampingModel::FrictionWedge});
  const auto ys = kickFrontBolster(m, 40.0, 0.3, 1e-5);
  const StrokeForces F = constantDampedForces(f.vehicle.damping);
  const double kb = f.vehicle.damping.stick_slip_stiffness_lb_per_in;
  const int k = m.elementIndex("susp_front_left_fwd");   // wedge 0
  Evaluation ev0, ev;
  m.evaluate(0.0, ys[0].head(kN), ys[0].segment(kN, kN), ev0, nullptr, ys[0].data() + kZ0);
  int sliding = 0;
  for (const Eigen::VectorXd& y : ys) {
    m.evaluate(0.0, y.head(kN), y.segment(kN, kN), ev, nullptr, y.data() + kZ0);
    const double z = y[kZ0], limit = z >= 0 ? F.up_lb : F.down_lb;
    if (kb * std::fabs(z) > 0.999 * limit && z * ev.gdot[k] > 0.0) {   // loading at z_ss: sliding
      ++sliding;
      EXPECT_NEAR(std::fabs(ev.damper_force_lb[k]), limit, 0.01 * limit) << z << " " << ev.gdot[k];
    }
  }
  EXPECT_GT(sliding, 50);   // samples 10 us apart
  const Eigen::VectorXd& y = ys.back();
  m.evaluate(0.0, y.head(kN), y.segment(kN, kN), ev, nullptr, y.data() + kZ0);
  EXPECT_GT(std::fabs(ev.g[k] - ev0.g[k] - y[kZ0]), 1e-3);   // in: slid
}

TEST(ClosedFormFrictionWedge, EnergyBalanceHoldsInRocking) {
  for (TruckType type : {TruckType::ConstantDamped, TruckType::VariableDamped}) {
    auto f = test_support::loadShipped("rocking");
    f.vehicle.damping.truck_type = type;
    f.scenario.duration_s = 3.0;
    ClosedFormModel m(f.vehicle, f.scenario, {DampingModel::FrictionWedge});
    IntegratorOptions io;
    io.relative_tolerance = 1e-9;
    io.absolute_tolerance = 1e-11;
    const RunResult r = simulate(m, f.scenario, io);
    const auto balance = test_support::energyBalance(r.series);
    ASSERT_GT(balance.dissipated_in_lb, 1e3) << int(type);
    // stored (bristles included) + dissipated - input work: measured 2.0e-8 (constant) and 9.5e-8
    // (variable) of the dissipated energy at rtol 1e-9 (the regularized law of before: 2.9e-6 and
    // 6.3e-6); a wrong force or power term gives O(1)
    EXPECT_LT(balance.worst_imbalance_in_lb, 1e-6 * balance.dissipated_in_lb)
        << int(type) << ": " << balance.worst_imbalance_in_lb / balance.dissipated_in_lb;
  }
}

/// The stick-slip switches are witnesses located only on request (IntegratorOptions::
/// locate_stick_slip, docs/numerics.md "Event location"): with it the run ends steps at many more
/// switches, and every channel's peaks stay within 0.1% of the run without it.
TEST(ClosedFormFrictionWedge, StickSlipSwitchesAreLocatedOnRequest) {
  auto f = test_support::loadShipped("rocking");
  f.scenario.duration_s = 2.0;
  ClosedFormModel m(f.vehicle, f.scenario, {DampingModel::FrictionWedge});
  ASSERT_EQ(m.numStickSlipWitnesses(), 2 * 16);
  IntegratorOptions io;
  io.relative_tolerance = 1e-7;
  io.absolute_tolerance = 1e-9;
  const RunResult off = simulate(m, f.scenario, io);
  io.locate_stick_slip = true;
  const RunResult on = simulate(m, f.scenario, io);
  EXPECT_GT(on.events, off.events + 50) << off.events;
  for (const std::string& ch : m.channelNames()) {
    const auto& a = off.series.column(ch);
    const auto& b = on.series.column(ch);
    const double scale = test_support::maxAbs(a);
    if (scale < 1e-6) continue;
    const auto [alo, ahi] = std::minmax_element(a.begin(), a.end());
    const auto [blo, bhi] = std::minmax_element(b.begin(), b.end());
    EXPECT_NEAR(*ahi, *bhi, 1e-3 * scale) << ch;
    EXPECT_NEAR(*alo, *blo, 1e-3 * scale) << ch;
  }
}

}  // namespace
}  // namespace railcar::closedform
