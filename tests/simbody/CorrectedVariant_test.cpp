// The corrected closed-form variant against the Simbody model it was derived from
// (docs/crosscheck.md): the same static equilibria and, in a small-amplitude rocking run,
// the same time histories to a small fraction of each channel's peak-to-peak, where the
// paper's variant differs by tens of percent.
#include <gtest/gtest.h>

#include "analysis/Compare.h"
#include "closedform/ClosedFormModel.h"
#include "simbody/SimbodyModel.h"
#include "sim/Simulation.h"
#include "support/ShippedModels.h"

namespace railcar::simbody {
namespace {

closedform::ClosedFormModel corrected(const test_support::ShippedCase& f) {
  return closedform::ClosedFormModel(f.vehicle, f.scenario,
                                     {f.vehicle.damping.model, ClosedFormVariant::Corrected});
}

TEST(CorrectedVariant, StaticEquilibriaAgreeWithSimbody) {
  auto f = test_support::loadShipped("rocking");   // freight on the roof
  SimbodyModel sb(f.vehicle, f.scenario, {f.vehicle.damping.model});
  auto cf = corrected(f);
  // level track: only vertical coordinates move; both are exact there
  const Eigen::VectorXd qs = sb.staticEquilibrium(RailInputs{}), qc = cf.staticEquilibrium(RailInputs{});
  EXPECT_LT((qs - qc).lpNorm<Eigen::Infinity>(), 1e-6);
  // on the rocking track at t = 0 (right rails up to 0.75 in) the car leans by 0.5 deg:
  // the corrected variant carries the second-order kinematics, so the lean agrees to
  // second order (the paper's variant leans 0.39 deg against Simbody's 0.52 deg)
  const RailInputs start = sb.railInputs(0.0);
  const Eigen::VectorXd ts = sb.staticEquilibrium(start), tc = cf.staticEquilibrium(start);
  constexpr int kRollPsi1 = 3;   // q4 = psi1 (docs/model.md coordinates)
  EXPECT_NEAR(tc[kRollPsi1], ts[kRollPsi1], 0.01 * std::fabs(ts[kRollPsi1])) << "roll psi1, rad";
  EXPECT_LT((ts - tc).lpNorm<Eigen::Infinity>(), 1e-3);
}

TEST(CorrectedVariant, SmallAmplitudeRockingRunAgreesWithSimbody) {
  auto f = test_support::loadShipped("rocking");
  f.scenario.speed_mph = 50.0;   // far above the 17-mph resonance: 1.7 deg roll p-p
  f.scenario.duration_s = 3.0;
  SimbodyModel sb(f.vehicle, f.scenario, {f.vehicle.damping.model});
  auto cf = corrected(f);
  closedform::ClosedFormModel paper(f.vehicle, f.scenario, {f.vehicle.damping.model});
  const IntegratorOptions io;
  const RunResult rs = simulate(sb, f.scenario, io), rc = simulate(cf, f.scenario, io),
                  rp = simulate(paper, f.scenario, io);
  const analysis::Comparison c = analysis::compareSeries(rc.series, rs.series, "corrected", "simbody");
  const analysis::Comparison p = analysis::compareSeries(rp.series, rs.series, "paper", "simbody");
  auto of = [](const analysis::Comparison& x, const std::string& ch) {
    for (const auto& d : x.channels)
      if (d.channel == ch) return d.max_abs_diff_over_pp;
    throw std::runtime_error("no channel " + ch);
  };
  // bounds about twice the measured max |diff| / p-p: roll 2e-4, lateral 2e-4, freight lateral
  // 5e-4, center plate 1.1e-2, wheels 2.4e-3, bolster lateral 2.5e-2 (a gib closes in one run only)
  for (const char* ch : {"carbody_roll_deg", "carbody_lateral_in", "freight_lateral_accel_g"}) {
    EXPECT_LT(of(c, ch), 1e-3) << ch;
    EXPECT_GT(of(p, ch), 0.1) << ch << " (paper variant)";   // measured 0.33, 0.39, 0.18
  }
  EXPECT_LT(of(c, "centerplate_front_lb"), 2.5e-2);
  EXPECT_LT(of(c, "wheels_front_left_lb"), 5e-3);
  EXPECT_LT(of(c, "bolster_front_lateral_lb"), 5e-2);
}

}  // namespace
}  // namespace railcar::simbody
