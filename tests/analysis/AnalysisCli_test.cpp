// railcar spectrum / sweep / modes as a user meets them: the binary is run as a process.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "output/CsvWriter.h"
#include "output/TimeSeries.h"
#include "support/TempFiles.h"

namespace {

using Result = railcar::test::CommandResult;
Result run(const std::string& args, const railcar::test::TempDir&) { return railcar::test::runRailcar(args); }

/// A run directory with a 0.4 g, 0.65 Hz sinusoid in freight_lateral_accel_g (20 s at 100 Hz).
void writeSineRun(const std::string& dir) {
  railcar::TimeSeries ts({"freight_lateral_accel_g", "carbody_roll_deg"});
  const double pi = 3.14159265358979323846;
  for (int j = 0; j < 2000; ++j) {
    const double t = j * 0.01;
    ts.append(t, {0.4 * std::sin(2 * pi * 0.65 * t), 1.0});
  }
  std::filesystem::create_directories(dir);
  railcar::writeTimeSeriesCsv(ts, dir + "/timeseries.csv");
}

TEST(AnalysisCli, SpectrumJsonHasTheContractKeys) {
  railcar::test::TempDir d;
  writeSineRun(d.file("run"));
  const Result r = run("spectrum --run " + d.file("run") + " --channel freight_lateral_accel_g --band 0.3:1 --json", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["dominant_frequency_hz"].get<double>(), 0.65, 1e-4);
  EXPECT_NEAR(j["dominant_amplitude"].get<double>(), 0.4, 1e-3);
  EXPECT_EQ(j["dominant_amplitude_unit"], "g");
  EXPECT_NEAR(j["rms"].get<double>(), 0.4 / std::sqrt(2.0), 5e-3);
  EXPECT_EQ(j["psd"]["unit"], "g^2/Hz");
  EXPECT_EQ(j["psd"]["frequency_hz"].size(), j["psd"]["density"].size());
  EXPECT_EQ(j["psd"]["window"], "hann");
  EXPECT_FALSE(j.contains("fourier_series"));
  const Result f = run("spectrum --run " + d.file("run") + " --channel freight_lateral_accel_g --period-s 20 --json", d);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const auto g = nlohmann::json::parse(f.out);
  EXPECT_NEAR(g["fourier_series"]["amplitude"][12].get<double>(), 0.4, 1e-9);   // 13 / 20 s = 0.65 Hz
  EXPECT_NEAR(g["fourier_series"]["frequency_hz"][12].get<double>(), 0.65, 1e-12);
}

TEST(AnalysisCli, SpectrumErrorsNameTheOptionAndValue) {
  railcar::test::TempDir d;
  writeSineRun(d.file("run"));
  const std::string base = "spectrum --run " + d.file("run") + " ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--channel nope", "railcar: error: --channel: no channel 'nope' in " + d.file("run") +
                             "/timeseries.csv (its header line lists the channels)\n"},
      {"--channel carbody_roll_deg --band 5:2", "railcar: error: --band: need 0 <= LO < HI, got '5:2'\n"},
      {"--channel carbody_roll_deg --band 2", "railcar: error: --band: expected LO:HI in Hz (e.g. 0.5:20), got '2'\n"},
      {"--channel carbody_roll_deg --band 0:80",
       "railcar: error: --band: HI (80 Hz) is above the Nyquist frequency (50 Hz)\n"},
      {"--channel carbody_roll_deg --segment-s 30",
       "railcar: error: --segment-s: 30 s is longer than the record analysed (20 s from --t-start-s 0 s)\n"},
      {"--channel carbody_roll_deg --t-start-s 25",
       "railcar: error: --t-start-s: 25 s leaves 0 samples; at least 16 are needed (the record ends at 19.99 s)\n"},
      {"--channel carbody_roll_deg --period-s 30",
       "railcar: error: --period-s: the period [0, 30) s does not fit in the record (it ends at 19.99 s)\n"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = run(base + args, d);
    EXPECT_EQ(r.exit_code, 1) << args;
    EXPECT_EQ(r.err, message) << args;
  }
}

TEST(AnalysisCli, SweepBadSpeedsExactMessage) {
  railcar::test::TempDir d;
  const Result r = run("sweep --speeds 30:10:1 --out " + d.file("s"), d);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "railcar: error: --speeds: LO (30 mph) must not exceed HI (10 mph)\n");
  EXPECT_FALSE(std::filesystem::exists(d.file("s")));
}

TEST(AnalysisCli, SweepWritesCsvAndJson) {
  railcar::test::TempDir d;
  const Result r = run("sweep --speeds 17:18:1 --duration-s 1 --jobs 2 --quiet --out " + d.file("s"), d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j;
  std::ifstream(d.file("s/sweep.json")) >> j;
  EXPECT_TRUE(j.contains("critical_speed_mph"));
  ASSERT_EQ(j["rows"].size(), 2u);
  for (const char* key : {"speed_mph", "max_roll_pp_deg", "min_wheels_front_left_lb", "wheel_lift_total_s",
                          "max_centerplate_lb", "freight_lateral_pp_g", "freight_vertical_pp_g"})
    EXPECT_TRUE(j["rows"][0].contains(key)) << key;
  const std::string csv = railcar::test::readText(d.file("s/sweep.csv"));
  EXPECT_EQ(csv.rfind("speed_mph,max_roll_pp_deg,", 0), 0u);
}

// sweep.json records the runs' event-location settings (summary.json's run keys) and
// --locate-stick-slip reaches every run: more events located, more evaluations.
TEST(AnalysisCli, SweepRecordsAndPassesTheEventLocationSettings) {
  railcar::test::TempDir d;
  const std::string base = "sweep --engine closedform --damping friction_wedge --speeds 17.5:17.5:1 --duration-s 0.5 "
                           "--jobs 1 --quiet --out ";
  auto sweep = [&](const std::string& flags, const std::string& dir) {
    const Result r = run(base + d.file(dir) + flags, d);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json j;
    std::ifstream(d.file(dir + "/sweep.json")) >> j;
    return j;
  };
  const nlohmann::json plain = sweep("", "plain"), located = sweep(" --locate-stick-slip", "located"),
                       none = sweep(" --no-event-location", "none");
  EXPECT_EQ(plain["event_location"], true);
  EXPECT_EQ(plain["stick_slip_location"], false);
  EXPECT_EQ(plain["rtol"], 1e-5);
  EXPECT_EQ(located["event_location"], true);
  EXPECT_EQ(located["stick_slip_location"], true);
  EXPECT_EQ(none["event_location"], false);
  EXPECT_GT(located["rows"][0]["force_evaluations"].get<long>(), plain["rows"][0]["force_evaluations"].get<long>());
  EXPECT_NE(none["rows"][0]["force_evaluations"], plain["rows"][0]["force_evaluations"]);
}

// Simbody's friction_wedge runs take the registry's damping-model tolerance, 1e-6, in run and sweep
// alike (docs/performance.md); viscous keeps 1e-5.
TEST(AnalysisCli, SimbodyFrictionWedgeDefaultsToItsOwnTolerance) {
  railcar::test::TempDir d;
  nlohmann::json wedge, viscous, swept;
  ASSERT_EQ(run("run --engine simbody --damping friction_wedge --duration-s 0.02 --quiet --out " + d.file("w"), d).exit_code, 0);
  std::ifstream(d.file("w/summary.json")) >> wedge;
  ASSERT_EQ(run("run --engine simbody --duration-s 0.02 --quiet --out " + d.file("v"), d).exit_code, 0);
  std::ifstream(d.file("v/summary.json")) >> viscous;
  ASSERT_EQ(run("sweep --engine simbody --damping friction_wedge --speeds 17:17:1 --duration-s 0.02 --quiet --out " +
                    d.file("s"), d).exit_code, 0);
  std::ifstream(d.file("s/sweep.json")) >> swept;
  EXPECT_EQ(wedge["run"]["rtol"], 1e-6);
  EXPECT_EQ(viscous["run"]["rtol"], 1e-5);
  EXPECT_EQ(swept["rtol"], 1e-6);
}

TEST(AnalysisCli, ModesJsonIsSortedByFrequency) {
  railcar::test::TempDir d;
  const Result r = run("modes --json", d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["modes"].size(), 27u);
  double last = -1.0;
  for (const auto& m : j["modes"]) {
    EXPECT_GE(m["frequency_hz"].get<double>(), last);
    last = m["frequency_hz"].get<double>();
    EXPECT_TRUE(m.contains("damping_ratio"));
    EXPECT_TRUE(m["dominant_dofs"].is_array());
    EXPECT_TRUE(m["description"].is_string());
  }
  EXPECT_EQ(j["modes"][0]["frequency_hz"].get<double>(), 0.0);
  EXPECT_TRUE(j["modes"][0]["damping_ratio"].is_null());
}

TEST(AnalysisCli, EveryAnalysisCommandHasHelp) {
  railcar::test::TempDir d;
  for (const char* cmd : {"spectrum", "sweep", "modes"}) {
    const Result r = run(std::string(cmd) + " --help", d);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
}

}  // namespace
