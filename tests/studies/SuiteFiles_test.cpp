// Criteria, regime and suite files (studies/SuiteFiles.h): the shipped suite, the regime round
// trip, and the exact errors of bad files.
#include "studies/SuiteFiles.h"

#include <string>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "scenario/ScenarioLoader.h"
#include "support/TempFiles.h"

namespace railcar::studies {
namespace {

std::string models(const std::string& rel) { return modelsDirectory() + "/" + rel; }

TEST(SuiteFiles, TheShippedSuiteLoadsWithItsNotModeledRegimes) {
  const Suite s = loadSuite(models("suites/tangent-track.yaml"));
  EXPECT_EQ(s.name, "tangent-track");
  ASSERT_EQ(s.regimes.size(), 5u);
  EXPECT_EQ(s.regimes[0].name, "twist_and_roll");
  EXPECT_EQ(s.regimes[0].run.mode, RunMode::SteadyState);
  EXPECT_EQ(s.regimes[0].speeds.speeds().size(), 21u);
  EXPECT_EQ(s.regimes[4].name, "harmonic_roll_cfr213");
  ASSERT_EQ(s.not_modeled.size(), 4u);
  EXPECT_EQ(s.not_modeled[0].regime, "hunting");
  EXPECT_NE(s.not_modeled[0].reason.find("creep"), std::string::npos);
  EXPECT_EQ(s.criteria.notice, "verify against the current standard before certification use");
  const Criterion* wu = s.criteria.find("wheel_unloading");
  ASSERT_NE(wu, nullptr);
  EXPECT_EQ(wu->evaluation, Evaluation::WindowMinimum);
  EXPECT_DOUBLE_EQ(wu->window_s, 0.05);
  EXPECT_DOUBLE_EQ(*wu->limit, 0.10);
  EXPECT_FALSE(s.criteria.find("sidebearing_load")->limit.has_value());   // limit: none
  // every shipped criterion cites its source
  for (const Criterion& c : s.criteria.criteria) EXPECT_FALSE(c.source.empty()) << c.id;
}

TEST(SuiteFiles, RegimeRoundTrip) {
  const CriteriaSet criteria = loadCriteria(models("criteria/service_worthiness.yaml"));
  test::TempDir dir;
  for (const char* name : {"twist_and_roll", "pitch_and_bounce", "yaw_and_sway", "single_bump", "harmonic_roll_cfr213"}) {
    const Regime a = loadRegime(models(std::string("regimes/") + name + ".yaml"), &criteria);
    const std::string text = regimeYaml(a);
    test::writeText(dir.file("r.yaml"), text);
    const Regime b = loadRegime(dir.file("r.yaml"), &criteria);
    EXPECT_EQ(regimeYaml(b), text) << name;
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.speeds.speeds(), a.speeds.speeds());
    EXPECT_EQ(b.run.mode, a.run.mode);
    EXPECT_EQ(b.run.channel, a.run.channel);
    EXPECT_EQ(b.durationAt(20.0), a.durationAt(20.0));
    EXPECT_EQ(b.criteria, a.criteria);
    EXPECT_EQ(b.freight_location, a.freight_location);
    EXPECT_EQ(b.track.rail_joints.size(), a.track.rail_joints.size());
    ASSERT_EQ(b.track.perturbations.size(), a.track.perturbations.size());
    for (std::size_t i = 0; i < a.track.perturbations.size(); ++i) {
      EXPECT_EQ(b.track.perturbations[i].amplitude_in, a.track.perturbations[i].amplitude_in);
      EXPECT_EQ(b.track.perturbations[i].length_in, a.track.perturbations[i].length_in);
    }
  }
}

/// The error of loading `text` as a regime (file r.yaml), with the shipped criteria.
std::string regimeError(const std::string& text) {
  const CriteriaSet criteria = loadCriteria(models("criteria/service_worthiness.yaml"));
  test::TempDir dir;
  test::writeText(dir.file("r.yaml"), text);
  try {
    loadRegime(dir.file("r.yaml"), &criteria);
  } catch (const Error& e) {
    const std::string m = e.what();
    return m.substr(m.find("r.yaml"));
  }
  return "(no error)";
}
std::string criteriaError(const std::string& text) {
  test::TempDir dir;
  test::writeText(dir.file("c.yaml"), text);
  try {
    loadCriteria(dir.file("c.yaml"));
  } catch (const Error& e) {
    const std::string m = e.what();
    return m.substr(m.find("c.yaml"));
  }
  return "(no error)";
}

const std::string& bumpRegime() {
  static const std::string t = test::readText(models("regimes/single_bump.yaml"));
  return t;
}
const std::string& criteriaText() {
  static const std::string t = test::readText(models("criteria/service_worthiness.yaml"));
  return t;
}

TEST(SuiteFiles, BadRegimesNameTheFileAndKey) {
  EXPECT_EQ(regimeError(bumpRegime() + "speed_mph: 20\n"),
            "r.yaml: speed_mph: unknown key (expected one of: schema, name, description, track, speeds_mph, run, "
            "output_interval_s, freight_location, initial_equilibrium, criteria)");
  EXPECT_EQ(regimeError(test::replaced(bumpRegime(), "{min: 10, max: 70, step: 5}", "{min: 70, max: 10, step: 5}")),
            "r.yaml: speeds_mph.max: expected a speed no less than min (70 mph): the speed range is empty, got 10");
  EXPECT_EQ(regimeError(test::replaced(bumpRegime(), "criteria: [wheel_unloading,", "criteria: [wheel_unlaoding,")),
            "r.yaml: criteria: expected criteria of " + models("criteria/service_worthiness.yaml") +
                " (carbody_roll, wheel_unloading, truck_side_unloading, wheel_lv, truck_side_lv, suspension_travel, "
                "centerplate_separation, sidebearing_load, carbody_vertical_accel, carbody_lateral_accel, "
                "freight_vertical_accel, freight_lateral_accel), got \"wheel_unlaoding\"");
  // a window (50 ms) longer than the shortest run (0.01 s)
  EXPECT_EQ(regimeError(test::replaced(bumpRegime(), "run: {mode: distance, distance_ft: 115, settle_s: 3}",
                                       "run: {mode: duration, duration_s: 0.01}")),
            "r.yaml: criteria: criterion wheel_unloading has a window of 0.05 s (" +
                models("criteria/service_worthiness.yaml") +
                ": criteria.wheel_unloading.window_s), longer than this regime's shortest run (0.01 s)");
  EXPECT_EQ(regimeError(test::replaced(bumpRegime(), "run: {mode: distance, distance_ft: 115, settle_s: 3}",
                                       "run: {mode: steady_state, channel: carbody_roll_deg, tolerance: 0.02, "
                                       "cycles: 4, max_duration_s: 10}")),
            "r.yaml: run.mode: expected duration or distance: steady_state needs a periodic track (rail joints "
            "without a ramp, an end or a number of cycles)");
}

TEST(SuiteFiles, BadCriteriaNameTheFileAndKey) {
  EXPECT_EQ(criteriaError(test::replaced(criteriaText(), "quantity: wheel_load_fraction", "quantity: wheel_load")),
            "c.yaml: criteria.wheel_unloading.quantity: expected one of: carbody_roll_deg, wheel_load_fraction, "
            "truck_side_load_fraction, wheel_lv, truck_side_lv, suspension_travel_fraction, centerplate_separation, "
            "sidebearing_load_lb, carbody_vertical_accel_g, carbody_lateral_accel_g, freight_vertical_accel_g, "
            "freight_lateral_accel_g, freight_longitudinal_accel_g; got \"wheel_load\"");
  EXPECT_EQ(criteriaError(test::replaced(criteriaText(), "    window_s: 0.05", "    window: 0.05", "wheel_unloading:")),
            "c.yaml: criteria.wheel_unloading.window: unknown key (expected one of: quantity, evaluation, window_s, "
            "limit, source, description)");
  EXPECT_EQ(criteriaError(test::replaced(criteriaText(), "evaluation: peak_to_peak", "evaluation: window_minimum")),
            "c.yaml: criteria.carbody_roll.evaluation: expected one of peak_to_peak, peak for quantity "
            "carbody_roll_deg, got \"window_minimum\"");
  EXPECT_EQ(criteriaError(test::replaced(criteriaText(), "limit: 0.6 ", "limit: low ")),
            "c.yaml: criteria.truck_side_lv.limit: expected a number or none (reported, not judged), got \"low\"");
}

TEST(SuiteFiles, ASuiteNamingAMissingRegimeListsTheShippedOnes) {
  test::TempDir dir;
  test::writeText(dir.file("s.yaml"),
                  "schema: railcar-suite-1\nname: s\ncriteria: service_worthiness\nregimes: [no_such]\nnot_modeled: []\n");
  try {
    loadSuite(dir.file("s.yaml"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir.file("s.yaml") + ": regimes: expected a file or a name in " +
                                         modelsDirectory() + "/regimes (harmonic_roll_cfr213, pitch_and_bounce, "
                                         "single_bump, twist_and_roll, yaw_and_sway), got \"no_such\"");
  }
}

}  // namespace
}  // namespace railcar::studies
