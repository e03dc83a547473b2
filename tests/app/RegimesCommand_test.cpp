// `railcar regimes` end to end on a tiny suite (closed form, 0.3-s runs): results identical for
// --jobs 1 and 2, the verdict and its exit status, --compare, and errors with exit status 2 and
// nothing written.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/TempFiles.h"

namespace {

namespace fs = std::filesystem;
using railcar::test::readText;
using railcar::test::runRailcar;
using railcar::test::TempDir;
using railcar::test::writeText;

/// A suite of two tiny regimes (2 + 1 speeds of 0.3 s) with a roll limit `roll_limit_deg`.
void writeTinySuite(const TempDir& d, const std::string& roll_limit_deg) {
  writeText(d.file("criteria.yaml"),
            "schema: railcar-criteria-1\nname: tiny\nnotice: verify against the current standard before certification use\n"
            "criteria:\n"
            "  roll:\n    quantity: carbody_roll_deg\n    evaluation: peak_to_peak\n    limit: " + roll_limit_deg +
            "\n    source: test\n"
            "  unloading:\n    quantity: wheel_load_fraction\n    evaluation: window_minimum\n    window_s: 0.05\n"
            "    limit: 0.1\n    source: test\n"
            "  lv:\n    quantity: wheel_lv\n    evaluation: window_maximum\n    window_s: 0.05\n    limit: none\n"
            "    v_floor_fraction: 0.1\n    source: test\n");
  const std::string common = "output_interval_s: 0.01\nfreight_location: roof\ninitial_equilibrium: track_at_start\n";
  writeText(d.file("rock.yaml"), "schema: railcar-regime-1\nname: rock\ntrack: paper_rocking\n"
                                 "speeds_mph: {min: 17, max: 18, step: 1}\nrun: {mode: duration, duration_s: 0.3}\n" +
                                     common + "criteria: [roll, unloading, lv]\n");
  writeText(d.file("bump.yaml"), "schema: railcar-regime-1\nname: bump\ntrack: single_bump\n"
                                 "speeds_mph: {min: 40, max: 40, step: 1}\nrun: {mode: duration, duration_s: 0.3}\n" +
                                     common + "criteria: [unloading]\n");
  writeText(d.file("suite.yaml"), "schema: railcar-suite-1\nname: tiny\ncriteria: criteria.yaml\n"
                                  "regimes: [rock.yaml, bump.yaml]\n"
                                  "not_modeled:\n  - regime: hunting\n    reason: no creep forces\n");
}

nlohmann::json withoutTimings(nlohmann::json j) {
  j.erase("jobs");
  j.erase("wall_time_s");
  return j;
}

TEST(RegimesCommand, ResultsDoNotDependOnJobsAndTheVerdictSetsTheExitStatus) {
  TempDir d;
  writeTinySuite(d, "6.0");
  const std::string base = "regimes --engine closedform --quiet --no-plots --suite " + d.file("suite.yaml");
  const auto one = runRailcar(base + " --jobs 1 --out " + d.file("one"));
  const auto two = runRailcar(base + " --jobs 2 --out " + d.file("two"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const auto a = nlohmann::json::parse(readText(d.file("one/results.json")));
  const auto b = nlohmann::json::parse(readText(d.file("two/results.json")));
  EXPECT_EQ(withoutTimings(a), withoutTimings(b));
  EXPECT_EQ(a.at("verdict"), "pass");
  ASSERT_EQ(a.at("regimes").size(), 2u);
  const auto& rock = a.at("regimes")[0];
  ASSERT_EQ(rock.at("speeds").size(), 2u);
  EXPECT_EQ(rock.at("speeds")[0].at("criteria").at("lv").at("pass"), nullptr);   // limit none: reported
  EXPECT_EQ(a.at("not_modeled")[0].at("regime"), "hunting");
  EXPECT_EQ(readText(d.file("one/worst_cases/rock.csv")).substr(0, 24), "time_s,carbody_roll_deg,");
  const std::string report = readText(d.file("one/report.md"));
  EXPECT_NE(report.find("| regime | governing criterion | worst speed, mph | worst value | limit | margin | verdict |"),
            std::string::npos);
  EXPECT_NE(report.find("| hunting | not modeled |"), std::string::npos);

  // a roll limit no car meets: exit 1, the roll criterion governs, the verdict says fail
  TempDir f;
  writeTinySuite(f, "1e-6");
  const auto fail = runRailcar(base.substr(0, base.find("--suite")) + "--suite " + f.file("suite.yaml") +
                               " --out " + f.file("out"));
  EXPECT_EQ(fail.exit_code, 1) << fail.err;
  const auto j = nlohmann::json::parse(readText(f.file("out/results.json")));
  EXPECT_EQ(j.at("verdict"), "fail");
  EXPECT_EQ(j.at("regimes")[0].at("verdict"), "fail");
  EXPECT_EQ(j.at("regimes")[0].at("governing_criterion"), "roll");
  EXPECT_EQ(j.at("regimes")[1].at("verdict"), "pass");   // the bump regime does not judge roll

  // the two designs side by side
  const auto cmp = runRailcar("regimes --quiet --no-plots --suite " + d.file("suite.yaml") + " --compare " +
                              d.file("one") + " " + f.file("out") + " --out " + d.file("cmp"));
  ASSERT_EQ(cmp.exit_code, 0) << cmp.err;
  const auto c = nlohmann::json::parse(readText(d.file("cmp/compare.json")));
  EXPECT_EQ(c.at("regimes")[0].at("verdicts"), nlohmann::json({"pass", "fail"}));
  EXPECT_NE(readText(d.file("cmp/compare.md")).find("| roll | <= 6 deg |"), std::string::npos);
}

// --verify-with: the governing cases rerun on the compiled engine; a roll limit set between the two
// engines' values flips that case's verdict: exit 3, the flip named in results.json, report.md and
// on the terminal.
TEST(RegimesCommand, VerifyWithReportsEachGoverningCaseAndAFlippedVerdictExits3) {
  TempDir d;
  writeTinySuite(d, "6.0");
  const std::string base = "regimes --engine closedform --no-plots --jobs 2 --verify-with compiled --verify-cases 2 ";
  const auto ok = runRailcar(base + "--quiet --suite " + d.file("suite.yaml") + " --out " + d.file("ok"));
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto a = nlohmann::json::parse(readText(d.file("ok/results.json")));
  const auto& v = a.at("verification");
  EXPECT_EQ(v.at("engine"), "compiled");
  EXPECT_EQ(v.at("verdicts_agree"), true);
  ASSERT_EQ(v.at("cases").size(), 2u);
  const auto& c = v.at("cases")[0];   // the case of smallest margin: the rock regime's worst speed
  EXPECT_EQ(c.at("regime"), "rock");
  EXPECT_EQ(c.at("speed_mph"), a.at("regimes")[0].at("worst_speed_mph"));
  EXPECT_EQ(c.at("criterion"), "roll");
  EXPECT_EQ(c.at("value"), a.at("regimes")[0].at("governing").at("value"));
  const double mine = c.at("value").get<double>(), ref = c.at("reference").get<double>();
  ASSERT_NE(mine, ref);
  EXPECT_NE(readText(d.file("ok/report.md")).find("## Verification by compiled"), std::string::npos);

  // the limit between the two values: one engine passes the case, the other fails it
  TempDir f;
  writeTinySuite(f, std::to_string(0.5 * (mine + ref)));
  const auto flip = runRailcar(base + "--suite " + f.file("suite.yaml") + " --out " + f.file("out"));
  EXPECT_EQ(flip.exit_code, 3) << flip.err;
  const auto j = nlohmann::json::parse(readText(f.file("out/results.json")));
  EXPECT_EQ(j.at("verification").at("verdicts_agree"), false);
  EXPECT_EQ(j.at("verification").at("verdict_flips"), 1);
  EXPECT_EQ(j.at("verification").at("cases")[0].at("agrees"), false);
  EXPECT_NE(j.at("verification").at("cases")[0].at("pass"), j.at("verification").at("cases")[0].at("reference_pass"));
  EXPECT_NE(readText(f.file("out/report.md")).find("**NO: the verdict flips**"), std::string::npos);
  EXPECT_NE(flip.out.find("<- VERDICT FLIPS"), std::string::npos) << flip.out;
}

bool isPng(const std::string& path) { return readText(path).substr(0, 8) == "\x89PNG\r\n\x1a\n"; }

TEST(RegimesCommand, FiguresAreDrawnByPlotPyAndLinkedFromTheReport) {
  TempDir d;
  writeTinySuite(d, "6.0");
  const std::string base = "regimes --engine closedform --quiet --suite " + d.file("suite.yaml");
  const auto r = runRailcar(base + " --out " + d.file("a"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"a/figures/rock_criteria.png", "a/figures/rock_worst_case.png", "a/figures/bump_criteria.png",
                        "a/figures/bump_worst_case.png"})
    EXPECT_TRUE(isPng(d.file(f))) << f;
  const std::string report = readText(d.file("a/report.md"));
  EXPECT_NE(report.find("](figures/rock_criteria.png)"), std::string::npos);
  EXPECT_NE(report.find("](figures/rock_worst_case.png)"), std::string::npos);
  const auto c = runRailcar(base + " --compare " + d.file("a") + " " + d.file("a") + " --out " + d.file("c"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_TRUE(isPng(d.file("c/figures/compare_rock.png")));
}

TEST(RegimesCommand, ErrorsExitWith2AndWriteNothing) {
  TempDir d;
  writeTinySuite(d, "6.0");
  writeText(d.file("rock.yaml"), readText(d.file("rock.yaml")) + "colour: red\n");
  const auto r = runRailcar("regimes --engine closedform --quiet --suite " + d.file("suite.yaml") + " --out " +
                            d.file("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(d.file("rock.yaml") + ": colour: unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.file("out")));
  const auto missing = runRailcar("regimes --suite no_such_suite --out " + d.file("out"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--suite: expected a suite file or a name in "), std::string::npos);
  EXPECT_EQ(runRailcar("regimes --suite tangent-track --jobs 0 --out " + d.file("out")).exit_code, 2);   // bad option
  EXPECT_FALSE(fs::exists(d.file("out")));
}

}  // namespace
