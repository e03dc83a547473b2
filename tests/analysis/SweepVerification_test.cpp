// `railcar sweep --verify-with`: the worst cases of a sweep rerun on a reference engine.
#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/SweepVerification.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "support/ShippedModels.h"

namespace railcar::analysis {
namespace {

/// A sweep on `engine` at its default tolerance, runs of `duration_s`.
SweepOptions sweepOn(const std::string& engine, double duration_s, int jobs) {
  SweepOptions o;
  o.engine = engine;
  o.integrator = defaultIntegratorOptions(engine);
  o.duration_s = duration_s;
  o.jobs = jobs;
  return o;
}

TEST(SweepVerification, RerunsTheWorstCasesOnTheReferenceEngine) {
  auto c = test_support::loadShipped("rocking");
  const SweepOptions o = sweepOn("compiled", 1.0, 1);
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
}

// A --direction sweep's case is rerun from the state its own run started from (the previous speed's
// final state): on the sweep's own engine the rerun is the same run, so every difference is 0
// exactly (a rerun from the static equilibrium would differ), and the cases are of both branches.
TEST(SweepVerification, ABranchCaseIsRerunFromTheStateItsRunStartedFrom) {
  auto c = test_support::loadShipped("rocking");
  SweepOptions o = sweepOn("closedform", 0.5, 2);
  o.direction = SweepDirection::Both;
  const SweepResult sweep = runSweep(c.vehicle, c.scenario, {16.0, 18.0}, o);
  ASSERT_EQ(sweep.up_start.size(), 2u);
  EXPECT_EQ(sweep.up_start[0].size(), 0);                    // from the static equilibrium
  EXPECT_EQ(sweep.up_start[1].size(),                        // 16 mph's final state
            makeEngine("closedform", c.vehicle, c.scenario, {})->stateSize());
  EXPECT_EQ(sweep.down_start[1].size(), 0);
  const SweepVerification v = verifySweep(c.vehicle, c.scenario, sweep, o, 4);
  ASSERT_EQ(v.cases.size(), 4u);
  int up = 0;
  for (const VerifiedCase& k : v.cases) {
    up += k.branch == "up";
    EXPECT_TRUE(k.branch == "up" || k.branch == "down");
  }
  EXPECT_EQ(up, 2);
  EXPECT_EQ(v.max_rel_diff, 0.0) << v.worst_metric << " at " << v.worst_speed_mph;
  EXPECT_EQ(verificationJson(v)["cases"][0].count("branch"), 1u);
  // the 18-mph run of the up branch continued from 16 mph: not the run from the equilibrium
  SweepOptions independent = o;
  independent.direction = SweepDirection::Independent;
  const SweepResult fresh = runSweep(c.vehicle, c.scenario, {18.0}, independent);
  EXPECT_NE(fresh.rows[0].max_roll_pp_deg, sweep.up[1].max_roll_pp_deg);
}

}  // namespace
}  // namespace railcar::analysis
