// The acceleration audit: an engine against itself agrees exactly; the Simbody engine
// against the paper's closed-form equations shows the documented first-order differences
// (docs/crosscheck.md), attributed to the preloaded elements, and none where the paper's
// kinematics are exact to first order.
#include "analysis/Audit.h"

#include <gtest/gtest.h>

#include "engines/EngineRegistry.h"
#include "sim/Simulation.h"
#include "support/ShippedModels.h"
#include "support/TempFiles.h"

namespace railcar::analysis {
namespace {

const DofAudit& dof(const AuditResult& r, const std::string& name) {
  for (const auto& d : r.per_dof)
    if (d.dof == name) return d;
  throw std::runtime_error("no dof " + name);
}

TEST(Audit, AnEngineAgainstItselfAgreesExactly) {
  auto c = test_support::loadShipped("bounce");
  auto a = makeEngine("closedform", c.vehicle, c.scenario);
  auto b = makeEngine("closedform", c.vehicle, c.scenario);
  const AuditResult r = runAudit(*a, *b, AuditOptions{5, 1e-6, 3});
  EXPECT_EQ(r.max_rel_diff, 0.0);
  ASSERT_EQ(r.per_dof.size(), 27u);
  EXPECT_EQ(r.per_dof[3].dof, "carbody_roll");
}

TEST(Audit, SimbodyAgainstThePaperFindsTheFirstOrderRollTerms) {
  auto c = test_support::loadShipped("bounce");   // freight at the CG
  auto paper = makeEngine("closedform", c.vehicle, c.scenario);
  auto exact = makeEngine("simbody", c.vehicle, c.scenario);
  const AuditResult r = runAudit(*paper, *exact, AuditOptions{8, 1e-6, 1});
  // both start from rest at their equilibria
  EXPECT_LT(r.reference_static_accel, 1e-6);
  EXPECT_LT(r.other_static_accel, 1e-6);
  // vertical motions: the paper's deflections are exact to first order there
  for (const char* d : {"carbody_vertical", "bolster_front_vertical", "truck_front_vertical"})
    EXPECT_LT(dof(r, d).rel_diff, 1e-4) << d;
  // roll and lateral: the preloads acting along lines that turn with the bodies (center
  // plates, spring groups) add first-order terms the paper's energies do not have
  const DofAudit& roll = dof(r, "carbody_roll");
  EXPECT_GT(roll.rel_diff, 1e-2);
  ASSERT_FALSE(roll.top_elements.empty());
  const std::string top = roll.top_elements[0].group;
  EXPECT_TRUE(top == "spring_groups" || top == "center_plates") << top;
  // first order: the relative differences do not shrink with the amplitude
  const AuditResult r10 = runAudit(*paper, *exact, AuditOptions{8, 1e-5, 1});
  EXPECT_NEAR(dof(r10, "carbody_roll").rel_diff, roll.rel_diff, 0.05 * roll.rel_diff);
}

/// The corrected variant adds exactly the second-order kinematic terms whose products with
/// the preloads are first order (docs/crosscheck.md): its linearization about the static
/// equilibrium is Simbody's, to round-off.
TEST(Audit, SimbodyAgainstTheCorrectedVariantAgreesToFirstOrder) {
  auto c = test_support::loadShipped("bounce");   // freight at the CG
  EngineSettings corrected;
  corrected.closedform_variant = ClosedFormVariant::Corrected;
  auto model = makeEngine("closedform", c.vehicle, c.scenario, corrected);
  auto exact = makeEngine("simbody", c.vehicle, c.scenario);
  EXPECT_EQ(model->name(), "closedform-corrected");
  AuditOptions o{8, 1e-6, 1};
  o.first_order = true;   // the odd part of the responses: the linearized difference
  const AuditResult lin = runAudit(*model, *exact, o);
  EXPECT_LT(lin.max_rel_diff, 1e-6);   // measured 5.7e-8 (third-order terms and round-off)
  // the plain responses differ by second-order terms only: proportional to the amplitude
  // (measured max 2.8e-4 at 1e-6, carbody_roll, through the center plates)
  const AuditResult r6 = runAudit(*model, *exact, AuditOptions{8, 1e-6, 1});
  const AuditResult r7 = runAudit(*model, *exact, AuditOptions{8, 1e-7, 1});
  EXPECT_LT(r6.max_rel_diff, 1e-3);
  EXPECT_NEAR(r6.max_rel_diff / r7.max_rel_diff, 10.0, 0.5);
  // against the paper's variant the same audit keeps the first-order differences
  auto paper = makeEngine("closedform", c.vehicle, c.scenario);
  const AuditResult p = runAudit(*paper, *exact, o);
  EXPECT_GT(dof(p, "carbody_roll").rel_diff, 1e-2);
  EXPECT_GT(dof(p, "carbody_lateral").rel_diff, 1e-2);
}

TEST(Audit, CommandPrintsTheContractKeys) {
  const auto r = railcar::test::runRailcar("audit --states 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["max_rel_diff"].is_number());
  ASSERT_EQ(j["per_dof"].size(), 27u);
  for (const char* key : {"dof", "rel_diff", "top_elements"}) EXPECT_TRUE(j["per_dof"][0].contains(key)) << key;
  const auto bad = railcar::test::runRailcar("audit --engines closedform");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(bad.err, "railcar: error: --engines: expected REFERENCE,OTHER (two engines), got 'closedform'\n");
  const auto wedge = railcar::test::runRailcar("audit --damping friction_wedge");
  EXPECT_NE(wedge.exit_code, 0);
  EXPECT_EQ(wedge.err, "railcar: error: --damping: the audit compares viscous or coulomb wedges; friction_wedge "
                       "(stick-slip, with internal bristle states) has no like-for-like acceleration audit\n");
  const auto variant = railcar::test::runRailcar("audit --closedform-variant exact");
  EXPECT_NE(variant.exit_code, 0);
  EXPECT_NE(variant.err.find("--closedform-variant"), std::string::npos) << variant.err;
}

}  // namespace
}  // namespace railcar::analysis
