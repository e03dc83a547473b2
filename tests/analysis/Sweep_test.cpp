// Speed sweeps: --speeds parsing with its exact messages, and results that do not
// depend on the number of threads.
#include "analysis/Sweep.h"

#include <string>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "support/ShippedModels.h"

namespace railcar::analysis {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseSpeeds(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Sweep, ParsesSpeeds) {
  const auto s = parseSpeeds("10:30:0.5");
  ASSERT_EQ(s.size(), 41u);
  EXPECT_EQ(s.front(), 10.0);
  EXPECT_EQ(s[1], 10.5);
  EXPECT_EQ(s.back(), 30.0);
  const auto t = parseSpeeds("10:11:0.1");   // 0.1 is not exact in binary: rounded to 1e-9
  ASSERT_EQ(t.size(), 11u);
  EXPECT_EQ(t[3], 10.3);
  EXPECT_EQ(t.back(), 11.0);
  EXPECT_EQ(parseSpeeds("17.5:17.5:1"), std::vector<double>{17.5});
  EXPECT_EQ(parseSpeeds("10:12.9:1").size(), 3u);   // 10, 11, 12
}

TEST(Sweep, BadSpeedsGiveExactMessages) {
  EXPECT_EQ(errorOf("10:30"), "speeds: expected LO:HI:STEP in mph (e.g. 10:30:0.5), got '10:30'");
  EXPECT_EQ(errorOf("10:30:1:2"), "speeds: expected LO:HI:STEP in mph (e.g. 10:30:0.5), got '10:30:1:2'");
  EXPECT_EQ(errorOf("ten:30:1"), "speeds: 'ten' is not a number");
  EXPECT_EQ(errorOf("10::1"), "speeds: '' is not a number");
  EXPECT_EQ(errorOf("10:30:0"), "speeds: LO, HI and STEP must be positive, got '10:30:0'");
  EXPECT_EQ(errorOf("-5:30:1"), "speeds: LO, HI and STEP must be positive, got '-5:30:1'");
  EXPECT_EQ(errorOf("30:10:1"), "speeds: LO (30 mph) must not exceed HI (10 mph)");
  EXPECT_EQ(errorOf("10:30:0.01"), "speeds: '10:30:0.01' gives 2001 runs; at most 1000 are allowed");
  EXPECT_EQ(parseSpeeds("1:1000:1").size(), 1000u);   // the limit itself is allowed
}

TEST(Sweep, ResultsDoNotDependOnTheNumberOfJobs) {
  const auto c = test_support::loadShipped("rocking");
  SweepOptions o;
  o.duration_s = 2.0;
  o.jobs = 1;
  const std::vector<double> speeds = {16.0, 17.5, 19.0};
  const SweepResult one = runSweep(c.vehicle, c.scenario, speeds, o);
  o.jobs = 2;
  const SweepResult two = runSweep(c.vehicle, c.scenario, speeds, o);
  EXPECT_EQ(one.jobs, 1);
  EXPECT_EQ(two.jobs, 2);
  EXPECT_EQ(sweepCsv(one), sweepCsv(two));   // bit-identical (shortest round-trip numbers)
  ASSERT_EQ(one.rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(one.rows[i].speed_mph, speeds[i]);
    EXPECT_GT(one.rows[i].max_roll_pp_deg, 0.0);
    EXPECT_GT(one.rows[i].max_centerplate_lb, 0.0);
  }
  const auto j = sweepJson(one);
  EXPECT_EQ(j["rows"].size(), 3u);
  EXPECT_TRUE(j["rows"][0].contains("min_wheels_front_left_lb"));
  // the critical speed is the speed of the largest roll peak to peak
  std::size_t best = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (one.rows[i].max_roll_pp_deg > one.rows[best].max_roll_pp_deg) best = i;
  EXPECT_EQ(j["critical_speed_mph"].get<double>(), speeds[best]);
}

TEST(Sweep, UnknownEngineFailsBeforeAnyRun) {
  const auto c = test_support::loadShipped("rocking");
  SweepOptions o;
  o.engine = "nonesuch";
  EXPECT_THROW(runSweep(c.vehicle, c.scenario, {17.5}, o), Error);
}

}  // namespace
}  // namespace railcar::analysis
