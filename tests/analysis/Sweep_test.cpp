// Speed sweeps: --speeds parsing with its exact messages, and results that do not
// depend on the number of threads.
#include "analysis/Sweep.h"

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "scenario/ScenarioLoader.h"
#include "support/ShippedModels.h"
#include "support/TempFiles.h"
#include "track/GeometryFile.h"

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

// A measured track file is read once per sweep and shared by its cases (track/MeasuredTrack.h
// shareMeasuredTracks): the rows equal those of cases that each read the file themselves, and the
// caller's scenario is left as it was.
TEST(Sweep, AMeasuredTrackReadOnceGivesTheRowsOfCasesThatReadItThemselves) {
  auto c = test_support::loadShipped("rocking");
  test::TempDir dir;
  std::vector<double> s;
  std::array<std::vector<double>, 4> ch;
  for (double x = -1200.0; x <= 6000.0; x += 6.0) {
    s.push_back(x);
    ch[0].push_back(0.3 * std::sin(x / 62.0));
    ch[1].push_back(-0.2 * std::sin(x / 47.0));
    ch[2].push_back(0.0);
    ch[3].push_back(0.0);
  }
  writeGeometryFile(dir.file("t.csv"), s, ch, 4);
  c.scenario.track = TrackSpec{};
  MeasuredSpec m;
  m.file = dir.file("t.csv");
  c.scenario.track.measured.push_back(m);
  SweepOptions o;
  o.engine = "closedform";
  o.integrator = defaultIntegratorOptions("closedform");
  o.duration_s = 0.4;
  o.jobs = 2;
  const std::vector<double> speeds = {15.0, 20.0};
  const SweepResult r = runSweep(c.vehicle, c.scenario, speeds, o);
  EXPECT_FALSE(c.scenario.track.measured[0].resampled);
  ASSERT_EQ(r.rows.size(), 2u);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    Scenario own = c.scenario;   // no shared read: its engine reads the file
    applyScenarioOverrides(own, speeds[i], o.duration_s, "", c.vehicle);
    const SweepRow row = runSweepCase(c.vehicle, own, speeds[i], o, std::nullopt, false);
    EXPECT_EQ(r.rows[i].max_roll_pp_deg, row.max_roll_pp_deg) << speeds[i];
    EXPECT_EQ(r.rows[i].min_wheels_front_left_lb, row.min_wheels_front_left_lb) << speeds[i];
    EXPECT_EQ(r.rows[i].force_evaluations, row.force_evaluations) << speeds[i];
    EXPECT_GT(row.max_roll_pp_deg, 0.0);
  }
}

TEST(Sweep, UnknownEngineFailsBeforeAnyRun) {
  const auto c = test_support::loadShipped("rocking");
  SweepOptions o;
  o.engine = "nonesuch";
  EXPECT_THROW(runSweep(c.vehicle, c.scenario, {17.5}, o), Error);
}

}  // namespace
}  // namespace railcar::analysis
