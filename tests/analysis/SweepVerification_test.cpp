// `railcar sweep --verify-with`: the worst cases of a sweep rerun on a reference engine.
#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/SweepVerification.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "support/ShippedModels.h"

namespace railcar::analysis {
namespace {

TEST(SweepVerification, RerunsTheWorstCasesOnTheReferenceEngine) {
  auto c = test_support::loadShipped("rocking");
  SweepOptions o;
  o.engine = "compiled";
  o.integrator = defaultIntegratorOptions("compiled");
  o.duration_s = 1.0;
  o.jobs = 1;
  const SweepResult sweep = runSweep(c.vehicle, c.scenario, {15.0, 17.0, 19.0}, o);
  SweepOptions ov = o;
  ov.engine = "simbody";
  ov.integrator = defaultIntegratorOptions("simbody");
  const SweepVerification v = verifySweep(c.vehicle, c.scenario, sweep, ov, 2);
  EXPECT_EQ(v.engine, "simbody");
  ASSERT_EQ(v.cases.size(), 2u);
  // the two speeds of largest roll p-p, in descending order
  std::vector<SweepRow> rows = sweep.rows;
  std::sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) { return a.max_roll_pp_deg > b.max_roll_pp_deg; });
  EXPECT_EQ(v.cases[0].speed_mph, rows[0].speed_mph);
  EXPECT_EQ(v.cases[1].speed_mph, rows[1].speed_mph);
  ASSERT_FALSE(v.cases[0].metrics.empty());
  EXPECT_EQ(v.cases[0].metrics[0].key, "max_roll_pp_deg");
  EXPECT_EQ(v.cases[0].metrics[0].value, rows[0].max_roll_pp_deg);
  // the same physics: the headlines agree to integration tolerance (docs/compiled.md)
  EXPECT_LT(v.max_rel_diff, 1e-3) << v.worst_metric << " at " << v.worst_speed_mph;
  EXPECT_GT(v.max_rel_diff, 0.0);
  const nlohmann::json j = verificationJson(v);
  EXPECT_EQ(j["cases"].size(), 2u);
  EXPECT_TRUE(j["cases"][0]["metrics"].contains("max_centerplate_lb"));
  EXPECT_THROW(verifySweep(c.vehicle, c.scenario, sweep, ov, 0), Error);
  SweepResult branch = sweep;
  branch.direction = SweepDirection::Up;
  EXPECT_THROW(verifySweep(c.vehicle, c.scenario, branch, ov, 1), Error);
}

}  // namespace
}  // namespace railcar::analysis
