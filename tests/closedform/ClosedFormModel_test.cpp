// Physics tests of the closed-form model: static equilibrium against a hand
// calculation, the Lagrangian structure of the generated equations, symmetry,
// energy balance, the freight cushion's analytic response and the clearance
// switches.
#include "closedform/ClosedFormModel.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "core/Units.h"
#include "model/VehicleLoader.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"
#include "support/EnergyBalance.h"
#include "support/ShippedModels.h"
#include "solver/Integrators.h"

namespace railcar::closedform {
namespace {

enum Q : int {
  X1 = 0, Y1, Z1, PSI1, PHI1, ALPHA1, Z2, PSI2, PHI2, ALPHA2, Z3, PSI3, PHI3, ALPHA3,
  X4, Z4, PSI4, PHI4, ALPHA4, X5, Z5, PSI5, PHI5, ALPHA5, X6, Y6, Z6
};

using Fixture = railcar::test_support::ShippedCase;
Fixture load(const std::string& scenario_name) { return railcar::test_support::loadShipped(scenario_name); }

ClosedFormModel makeModel(const Fixture& f) {
  return ClosedFormModel(f.vehicle, f.scenario, {f.vehicle.damping.model});
}

Eigen::VectorXd zeros() { return Eigen::VectorXd::Zero(kN); }

// ------------------------------------------------------------------ static equilibrium

TEST(ClosedFormStatic, MatchesHandCalculationFromParameters) {
  Fixture f = load("bounce");  // freight at the car-body CG
  ClosedFormModel m = makeModel(f);
  const Eigen::VectorXd q = m.staticEquilibrium(RailInputs{});
  const auto& v = f.vehicle;
  // Loads in series, from the top (weights from the vehicle file, App. C-4):
  const double per_plate = 0.5 * (v.carbody.weight_lb + v.freight.weight_lb);
  const double per_truck_springs = per_plate + v.bolster.weight_lb;
  const double per_truck_track = per_truck_springs + v.truck.weight_lb;
  const double z_truck = -per_truck_track / (4 * v.track.vertical_stiffness_lb_per_in);
  const double z_bolster = z_truck - per_truck_springs / (4 * v.suspension.vertical_stiffness_lb_per_in);
  const double z_carbody = z_bolster - per_plate / (2 * v.centerplate.stiffness_lb_per_in);
  const double z_freight = z_carbody - v.freight.weight_lb / v.freight.cushion_stiffness_lb_per_in;
  EXPECT_NEAR(q[Z4], z_truck, 1e-9);
  EXPECT_NEAR(q[Z5], z_truck, 1e-9);
  EXPECT_NEAR(q[Z2], z_bolster, 1e-9);
  EXPECT_NEAR(q[Z3], z_bolster, 1e-9);
  EXPECT_NEAR(q[Z1], z_carbody, 1e-9);
  EXPECT_NEAR(q[Z6], z_freight, 1e-9);
  for (int i : {X1, Y1, PSI1, PHI1, ALPHA1, PSI2, PHI2, ALPHA2, X4, PSI4, X6, Y6})
    EXPECT_NEAR(q[i], 0.0, 1e-12) << "coordinate " << i;
  // hand numbers for the record (docs/model.md): truck -0.2655, bolster -2.7661, body -2.8435 in
  EXPECT_NEAR(z_truck, -0.26554, 1e-5);
  EXPECT_NEAR(z_carbody, -2.84352, 1e-5);
}

TEST(ClosedFormStatic, ResidualIsZeroAndAccelerationsVanish) {
  for (const char* name : {"rocking", "bounce"}) {
    Fixture f = load(name);
    ClosedFormModel m = makeModel(f);
    const RailInputs start = m.railInputs(0.0);   // rocking: the rails under the car at t = 0
    const Eigen::VectorXd q = m.staticEquilibrium(start);
    Evaluation ev;
    m.evaluate(0.0, q, zeros(), ev, &start);
    const Eigen::Matrix<double, kN, 1> Q = m.generalizedForces(ev);
    EXPECT_LT(Q.lpNorm<Eigen::Infinity>(), 1e-9 * f.vehicle.carbody.weight_lb) << name;
    EXPECT_LT(ev.qdd.lpNorm<Eigen::Infinity>(), 1e-8) << name;
  }
}

TEST(ClosedFormStatic, SideBearingClearanceIsTheStaticGap) {
  Fixture f = load("bounce");
  ClosedFormModel m = makeModel(f);
  const Eigen::VectorXd q = m.staticEquilibrium(RailInputs{});
  Evaluation ev;
  const RailInputs level{};
  m.evaluate(0.0, q, zeros(), ev, &level);
  for (const char* sb : {"sb_front_left", "sb_front_right", "sb_rear_left", "sb_rear_right"})
    EXPECT_NEAR(ev.g[m.elementIndex(sb)], f.vehicle.side_bearing.static_clearance_in, 1e-12) << sb;
}

// ------------------------------------------------------------------ Lagrangian structure

/// The generated velocity terms must be d/dt(dE/dqd) - dE/dq - M qdd of the generated
/// E = 1/2 qd^T M(q) qd, checked by finite differences at random states (an audit of
/// the code generator independent of sympy).
TEST(ClosedFormLagrange, VelocityTermsMatchFiniteDifferencesOfKineticEnergy) {
  Fixture f = load("rocking");
  for (const ClosedFormVariant variant : {ClosedFormVariant::Paper, ClosedFormVariant::Corrected}) {
  SCOPED_TRACE(variantName(variant));
  ClosedFormModel m(f.vehicle, f.scenario, {f.vehicle.damping.model, variant});
  const generated::Equations& eq =
      variant == ClosedFormVariant::Paper ? generated::kPaperEquations : generated::kCorrectedEquations;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(kN), qd(kN), qdd(kN);
    for (int i = 0; i < kN; ++i) {
      q[i] = 0.2 * U(rng);     // large angles on purpose: all the trigonometry is exercised
      qd[i] = 2.0 * U(rng);
      qdd[i] = 5.0 * U(rng);
    }
    auto momentum = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
      return Eigen::VectorXd(m.massMatrix(qq) * vv);
    };
    auto energy = [&](const Eigen::VectorXd& qq) { return 0.5 * qd.dot(m.massMatrix(qq) * qd); };
    const double h = 1e-5;
    const Eigen::VectorXd dp_dt =
        (momentum(q + h * qd + 0.5 * h * h * qdd, qd + h * qdd) -
         momentum(q - h * qd + 0.5 * h * h * qdd, qd - h * qdd)) / (2 * h);
    Eigen::VectorXd dE_dq(kN);
    for (int j = 0; j < kN; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      dE_dq[j] = (energy(qp) - energy(qm)) / (2 * h);
    }
    Eigen::Matrix<double, kN, 1> c;
    generated::Trigonometry T;
    generated::trigonometry(q.data(), T);
    eq.velocityTerms(q.data(), qd.data(), T, m.symbols(), c.data());
    const Eigen::VectorXd lhs = dp_dt - dE_dq;
    const Eigen::VectorXd rhs = m.massMatrix(q) * qdd + c;
    EXPECT_LT((lhs - rhs).lpNorm<Eigen::Infinity>(), 1e-6 * rhs.lpNorm<Eigen::Infinity>())
        << "trial " << trial;
  }
  }
}

TEST(ClosedFormLagrange, MassMatrixIsSymmetricPositiveDefinite) {
  Fixture f = load("rocking");
  ClosedFormModel m = makeModel(f);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(kN);
    for (int i = 0; i < kN; ++i) q[i] = U(rng);
    const Eigen::Matrix<double, kN, kN> M = m.massMatrix(q);
    EXPECT_LT((M - M.transpose()).norm(), 1e-9 * M.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kN, kN>> es(M);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  }
}

// ------------------------------------------------------------------ symmetry

TEST(ClosedFormSymmetry, BounceOnSymmetricCarGivesNoRollYawOrLateralMotion) {
  Fixture f = load("bounce");   // in-phase joints, no lateral input, freight at the CG
  ClosedFormModel m = makeModel(f);
  const RunResult r = simulate(m, f.scenario, IntegratorOptions{});
  for (const char* c : {"carbody_lateral_in", "carbody_roll_deg", "carbody_yaw_deg",
                        "bolster_front_roll_deg", "bolster_rear_yaw_deg", "truck_front_lateral_in",
                        "truck_rear_roll_deg", "truck_front_yaw_deg", "freight_lateral_in",
                        "bolster_front_lateral_lb", "carbody_front_roof_lateral_accel_g"}) {
    double worst = 0.0;
    for (double x : r.series.column(c)) worst = std::max(worst, std::fabs(x));
    EXPECT_LT(worst, 1e-9) << c;
  }
  // ... while the vertical motion is large: bumps of 1.5 in
  double bounce = 0.0;
  for (double x : r.series.column("carbody_vertical_in")) bounce = std::max(bounce, std::fabs(x - r.series.column("carbody_vertical_in")[0]));
  EXPECT_GT(bounce, 0.5);
  // left and right loads are identical
  const auto& wl = r.series.column("wheels_front_left_lb");
  const auto& wr = r.series.column("wheels_front_right_lb");
  for (std::size_t i = 0; i < wl.size(); ++i) EXPECT_NEAR(wl[i], wr[i], 1e-6);
}

// ------------------------------------------------------------------ energy

using test_support::maxAbs;

/// Undamped, clearances open, no inputs, started from a perturbed equilibrium:
/// E + V is constant.
TEST(ClosedFormEnergy, ConservedWithoutDampingAndWithClearancesOpen) {
  Fixture f = load("rocking");
  f.vehicle.damping.wedge_friction_force_lb = 0.0;          // no wedge damping
  f.vehicle.freight.cushion_damping_lb_s_per_in = 0.0;
  f.vehicle.side_bearing.static_clearance_in = 10.0;          // clearances never close
  f.vehicle.suspension.gib_clearance_in = 10.0;
  f.vehicle.suspension.travel_to_solid_in = 20.0;
  f.scenario.track = TrackSpec{};   // smooth track
  f.scenario.duration_s = 3.0;
  ClosedFormModel m = makeModel(f);
  const Eigen::VectorXd q0 = m.staticEquilibrium(RailInputs{});
  Eigen::VectorXd y = m.stateAtRest(q0);
  // kick: roll, lateral, bounce, pitch and yaw velocities, freight velocity
  y[kN + X1] = 2.0;
  y[kN + Z1] = 1.0;
  y[kN + PSI1] = 0.05;
  y[kN + PHI1] = 0.005;
  y[kN + ALPHA1] = 0.005;
  y[kN + Z6] = 3.0;
  y[kN + PSI4] = 0.1;
  solver::OutputGrid grid{0.0, f.scenario.duration_s, 0.01};
  std::vector<double> total, ch;
  const auto& names = m.channelNames();
  const auto iE = std::find(names.begin(), names.end(), "energy_kinetic_in_lb") - names.begin();
  solver::AdaptiveOptions ao;
  ao.relative_tolerance = 1e-10;
  ao.absolute_tolerance = 1e-12;
  double kinetic0 = 0.0;
  solver::integrateDopri5(
      [&](double t, const Eigen::VectorXd& yy, Eigen::VectorXd& yd) { m.derivative(t, yy, yd); }, y,
      grid, ao, {}, [&](double t, const Eigen::VectorXd& yy) {
        m.channels(t, yy, ch);
        if (total.empty()) kinetic0 = ch[iE];
        total.push_back(ch[iE] + ch[iE + 1]);
      });
  ASSERT_GT(kinetic0, 1000.0);
  double drift = 0.0;
  for (double e : total) drift = std::max(drift, std::fabs(e - total.front()));
  EXPECT_LT(drift, 1e-7 * kinetic0) << "energy drift " << drift << " in*lb of " << kinetic0;
}

/// Rocking run with damping, clearances (side bearings, gibs, bottoming) and rail
/// inputs: stored + dissipated - input work stays at its initial value.
TEST(ClosedFormEnergy, StoredPlusDissipatedBalancesInputWorkInRocking) {
  for (const char* damping : {"viscous", "coulomb"}) {
    Fixture f = load("rocking");
    f.vehicle.damping.model = std::string(damping) == "coulomb" ? DampingModel::Coulomb : DampingModel::Viscous;
    f.scenario.duration_s = 10.0;
    ClosedFormModel m = makeModel(f);
    IntegratorOptions io;
    io.relative_tolerance = 1e-9;
    io.absolute_tolerance = 1e-11;
    const RunResult r = simulate(m, f.scenario, io);
    const auto balance = test_support::energyBalance(r.series);
    const double worst = balance.worst_imbalance_in_lb, scale = balance.dissipated_in_lb;
    ASSERT_GT(scale, 1e4) << damping;   // a lot is dissipated: the balance is not trivial
    // The imbalance is the integration error of the energy states. The regularized
    // Coulomb law (slope F0/v_eps = 25,000 lb s/in) is stiff, so its run carries a few
    // 1e-6 of the dissipated energy at rtol 1e-9; a missing or wrong force term gives
    // imbalances of the order of the dissipated energy itself.
    const double bound = std::string(damping) == "coulomb" ? 1e-5 : 1e-6;
    EXPECT_LT(worst, bound * scale) << damping << ": imbalance " << worst << " of dissipated " << scale;
    // and clearances did engage in this run (the switched springs are in the balance)
    double engaged = 0.0;
    for (const char* s : {"sidebearing_front_left_closed", "sidebearing_front_right_closed",
                          "gib_front_left_closed", "gib_front_right_closed", "spring_front_left_solid",
                          "spring_front_right_solid"})
      engaged = std::max(engaged, maxAbs(r.series.column(s)));
    EXPECT_EQ(engaged, 1.0) << damping;
  }
}

// ------------------------------------------------------------------ freight cushion

/// The freight on its cushion (KF, CF, m6) responds to an initial velocity as the
/// analytic damped oscillator; the car body, 1400 times heavier, barely moves. With
/// the paper's CF = 18 lb s/in the cushion is overdamped (zeta = 1.02); an
/// underdamped cushion checks frequency and decay.
TEST(ClosedFormFreight, CushionAloneMatchesAnalyticResponse) {
  for (double cf : {2.0, 18.0}) {
    Fixture f = load("bounce");
    f.vehicle.freight.cushion_damping_lb_s_per_in = cf;
    f.scenario.track = TrackSpec{};   // smooth track
    f.scenario.duration_s = 1.5;
    ClosedFormModel m = makeModel(f);
    const Eigen::VectorXd q0 = m.staticEquilibrium(RailInputs{});
    Eigen::VectorXd y = m.stateAtRest(q0);
    const double v0 = 10.0;   // in/s, vertical
    y[kN + Z6] = v0;
    const double mass = f.vehicle.freightMass();
    const double k = f.vehicle.freight.cushion_stiffness_lb_per_in;
    const double wn = std::sqrt(k / mass);
    const double zeta = cf / (2.0 * std::sqrt(k * mass));
    auto analytic = [&](double t) {
      if (zeta < 1.0) {
        const double wd = wn * std::sqrt(1 - zeta * zeta);
        return v0 / wd * std::exp(-zeta * wn * t) * std::sin(wd * t);
      }
      const double s = wn * std::sqrt(zeta * zeta - 1);   // overdamped
      return v0 / s * std::exp(-zeta * wn * t) * std::sinh(s * t);
    };
    double worst = 0.0, peak = 0.0;
    solver::AdaptiveOptions ao;
    ao.relative_tolerance = 1e-10;
    ao.absolute_tolerance = 1e-12;
    solver::integrateDopri5(
        [&](double t, const Eigen::VectorXd& yy, Eigen::VectorXd& yd) { m.derivative(t, yy, yd); }, y,
        solver::OutputGrid{0.0, 1.5, 0.001}, ao, {}, [&](double t, const Eigen::VectorXd& yy) {
          const double rel = (yy[Z6] - yy[Z1]) - (q0[Z6] - q0[Z1]);   // cushion deflection
          worst = std::max(worst, std::fabs(rel - analytic(t)));
          peak = std::max(peak, std::fabs(analytic(t)));
        });
    // Tolerance: the cushion's base is the car body (m1 = 1373 m6) on its own suspension,
    // which moves by O(m6/m1) of the freight and shifts the phase by that much per cycle
    // (5 cycles here). A 1% error in frequency would give ~30% of the peak, a 10% error
    // in damping ~10%.
    EXPECT_LT(worst, 5e-3 * peak) << "CF = " << cf << ", zeta = " << zeta;
  }
}

// ------------------------------------------------------------------ coupler input

/// The longitudinal coupler (section 3.5; q2 equation m1 y1'' + KC (y1 - ys) + CC (y1' - ys') = 0)
/// driven by ys = A sin(w t) from rest: the car body follows the undamped single-DOF solution
/// y1 = A/(1 - r^2) (sin w t - r sin wn t), r = w/wn (the freight, 1/1373 of the mass, rides along).
TEST(ClosedFormCoupler, CarBodyFollowsTheForcedOscillatorSolution) {
  Fixture f = load("bounce");
  f.vehicle.coupler.stiffness_lb_per_in = 50000.0;
  f.scenario.track = TrackSpec{};   // smooth track
  f.scenario.coupler.amplitude_in = 0.5;
  f.scenario.coupler.frequency_hz = 0.8;
  ClosedFormModel m = makeModel(f);
  const Eigen::VectorXd q0 = m.staticEquilibrium(RailInputs{});
  const double m1 = f.vehicle.carbodyMass() + f.vehicle.freightMass();
  const double wn = std::sqrt(f.vehicle.coupler.stiffness_lb_per_in / m1);
  const double w = 2 * M_PI * f.scenario.coupler.frequency_hz, r = w / wn;
  const double A = f.scenario.coupler.amplitude_in;
  double worst = 0.0;
  solver::AdaptiveOptions ao;
  ao.relative_tolerance = 1e-10;
  ao.absolute_tolerance = 1e-12;
  solver::integrateDopri5(
      [&](double t, const Eigen::VectorXd& yy, Eigen::VectorXd& yd) { m.derivative(t, yy, yd); },
      m.stateAtRest(q0), solver::OutputGrid{0.0, 4.0, 0.01}, ao, {},
      [&](double t, const Eigen::VectorXd& yy) {
        const double exact = A / (1 - r * r) * (std::sin(w * t) - r * std::sin(wn * t));
        worst = std::max(worst, std::fabs(yy[Y1] - exact));
      });
  // tolerance: the freight on its cushion is not rigidly attached (m6/m1 = 7e-4)
  EXPECT_LT(worst, 2e-3 * A / std::fabs(1 - r * r)) << "r = " << r;
}

// ------------------------------------------------------------------ contact laws

/// docs/model.md choice 18: the paper's center plates and wheels are two-sided springs;
/// compression-only contacts let the plate separate and the wheel lift instead of pulling.
TEST(ClosedFormContact, CompressionOnlyPlatesAndWheelsCarryNoTension) {
  for (bool compression_only : {false, true}) {
    Fixture f = load("bounce");
    const ContactLaw law = compression_only ? ContactLaw::CompressionOnly : ContactLaw::TwoSided;
    f.vehicle.centerplate.contact = law;
    f.vehicle.track.wheel_contact = law;
    ClosedFormModel m = makeModel(f);
    Eigen::VectorXd q = m.staticEquilibrium(RailInputs{});
    q[Z1] += 1.0;    // car body lifted 1 in: the plates would be in tension
    q[Z4] += 1.0;    // front truck lifted 1 in: its wheels would be in tension
    Evaluation ev;
    const RailInputs level{};
    m.evaluate(0.0, q, zeros(), ev, &level);
    for (const char* e : {"cp_front_left", "cp_rear_right", "track_front_lead_left", "track_front_trail_right"}) {
      const int k = m.elementIndex(e);
      ASSERT_GT(ev.g[k], 0.0) << e;   // extended
      if (compression_only) {
        EXPECT_FALSE(ev.engaged[k]) << e;
        EXPECT_EQ(ev.spring_force_lb[k], 0.0) << e;
      } else {
        EXPECT_NEAR(ev.spring_force_lb[k], m.elements()[k].stiffness_lb_per_in * ev.g[k], 1e-6) << e;
      }
    }
    // the rear truck stays on its rails either way
    EXPECT_LT(ev.spring_force_lb[m.elementIndex("track_rear_lead_left")], 0.0);
  }
}

// ------------------------------------------------------------------ clearance switches

struct SwitchCase {
  const char* element;
  const char* channel;
  int coordinate;
  /// the physical gap (in) at coordinate value x, from the paper's geometry, written
  /// out by hand for the constructed state (all other coordinates at equilibrium)
  std::function<double(const Fixture&, const Eigen::VectorXd& q0, double x)> gap;
};

TEST(ClosedFormSwitches, EachEngagesExactlyWhenItsGapCloses) {
  Fixture f = load("bounce");
  ClosedFormModel m = makeModel(f);
  const Eigen::VectorXd q0 = m.staticEquilibrium(RailInputs{});
  const auto& v = f.vehicle;
  const double g1 = v.side_bearing.lateral_offset_in, h2 = v.bolster.spring_lateral_offset_in;
  const double clr = v.side_bearing.static_clearance_in, gib = v.suspension.gib_clearance_in;
  const double TL = v.suspension.travel_to_solid_in;
  auto compression = [&](const Eigen::VectorXd& q0, int zb, int zt) { return -(q0[zb] - q0[zt]); };
  // side bearings: the bolster rolls by psi (angle about y) under a level car body; the
  // bearing at +g1 (left) closes when the bolster's left side rises by the clearance
  const std::vector<SwitchCase> cases = {
      {"sb_front_left", "sidebearing_front_left_closed", PSI2,
       [&](const Fixture&, const Eigen::VectorXd&, double x) { return clr + g1 * std::sin(x); }},
      {"sb_front_right", "sidebearing_front_right_closed", PSI2,
       [&](const Fixture&, const Eigen::VectorXd&, double x) { return clr - g1 * std::sin(x); }},
      {"sb_rear_left", "sidebearing_rear_left_closed", PSI3,
       [&](const Fixture&, const Eigen::VectorXd&, double x) { return clr + g1 * std::sin(x); }},
      {"sb_rear_right", "sidebearing_rear_right_closed", PSI3,
       [&](const Fixture&, const Eigen::VectorXd&, double x) { return clr - g1 * std::sin(x); }},
      // gibs: the front truck moves laterally by x under the bolster (bolster follows the body)
      {"gib_front_left", "gib_front_left_closed", X4,
       [&](const Fixture&, const Eigen::VectorXd&, double x) { return gib + x; }},
      {"gib_front_right", "gib_front_right_closed", X4,
       [&](const Fixture&, const Eigen::VectorXd&, double x) { return gib - x; }},
      {"gib_rear_left", "gib_rear_left_closed", X5,
       [&](const Fixture&, const Eigen::VectorXd&, double x) { return gib + x; }},
      {"gib_rear_right", "gib_rear_right_closed", X5,
       [&](const Fixture&, const Eigen::VectorXd&, double x) { return gib - x; }},
      // bottoming: the truck rolls by psi under the bolster; a positive roll lowers the
      // truck's left spring seat (+h2) by h2 sin(psi), so the left group extends and the
      // right group compresses by that much
      {"bottom_front_left", "spring_front_left_solid", PSI4,
       [&](const Fixture&, const Eigen::VectorXd& q, double x) { return TL - compression(q, Z2, Z4) + h2 * std::sin(x); }},
      {"bottom_front_right", "spring_front_right_solid", PSI4,
       [&](const Fixture&, const Eigen::VectorXd& q, double x) { return TL - compression(q, Z2, Z4) - h2 * std::sin(x); }},
      {"bottom_rear_left", "spring_rear_left_solid", PSI5,
       [&](const Fixture&, const Eigen::VectorXd& q, double x) { return TL - compression(q, Z3, Z5) + h2 * std::sin(x); }},
      {"bottom_rear_right", "spring_rear_right_solid", PSI5,
       [&](const Fixture&, const Eigen::VectorXd& q, double x) { return TL - compression(q, Z3, Z5) - h2 * std::sin(x); }},
  };
  const auto& names = m.channelNames();
  for (const SwitchCase& c : cases) {
    // find x where the hand gap is zero (bisection on the hand formula, not the model)
    auto gap = [&](double x) { return c.gap(f, q0, x); };
    double lo = -1.0, hi = 1.0;
    ASSERT_LT(gap(lo) * gap(hi), 0.0) << c.element;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (gap(lo) * gap(mid) <= 0.0 ? hi : lo) = mid;
    }
    const double x0 = 0.5 * (lo + hi);
    const int k = m.elementIndex(c.element);
    const auto ich = std::find(names.begin(), names.end(), c.channel) - names.begin();
    for (double dx : {-1e-7, 1e-7}) {
      Eigen::VectorXd q = q0;
      q[c.coordinate] = x0 + dx;
      Evaluation ev;
      const RailInputs level{};
      m.evaluate(0.0, q, zeros(), ev, &level);
      const bool closed = gap(x0 + dx) < 0.0;
      EXPECT_NEAR(ev.g[k], gap(x0 + dx), 1e-9) << c.element << ": model gap differs from hand gap";
      EXPECT_EQ(ev.engaged[k], closed) << c.element << " at gap " << gap(x0 + dx);
      // the force is k * gap while closed and exactly zero while open (continuous at contact)
      const double k_e = m.elements()[k].stiffness_lb_per_in;
      EXPECT_NEAR(ev.spring_force_lb[k], closed ? k_e * gap(x0 + dx) : 0.0, 1e-6) << c.element;
      std::vector<double> ch;
      m.channels(0.0, m.stateAtRest(q), ch);
      EXPECT_EQ(ch[ich], closed ? 1.0 : 0.0) << c.channel;
      // no other switch of this kind changed
      for (const SwitchCase& other : cases)
        if (other.element != c.element && std::string(other.element).substr(0, 3) == std::string(c.element).substr(0, 3))
          EXPECT_FALSE(ev.engaged[m.elementIndex(other.element)]) << other.element << " while testing " << c.element;
    }
  }
}

}  // namespace
}  // namespace railcar::closedform
