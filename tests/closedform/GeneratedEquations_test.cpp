// The generated closed-form functions that never form the element Jacobian J = dg/dq (issue 16):
// deflectionRates (gdot = J qd + dg/du ud), elementForces (Q = -J^T F) and carbodyPoints
// (a = J qdd + (dJ/dt) qd), each checked against central differences of the generated positions
// (deflections, carbody positions) at random large-angle states, for both variants. A wrong
// coefficient of one coordinate in any element fails them.
#include <array>
#include <random>

#include <gtest/gtest.h>

#include "closedform/ClosedFormModel.h"
#include "support/ShippedModels.h"

namespace railcar::closedform {
namespace {

using generated::kNumInputs;
using generated::kNumPoints;
using Vec = std::array<double, kN>;
using Inputs = std::array<double, kNumInputs>;

struct Generated {
  const generated::Equations& eq;
  const generated::PaperSymbols& p;
  std::array<double, kNE> g(const Vec& q, const Inputs& u) const {
    generated::Trigonometry T;
    generated::trigonometry(q.data(), T);
    std::array<double, kNE> out;
    eq.deflections(q.data(), u.data(), T, p, out.data());
    return out;
  }
  std::array<double, kNumPoints> position(const Vec& q) const {
    generated::Trigonometry T;
    generated::trigonometry(q.data(), T);
    std::array<double, kNumPoints> pos, acc;
    const Vec zero{};
    eq.carbodyPoints(q.data(), zero.data(), zero.data(), T, p, pos.data(), acc.data());
    return pos;
  }
};

Vec along(const Vec& q, const Vec& v, double h) {
  Vec out;
  for (int i = 0; i < kN; ++i) out[i] = q[i] + h * v[i];
  return out;
}

class GeneratedEquations : public ::testing::TestWithParam<ClosedFormVariant> {};

TEST_P(GeneratedEquations, RatesForcesAndAccelerationsAreTheDerivativesOfThePositions) {
  const auto f = test_support::loadShipped("rocking");
  const ClosedFormModel m(f.vehicle, f.scenario, {f.vehicle.damping.model, GetParam()});
  const Generated gen{GetParam() == ClosedFormVariant::Paper ? generated::kPaperEquations
                                                             : generated::kCorrectedEquations,
                      m.symbols()};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double h = 1e-5;
  for (int trial = 0; trial < 4; ++trial) {
    SCOPED_TRACE(trial);
    Vec q, qd, qdd;
    Inputs u, ud;
    for (int i = 0; i < kN; ++i) {
      q[i] = 0.2 * U(rng);   // large angles: every trigonometric term is exercised
      qd[i] = 2.0 * U(rng);
      qdd[i] = 5.0 * U(rng);
    }
    for (int i = 0; i < kNumInputs; ++i) {
      u[i] = 0.5 * U(rng);
      ud[i] = 3.0 * U(rng);
    }
    std::array<double, kNE> F;
    for (double& x : F) x = 1e4 * U(rng);
    generated::Trigonometry T;
    generated::trigonometry(q.data(), T);

    // gdot = dg/dt along (q + t qd, u + t ud); g_input_rate = the same with qd = 0
    std::array<double, kNE> gdot, g_rate;
    gen.eq.deflectionRates(q.data(), qd.data(), ud.data(), T, gen.p, gdot.data(), g_rate.data());
    Inputs up, um;
    for (int i = 0; i < kNumInputs; ++i) {
      up[i] = u[i] + h * ud[i];
      um[i] = u[i] - h * ud[i];
    }
    const auto gp = gen.g(along(q, qd, h), up), gm = gen.g(along(q, qd, -h), um);
    const auto gpu = gen.g(q, up), gmu = gen.g(q, um);
    for (int k = 0; k < kNE; ++k) {
      SCOPED_TRACE(generated::kElementNames[k]);
      EXPECT_NEAR(gdot[k], (gp[k] - gm[k]) / (2 * h), 1e-6 * (1.0 + std::abs(gdot[k])));
      EXPECT_NEAR(g_rate[k], (gpu[k] - gmu[k]) / (2 * h), 1e-6 * (1.0 + std::abs(g_rate[k])));
    }

    // Q_j = -d/dq_j sum_e F_e g_e
    Vec Q;
    gen.eq.elementForces(q.data(), T, gen.p, F.data(), Q.data());
    for (int j = 0; j < kN; ++j) {
      Vec e{};
      e[j] = 1.0;
      const auto a = gen.g(along(q, e, h), u), b = gen.g(along(q, e, -h), u);
      double work = 0.0;
      for (int k = 0; k < kNE; ++k) work += F[k] * (a[k] - b[k]) / (2 * h);
      EXPECT_NEAR(Q[j], -work, 1e-6 * (1e4 + std::abs(Q[j]))) << "coordinate " << j;
    }

    // a = d2/dt2 position along q(t) = q + t qd + t^2/2 qdd
    std::array<double, kNumPoints> pos, acc;
    gen.eq.carbodyPoints(q.data(), qd.data(), qdd.data(), T, gen.p, pos.data(), acc.data());
    const double hp = 1e-4;
    Vec qp, qm;
    for (int i = 0; i < kN; ++i) {
      qp[i] = q[i] + hp * qd[i] + 0.5 * hp * hp * qdd[i];
      qm[i] = q[i] - hp * qd[i] + 0.5 * hp * hp * qdd[i];
    }
    const auto pp = gen.position(qp), pm = gen.position(qm), p0 = gen.position(q);
    for (int k = 0; k < kNumPoints; ++k) {
      SCOPED_TRACE(generated::kPointNames[k]);
      EXPECT_NEAR(pos[k], p0[k], 0.0);
      EXPECT_NEAR(acc[k], (pp[k] - 2 * p0[k] + pm[k]) / (hp * hp), 1e-4 * (1.0 + std::abs(acc[k])));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, GeneratedEquations,
                         ::testing::Values(ClosedFormVariant::Paper, ClosedFormVariant::Corrected),
                         [](const auto& info) {
                           return std::string(info.param == ClosedFormVariant::Paper ? "Paper" : "Corrected");
                         });

}  // namespace
}  // namespace railcar::closedform
