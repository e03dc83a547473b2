// The command line runs the Simbody engine end to end: `railcar static` and `railcar run`
// with --engine simbody, and their outputs agree with the closed-form engine where they must.
#include <sys/wait.h>
#include <unistd.h>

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

TEST(SimbodyCli, StaticAgreesWithTheClosedForm) {
  const Result s = run("static --engine simbody --scenario bounce --json");
  const Result c = run("static --engine closedform --scenario bounce --json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto js = nlohmann::json::parse(s.out), jc = nlohmann::json::parse(c.out);
  EXPECT_EQ(js["engine"], "simbody");
  for (const char* k : {"carbody_z_in", "bolster_front_z_in", "bolster_rear_z_in", "truck_front_z_in",
                        "truck_rear_z_in", "freight_z_in"})
    EXPECT_NEAR(js[k].get<double>(), jc[k].get<double>(), 1e-6) << k;
}

TEST(SimbodyCli, RunWritesTheStandardOutputs) {
  const auto dir = std::filesystem::temp_directory_path() / ("railcar_simbody_run_" + std::to_string(::getpid()));
  const Result r = run("run --duration-s 0.2 --quiet --out " + dir.string());   // simbody: the default engine
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "timeseries.csv"));
  std::ifstream f(dir / "summary.json");
  const auto j = nlohmann::json::parse(f);
  EXPECT_EQ(j["run"]["engine"], "simbody");
  EXPECT_EQ(j["run"]["rtol"], 1e-5);   // the Simbody engine's default tolerance (docs/performance.md)
  std::filesystem::remove_all(dir);
  // the corrected closed form names itself in the outputs, at the closed form's tolerance
  const Result c = run("run --engine closedform --closedform-variant corrected --duration-s 0.2 --quiet --out " +
                       dir.string());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  std::ifstream fc(dir / "summary.json");
  const auto jc = nlohmann::json::parse(fc);
  EXPECT_EQ(jc["run"]["engine"], "closedform-corrected");
  EXPECT_EQ(jc["run"]["rtol"], 1e-5);   // the closed form's default since issue 16
  std::filesystem::remove_all(dir);
}

}  // namespace
