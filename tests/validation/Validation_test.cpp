// The validation suite's machinery: case files are validated, verdicts follow the
// bands, and the shipped cases load.
#include "validation/Validation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "scenario/ScenarioLoader.h"
#include "support/ShippedModels.h"
#include "support/TempFiles.h"

namespace railcar::validation {
namespace {

const char* kCase = R"yaml(schema: railcar-validation-1
name: tiny
title: "static loads on a short bounce run"
scenario: bounce
speed_mph: 60
critical_speed_search_mph: none
duration_s: 0.2
freight_location: cg
spectrum_start_s: 0
report_figures: false
quantities:
  static_plate_load:
    metric: summary:/max_roll_pp_deg
    paper: 0
    paper_source: "symmetry: in-phase joints roll no symmetric car"
    band_kind: absolute
    band: 0.001
    expected: pass
    reason: "exact by symmetry"
  wrong_on_purpose:
    metric: summary:/max_roll_pp_deg
    paper: 5
    paper_source: "none"
    band_kind: absolute
    band: 1
    expected: fail
    reason: "checks that a value outside its band fails"
)yaml";

TEST(Validation, VerdictsFollowTheBands) {
  railcar::test::TempDir dir;
  railcar::test::writeText(dir.file("tiny.yaml"), kCase);
  const auto cases = loadCases(dir.path());
  ASSERT_EQ(cases.size(), 1u);
  const auto shipped = railcar::test_support::loadShipped("bounce");
  const Report r = run(cases, shipped.vehicle, "closedform", IntegratorOptions{}, 1);
  ASSERT_EQ(r.results.size(), 2u);
  EXPECT_TRUE(r.results[0].within_band) << *r.results[0].value;
  EXPECT_FALSE(r.results[1].within_band);
  EXPECT_TRUE(r.results[1].as_expected());
  EXPECT_EQ(r.unexpected_failures(), 0);
  const auto j = reportJson(r);
  EXPECT_EQ(j["results"][1]["verdict"], "fail");
}

TEST(Validation, BadCaseFilesNameTheFileAndKey) {
  railcar::test::TempDir dir;
  struct Bad {
    std::string from, to, message;
  };
  const std::vector<Bad> bad = {
      {"band: 0.001", "band: -1", "quantities.static_plate_load.band: expected a number >= 0, got -1"},
      {"expected: pass", "expected: maybe", "quantities.static_plate_load.expected: expected one of: pass, fail; got \"maybe\""},
      {"metric: summary:/max_roll_pp_deg\n    paper: 0", "metric: peak\n    paper: 0",
       "quantities.static_plate_load.metric: expected summary:/POINTER, summary_max:/POINTER, "
       "sweep:critical_speed_mph or spectrum:CHANNEL:dominant_frequency_hz|dominant_amplitude, got \"peak\""},
      {"speed_mph: 60", "speed_mph: fast", "speed_mph: expected a positive number (mph) or critical, got \"fast\""},
      {"speed_mph: 60", "speed_mph: critical",
       "critical_speed_search_mph: expected LO:HI:STEP (the case needs the critical speed), got \"none\""},
  };
  for (const Bad& b : bad) {
    const std::string path = dir.file("bad.yaml");
    railcar::test::writeText(path, railcar::test::replaced(kCase, b.from, b.to));
    try {
      loadCase(path);
      FAIL() << b.to;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), path + ": " + b.message);
    }
  }
}

TEST(Validation, ShippedCasesLoad) {
  const auto cases = loadCases(modelsDirectory() + "/validation");
  EXPECT_GE(cases.size(), 6u);
  for (const auto& c : cases) EXPECT_FALSE(c.quantities.empty()) << c.name;
}

}  // namespace
}  // namespace railcar::validation
