// The command line as a user meets it: the railcar binary is run as a process;
// exit codes, stderr messages and output files are checked.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/TempFiles.h"

namespace {

using Result = railcar::test::CommandResult;
Result run(const std::string& args) { return railcar::test::runRailcar(args); }

std::string tempDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("railcar_cli_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  return d.string();
}

TEST(Cli, RunWritesTimeseriesAndSummaryWithContractKeys) {
  const std::string out = tempDir("run");
  const Result r = run("run --scenario bounce --duration-s 1.0 --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Max. front center plate load"), std::string::npos);
  std::ifstream csv(out + "/timeseries.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time_s,carbody_lateral_in,", 0), 0u);
  nlohmann::json j;
  std::ifstream(out + "/summary.json") >> j;
  for (const char* key : {"max_roll_pp_deg", "time_of_max_roll_s", "max_centerplate_front_lb",
                          "max_centerplate_rear_lb", "first_centerplate_separation_s",
                          "max_bolster_front_lateral_lb", "max_wheels_front_left_lb", "first_wheel_lift_s",
                          "wheel_lift_durations_s", "spring_bottoming_events", "freight_lateral_pp_g",
                          "freight_vertical_pp_g"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["run"]["speed_mph"], 60.0);
}

TEST(Cli, StaticJsonPrintsTheContractKeys) {
  const Result r = run("static --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"carbody_z_in", "bolster_front_z_in", "bolster_rear_z_in", "truck_front_z_in",
                          "truck_rear_z_in", "freight_z_in", "sidebearing_front_left_clearance_in"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["truck_front_z_in"].get<double>(), -0.26554, 1e-5);
}

TEST(Cli, BadInputGivesClearErrorAndNonZeroExit) {
  struct Case {
    std::string args;
    std::string message;   // expected stderr
  };
  const std::vector<Case> cases = {
      {"run --speed-mph -3 --quiet",
       "railcar: error: --speed-mph: expected a number from 1 to 150 mph (speeds a freight car runs), got -3\n"
       "Run with --help for more information.\n"},
      {"run --vehicle /nonexistent.yaml", "railcar: error: /nonexistent.yaml: file: does not exist\n"},
      {"run --scenario nosuch --quiet", ""},   // message checked for a prefix below
      {"run --freight-location attic --quiet",
       "railcar: error: --freight-location: expected one of: cg, roof, front_floor; got \"attic\"\n"},
  };
  for (const Case& c : cases) {
    const Result r = run(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    if (!c.message.empty())
      EXPECT_EQ(r.err, c.message) << c.args;
    else
      EXPECT_EQ(r.err.rfind("railcar: error: scenario \"nosuch\": no such file", 0), 0u) << r.err;
  }
  // impossible option values are refused by the parser, with a non-zero exit
  EXPECT_NE(run("run --damping sticky").exit_code, 0);
  EXPECT_NE(run("run --engine bogus").exit_code, 0);
  EXPECT_NE(run("frobnicate").exit_code, 0);
}

TEST(Cli, CompareWritesTheContractKeysForBothEngines) {
  const std::string out = tempDir("compare");
  const Result r = run("compare --scenario bounce --duration-s 0.3 --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j;
  std::ifstream(out + "/compare.json") >> j;
  ASSERT_TRUE(j["channels"].contains("centerplate_front_lb"));
  for (const char* key : {"max_abs_diff", "rms_diff", "max_abs_diff_over_pp", "rms_diff_over_pp", "time_of_max_diff_s"})
    EXPECT_TRUE(j["channels"]["centerplate_front_lb"].contains(key)) << key;
  // the static state is the same in both engines; a bounce run of 0.3 s stays close (docs/simbody.md)
  EXPECT_LT(j["channels"]["centerplate_front_lb"]["max_abs_diff_over_pp"].get<double>(), 0.05);
  for (const char* engine : {"closedform", "simbody"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + engine + "/timeseries.csv")) << engine;
  const Result bad = run("compare --engines closedform,nosuch --quiet");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(bad.err, "railcar: error: --engines: expected distinct engines from closedform, simbody, compiled, separated by commas; got 'closedform,nosuch'\n");
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* cmd : {"", "run", "static", "bench", "compare", "validate", "calibrate", "sweep", "modes", "spectrum", "lading"}) {
    const Result r = run(std::string(cmd) + " --help");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("--"), std::string::npos) << cmd;
  }
}

}  // namespace

namespace railcar {
namespace {

// validate --track: the recorded verdicts belong to the cases' own tracks, so recording them
// from another track is refused before any run; an unknown track names itself.
TEST(Cli, ValidateOnAnotherTrackRefusesToRecord) {
  const auto r = railcar::test::runRailcar("validate --track class3_random --record");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "railcar: error: --record: the recorded verdicts are for the cases' own tracks; not with --track\n");
  const auto u = railcar::test::runRailcar("validate --track no_such_track --engines closedform");
  EXPECT_EQ(u.exit_code, 1);
  EXPECT_NE(u.err.find("no_such_track"), std::string::npos) << u.err;
}

}  // namespace
}  // namespace railcar

namespace railcar {
namespace {

// The steady-state options' ranges (docs/cli.md): outside them, exit 1 naming the option.
TEST(Cli, SteadyStateOptionsOutsideTheirRangesAreRefused) {
  const std::pair<const char*, const char*> cases[] = {
      {"--settle-tolerance 2", "railcar: error: --settle-tolerance: expected a fraction in (0, 1), got 2\n"},
      {"--settle-tolerance 0.01 --settle-cycles 1", "railcar: error: --settle-cycles: expected 2 to 100 cycles, got 1\n"},
      {"--settle-tolerance 0.01 --max-duration-s nan",
       "railcar: error: --max-duration-s: expected a duration in (0, 3600] s, got nan\n"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = railcar::test::runRailcar(std::string("run --engine closedform --quiet --out /nonexistent/x ") + args);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(r.err, message) << args;
  }
}

}  // namespace
}  // namespace railcar

namespace {

/// Event location is on by default (issue 16); --no-event-location switches it off, and the two
/// together are refused (docs/cli.md, docs/numerics.md "Event location").
TEST(Cli, EventLocationIsTheDefaultAndCanBeSwitchedOff) {
  const auto dir = std::filesystem::temp_directory_path() / ("railcar_cli_events_" + std::to_string(::getpid()));
  auto locate = [&](const std::string& flag) {
    const Result r = run("run --engine closedform --duration-s 0.1 --quiet " + flag + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream f(dir / "summary.json");
    const bool on = nlohmann::json::parse(f)["run"]["event_location"].get<bool>();
    std::filesystem::remove_all(dir);
    return on;
  };
  EXPECT_TRUE(locate(""));
  EXPECT_TRUE(locate("--event-location"));
  EXPECT_FALSE(locate("--no-event-location"));
  const Result both = run("run --engine closedform --duration-s 0.1 --quiet --event-location --no-event-location --out " +
                          dir.string());
  EXPECT_NE(both.exit_code, 0);
  EXPECT_NE(both.err.find("--event-location excludes --no-event-location"), std::string::npos) << both.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
}

}  // namespace

namespace {

/// --locate-stick-slip reaches the integrator (summary.json run.stick_slip_location, and more
/// events located: the friction_wedge bristles' branch switches, docs/numerics.md "Event location");
/// off by default.
TEST(Cli, LocateStickSlipFlagLocatesTheBristleSwitches) {
  const auto dir = std::filesystem::temp_directory_path() / ("railcar_cli_stick_slip_" + std::to_string(::getpid()));
  auto runWith = [&](const std::string& flag) {
    const Result r = run("run --engine closedform --damping friction_wedge --duration-s 1 --quiet " + flag + " --out " +
                         dir.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::ifstream f(dir / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(f)["run"];
    std::filesystem::remove_all(dir);
    return std::make_pair(j["stick_slip_location"].get<bool>(), j["events"].get<long>());
  };
  const auto [off, events_off] = runWith("");
  const auto [on, events_on] = runWith("--locate-stick-slip");
  EXPECT_FALSE(off);
  EXPECT_TRUE(on);
  EXPECT_GT(events_on, events_off);   // the bristle switches come on top of the clearances'
}

}  // namespace
