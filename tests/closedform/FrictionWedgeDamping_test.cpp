// The closed-form engine's friction_wedge damping (docs/damping.md): the regularized wedge
// law F_lim tanh(gdot / v_eps) with the stroke limits of the wedge geometry (constant- and
// variable-damped trucks), and the energy balance of a rocking run with it.
#include <cmath>

#include <gtest/gtest.h>

#include "closedform/ClosedFormModel.h"
#include "model/WedgeDamping.h"
#include "sim/Simulation.h"
#include "support/EnergyBalance.h"
#include "support/ShippedModels.h"

namespace railcar::closedform {
namespace {

constexpr int kZ2 = 6;   // front bolster vertical (paper q7)

TEST(ClosedFormFrictionWedge, StrokeLimitsFromTheWedgeGeometry) {
  for (TruckType type : {TruckType::ConstantDamped, TruckType::VariableDamped}) {
    auto f = test_support::loadShipped("rocking");
    f.vehicle.damping.truck_type = type;
    ClosedFormModel m(f.vehicle, f.scenario, {DampingModel::FrictionWedge});
    const Eigen::VectorXd q = m.staticEquilibrium(RailInputs{});
    const int k = m.elementIndex("susp_front_left_fwd");
    const double veps = f.vehicle.damping.coulomb_regularization_velocity_in_per_s;
    for (double v : {+0.5, -0.5}) {   // front bolster rising / falling relative to its truck
      Eigen::VectorXd qd = Eigen::VectorXd::Zero(m.numCoordinates());
      qd[kZ2] = v;
      Evaluation ev;
      m.evaluate(0.0, q, qd, ev, nullptr);
      ASSERT_NEAR(ev.gdot[k], v, 1e-9);
      const double compression = -ev.g[k];
      const StrokeForces F = type == TruckType::ConstantDamped ? constantDampedForces(f.vehicle.damping)
                                                               : variableDampedForces(f.vehicle.damping, compression);
      const double limit = v > 0 ? F.up_lb : F.down_lb;
      EXPECT_NEAR(ev.damper_force_lb[k], limit * std::tanh(v / veps), 1e-6 * limit) << int(type) << " " << v;
    }
  }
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
    // regularized like SGNFUN (slope F/v_eps), so the bound of the Coulomb test; measured
    // 2.9e-6 (constant) and 6.3e-6 (variable) of the dissipated energy at rtol 1e-9
    EXPECT_LT(balance.worst_imbalance_in_lb, 1e-5 * balance.dissipated_in_lb) << int(type);
  }
}

}  // namespace
}  // namespace railcar::closedform
