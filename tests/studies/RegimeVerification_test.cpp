// `railcar regimes --verify-with`: a study's governing cases rerun on a reference engine
// (studies/RegimeVerification.h). A tiny suite (one regime, three closed-form speeds of 0.3 s)
// verified on the compiled engine: each verified value is checked against a separate study on
// each engine, and the errors.
#include "studies/RegimeVerification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "analysis/VerificationKeys.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "studies/RegimeStudy.h"
#include "support/ShippedModels.h"
#include "support/TempFiles.h"
#include "TestPaths.h"

namespace railcar::studies {
namespace {

/// One regime "rock" at 16, 17 and 18 mph (0.3 s) judged by roll p-p <= 6 deg and unloading.
Suite rockSuite(const test::TempDir& d) {
  test::writeText(d.file("c.yaml"), "schema: railcar-criteria-1\nname: c\nnotice: verify\ncriteria:\n"
                                    "  roll:\n    quantity: carbody_roll_deg\n    evaluation: peak_to_peak\n"
                                    "    limit: 6.0\n    source: test\n"
                                    "  unloading:\n    quantity: wheel_load_fraction\n    evaluation: window_minimum\n"
                                    "    window_s: 0.05\n    limit: 0.1\n    source: test\n");
  test::writeText(d.file("rock.yaml"), "schema: railcar-regime-1\nname: rock\ntrack: paper_rocking\n"
                                       "speeds_mph: {min: 16, max: 18, step: 1}\nrun: {mode: duration, duration_s: 0.3}\n"
                                       "output_interval_s: 0.01\nfreight_location: roof\n"
                                       "initial_equilibrium: track_at_start\ncriteria: [roll, unloading]\n");
  test::writeText(d.file("s.yaml"), "schema: railcar-suite-1\nname: s\ncriteria: c.yaml\nregimes: [rock.yaml]\nnot_modeled: []\n");
  return loadSuite(d.file("s.yaml"));
}

StudyOptions on(const std::string& engine) {
  StudyOptions o;
  o.engine = engine;
  o.jobs = 1;
  return o;
}

TEST(RegimeVerification, TheGoverningCasesOnTheReferenceEqualASeparateStudyOnIt) {
  test::TempDir d;
  const Suite suite = rockSuite(d);
  const VehicleParameters vehicle = test_support::loadShipped("rocking").vehicle;
  const StudyResult study = runStudy(suite, vehicle, on("closedform"));
  const StudyResult separate = runStudy(suite, vehicle, on("compiled"));
  const RegimeVerification v = verifyStudy(suite, vehicle, study, on("compiled"), 2);
  EXPECT_EQ(v.engine, "compiled");
  ASSERT_EQ(v.cases.size(), 2u);
  // the two cases of smallest normalized margin, smallest first
  std::vector<CaseResult> cases = study.regimes[0].cases;
  std::sort(cases.begin(), cases.end(),
            [](const CaseResult& a, const CaseResult& b) { return a.normalized_margin < b.normalized_margin; });
  double largest = 0.0;
  for (std::size_t k = 0; k < 2; ++k) {
    const VerifiedRegimeCase& c = v.cases[k];
    EXPECT_EQ(c.regime, "rock");
    EXPECT_EQ(c.speed_mph, cases[k].speed_mph);
    EXPECT_EQ(c.governing.key, cases[k].governing);
    const std::size_t ci = c.governing.key == "roll" ? 0 : 1;
    EXPECT_EQ(c.governing.value, cases[k].criteria[ci].value);   // == : the study's own number
    EXPECT_EQ(c.normalized_margin, cases[k].normalized_margin);
    EXPECT_EQ(c.pass, cases[k].pass);
    // the same case of the separate study on the reference engine: the same run, bit for bit
    const auto it = std::find_if(separate.regimes[0].cases.begin(), separate.regimes[0].cases.end(),
                                 [&](const CaseResult& s) { return s.speed_mph == c.speed_mph; });
    ASSERT_NE(it, separate.regimes[0].cases.end());
    EXPECT_EQ(c.governing.reference, it->criteria[ci].value);
    EXPECT_EQ(c.reference_normalized_margin, it->criteria[ci].normalized_margin);
    EXPECT_EQ(c.reference_governing, it->governing);
    EXPECT_EQ(c.reference_pass, it->pass);
    EXPECT_EQ(c.governing.rel_diff, std::fabs(c.governing.value - c.governing.reference) / std::fabs(c.governing.reference));
    EXPECT_TRUE(c.agrees());
    largest = std::max(largest, c.governing.rel_diff);
  }
  EXPECT_EQ(v.max_rel_diff, largest);
  // the paper's small-angle equations against the exact kinematics: close, not equal (docs/crosscheck.md)
  EXPECT_GT(v.max_rel_diff, 0.0);
  EXPECT_LT(v.max_rel_diff, 0.1);
  EXPECT_EQ(v.verdict_flips, 0);

  // results.json: the block, its keys from the one table
  StudyResult with = study;
  with.verification = v;
  const nlohmann::json j = studyJson(with, suite).at("verification");
  EXPECT_EQ(j.at("engine"), "compiled");
  EXPECT_EQ(j.at("verdicts_agree"), true);
  EXPECT_EQ(j.at("verdict_flips"), 0);
  ASSERT_EQ(j.at("cases").size(), 2u);
  EXPECT_EQ(j.at("cases")[0].at("reference").get<double>(), v.cases[0].governing.reference);
  EXPECT_EQ(j.at("cases")[0].at("agrees"), true);
  EXPECT_FALSE(studyJson(study, suite).contains("verification"));
  // all three cases when more are asked for
  EXPECT_EQ(verifyStudy(suite, vehicle, study, on("closedform"), 1000).cases.size(), 3u);
}

TEST(RegimeVerification, ErrorsNameTheArgument) {
  test::TempDir d;
  const Suite suite = rockSuite(d);
  const VehicleParameters vehicle = test_support::loadShipped("rocking").vehicle;
  StudyResult study;   // not run: the checks come first
  try {
    verifyStudy(suite, vehicle, study, on("compiled"), 0);
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_EQ(e.argument(), "verify_cases");
    EXPECT_EQ(e.message(), "must be >= 1, got 0");
  }
  EXPECT_THROW(verifyStudy(suite, vehicle, study, on("bogus"), 1), Error);
  try {   // a study of another suite (here: none)
    verifyStudy(suite, vehicle, study, on("compiled"), 1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("verification: the study is not of suite 's'"), std::string::npos) << e.what();
  }
}

TEST(VerificationKeys, DocumentedInCliMdAndNamedByTheTable) {
  std::ifstream in(RAILCAR_SOURCE_DIR "/docs/cli.md");
  std::stringstream text;
  text << in.rdbuf();
  for (const analysis::VerificationKeyInfo& k : analysis::verificationKeyTable()) {
    EXPECT_NE(text.str().find("`" + std::string(k.name) + "`"), std::string::npos)
        << "docs/cli.md does not document the verification key " << k.name;
    EXPECT_STREQ(analysis::verificationKeyName(k.key), k.name);
  }
  EXPECT_EQ(analysis::relativeDifference(1.5, 1.0), 0.5);
  EXPECT_EQ(analysis::relativeDifference(-3.0, -2.0), 0.5);
  EXPECT_EQ(analysis::relativeDifference(1e-12, 0.0), 1.0);   // the floor of the denominator
}

}  // namespace
}  // namespace railcar::studies
