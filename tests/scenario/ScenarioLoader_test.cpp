// loadScenario, the model-file lookup, the freight-location presets and the
// command-line overrides: shipped files load with their numbers, and every class
// of bad input is rejected with an exact, complete message.
#include "TestPaths.h"
#include "scenario/ScenarioLoader.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "core/Error.h"
#include "model/VehicleLoader.h"
#include "support/TempFiles.h"

namespace railcar {
namespace {

const std::string kModels = RAILCAR_SOURCE_DIR "/models";
const std::string kRocking = kModels + "/scenarios/rocking.yaml";
const std::string kBounce = kModels + "/scenarios/bounce.yaml";

const VehicleParameters& boxcar() {
  static const VehicleParameters vehicle = loadVehicle(kModels + "/boxcar70.yaml");
  return vehicle;
}

/// Unsets RAILCAR_MODELS_DIR for the test and restores it afterwards.
class ModelFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* dir = std::getenv("RAILCAR_MODELS_DIR")) saved_ = dir;
    unsetenv("RAILCAR_MODELS_DIR");
  }
  void TearDown() override {
    if (saved_) setenv("RAILCAR_MODELS_DIR", saved_->c_str(), 1);
    else unsetenv("RAILCAR_MODELS_DIR");
  }
  std::optional<std::string> saved_;
};

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// ---- shipped scenarios

TEST(ScenarioLoader, RockingLoads) {
  const Scenario s = loadScenario(kRocking, boxcar());
  EXPECT_EQ(s.name, "rocking");
  EXPECT_EQ(s.source_file, kRocking);
  EXPECT_DOUBLE_EQ(s.speed_mph, 17.5);
  EXPECT_DOUBLE_EQ(s.duration_s, 15.0);
  EXPECT_DOUBLE_EQ(s.output_interval_s, 0.005);
  EXPECT_EQ(s.initial_equilibrium, InitialEquilibrium::TrackAtStart);
  ASSERT_EQ(s.track.rail_joints.size(), 1u);
  EXPECT_TRUE(s.track.measured.empty() && s.track.random.empty() && s.track.perturbations.empty());
  EXPECT_EQ(s.track.rail_joints.at(0).stagger, JointStagger::HalfStaggered);
  EXPECT_DOUBLE_EQ(s.track.rail_joints.at(0).amplitude_in, 0.75);
  EXPECT_EQ(s.track.rail_joints.at(0).amplitude_ramp_in_per_s, 0.0);
  EXPECT_EQ(s.track.rail_joints.at(0).input_end_s, 0.0);
  EXPECT_DOUBLE_EQ(s.track.rail_joints.at(0).lateral_to_vertical_ratio, 0.5);
  EXPECT_EQ(s.coupler.amplitude_in, 0.0);
  EXPECT_EQ(s.coupler.frequency_hz, 0.0);
  EXPECT_EQ(s.freight.name, "roof");
  EXPECT_EQ(s.freight.lateral_in, 0.0);
  EXPECT_EQ(s.freight.longitudinal_in, 0.0);
  EXPECT_DOUBLE_EQ(s.freight.vertical_in, 48.0);
}

TEST(ScenarioLoader, BounceLoads) {
  const Scenario s = loadScenario(kBounce, boxcar());
  EXPECT_EQ(s.name, "bounce");
  EXPECT_DOUBLE_EQ(s.speed_mph, 60.0);
  EXPECT_DOUBLE_EQ(s.duration_s, 3.0);
  EXPECT_DOUBLE_EQ(s.output_interval_s, 0.0025);
  EXPECT_EQ(s.track.rail_joints.at(0).stagger, JointStagger::InPhase);
  EXPECT_DOUBLE_EQ(s.track.rail_joints.at(0).amplitude_in, 1.5);
  EXPECT_DOUBLE_EQ(s.track.rail_joints.at(0).amplitude_ramp_in_per_s, 2.0);
  EXPECT_DOUBLE_EQ(s.track.rail_joints.at(0).input_end_s, 1.728);
  EXPECT_EQ(s.track.rail_joints.at(0).lateral_to_vertical_ratio, 0.0);
  EXPECT_EQ(s.freight.name, "cg");
  EXPECT_EQ(s.freight.vertical_in, 0.0);
}

// ---- freight-location presets

TEST(FreightLocationPreset, PaperLocations) {
  const FreightLocation cg = freightLocationPreset("cg", boxcar());
  EXPECT_EQ(cg.name, "cg");
  EXPECT_EQ(cg.lateral_in, 0.0);
  EXPECT_EQ(cg.longitudinal_in, 0.0);
  EXPECT_EQ(cg.vertical_in, 0.0);
  const FreightLocation roof = freightLocationPreset("roof", boxcar());
  EXPECT_EQ(roof.name, "roof");
  EXPECT_EQ(roof.longitudinal_in, 0.0);
  EXPECT_DOUBLE_EQ(roof.vertical_in, 48.0);  // section 7.2: 4 ft above the car-body CG
  const FreightLocation front = freightLocationPreset("front_floor", boxcar());
  EXPECT_EQ(front.name, "front_floor");
  EXPECT_EQ(front.lateral_in, 0.0);
  EXPECT_DOUBLE_EQ(front.longitudinal_in, 331.2);  // output_points.end_from_cg_in
  EXPECT_DOUBLE_EQ(front.vertical_in, -70.0);      // -output_points.floor_below_cg_in
  for (const std::string& name : freightLocationPresetNames())
    EXPECT_EQ(freightLocationPreset(name, boxcar()).name, name);
}

TEST(FreightLocationPreset, UnknownName) {
  EXPECT_EQ(errorOf([] { freightLocationPreset("attic", boxcar()); }),
            "unknown freight location \"attic\" (expected one of: cg, roof, front_floor)");
}

// ---- finding the files

TEST_F(ModelFiles, ModelsDirectory) {
  EXPECT_EQ(modelsDirectory(), kModels);
  setenv("RAILCAR_MODELS_DIR", "/elsewhere/models", 1);
  EXPECT_EQ(modelsDirectory(), "/elsewhere/models");
  EXPECT_EQ(resolveVehiclePath(""), "/elsewhere/models/boxcar70.yaml");
}

TEST_F(ModelFiles, VehiclePath) {
  EXPECT_EQ(resolveVehiclePath(""), kModels + "/boxcar70.yaml");
  EXPECT_EQ(resolveVehiclePath("my/car.yaml"), "my/car.yaml");  // as given: the loader reports a missing file
}

TEST_F(ModelFiles, ScenarioByNameOrPath) {
  EXPECT_EQ(resolveScenarioPath("rocking"), kRocking);
  EXPECT_EQ(resolveScenarioPath(kBounce), kBounce);
}

TEST_F(ModelFiles, UnknownScenarioListsTheAvailableOnes) {
  test::TempDir models;
  std::filesystem::create_directory(models.file("scenarios"));
  test::writeText(models.file("scenarios/b.yaml"), "");
  test::writeText(models.file("scenarios/a.yaml"), "");
  test::writeText(models.file("scenarios/notes.txt"), "");
  setenv("RAILCAR_MODELS_DIR", models.path().c_str(), 1);
  const std::string dir = models.path() + "/scenarios";

  EXPECT_EQ(resolveScenarioPath("b"), dir + "/b.yaml");
  EXPECT_EQ(errorOf([] { resolveScenarioPath("rocking"); }),
            "scenario \"rocking\": no such file and no such scenario in " + dir + " (available: a, b)");
  EXPECT_EQ(errorOf([] { resolveScenarioPath("runs/rocking.yaml"); }),
            "scenario \"runs/rocking.yaml\": no such file (scenarios in " + dir + ": a, b)");
  EXPECT_EQ(errorOf([] { resolveScenarioPath("scenarios"); }),  // a folder is not a scenario
            "scenario \"scenarios\": no such file and no such scenario in " + dir + " (available: a, b)");

  setenv("RAILCAR_MODELS_DIR", models.file("empty").c_str(), 1);
  EXPECT_EQ(errorOf([] { resolveScenarioPath("a"); }),
            "scenario \"a\": no such file and no such scenario in " + models.path() +
                "/empty/scenarios (available: none)");
}

// ---- bad scenario files

/// Writes edited versions of the shipped rocking scenario and loads them.
class BadScenario : public ::testing::Test {
 protected:
  /// The message of loading `text` as a scenario file ("loaded" if it loads).
  std::string errorOf(const std::string& text) {
    test::writeText(path_, text);
    try {
      loadScenario(path_, boxcar());
    } catch (const InputError& e) {
      return e.what();
    }
    return "loaded";
  }
  std::string errorOfEdit(const std::string& from, const std::string& to, const std::string& after = "") {
    return errorOf(test::replaced(shipped_, from, to, after));
  }
  Scenario loadEdit(const std::string& from, const std::string& to, const std::string& after = "") {
    test::writeText(path_, test::replaced(shipped_, from, to, after));
    return loadScenario(path_, boxcar());
  }
  std::string message(const std::string& field, const std::string& text) const {
    return path_ + ": " + field + ": " + text;
  }

  const std::string shipped_ = test::readText(kRocking);
  test::TempDir dir_;
  const std::string path_ = dir_.file("scenario.yaml");
};

TEST_F(BadScenario, MissingFileAndSyntaxError) {
  const std::string missing = dir_.file("none.yaml");
  EXPECT_EQ(railcar::errorOf([&] { loadScenario(missing, boxcar()); }), missing + ": file: does not exist");
  // Line 8 opens a list that is never closed; the parser notices on line 9.
  EXPECT_EQ(errorOfEdit("speed_mph: 17.5", "speed_mph: [17.5"),
            message("line 9, column 1", "YAML syntax error: end of sequence flow not found"));
}

TEST_F(BadScenario, WrongSchema) {
  EXPECT_EQ(errorOfEdit("schema: railcar-scenario-1", "schema: railcar-scenario"),
            message("schema", "expected \"railcar-scenario-1\", got \"railcar-scenario\""));
  EXPECT_EQ(errorOf(test::readText(kModels + "/boxcar70.yaml")),
            message("schema", "expected \"railcar-scenario-1\", got \"railcar-vehicle-1\""));
}

TEST_F(BadScenario, MissingKey) {
  EXPECT_EQ(errorOfEdit("duration_s: 15.0", "# duration_s"), message("duration_s", "missing required key"));
  EXPECT_EQ(errorOfEdit("input_end_s: 0", "# input_end_s"), message("track.input_end_s", "missing required key"));
  EXPECT_EQ(errorOf(shipped_.substr(0, shipped_.find("coupler:"))), message("coupler", "missing required key"));
}

TEST_F(BadScenario, UnknownKey) {
  EXPECT_EQ(errorOfEdit("amplitude_in: 0.75", "amplitude: 0.75"),
            message("track.amplitude",
                    "unknown key (expected one of: stagger, amplitude_in, amplitude_ramp_in_per_s, "
                    "input_end_s, lateral_to_vertical_ratio)"));
  EXPECT_EQ(errorOfEdit("speed_mph: 17.5", "speed_mph: 17.5\nspeed_kmh: 28"),
            message("speed_kmh",
                    "unknown key (expected one of: schema, name, speed_mph, duration_s, "
                    "output_interval_s, initial_equilibrium, freight_location, track, coupler)"));
}

TEST_F(BadScenario, WrongType) {
  EXPECT_EQ(errorOfEdit("speed_mph: 17.5", "speed_mph: fast"),
            message("speed_mph", "expected a number from 1 to 150 mph (speeds a freight car runs), got \"fast\""));
  EXPECT_EQ(errorOfEdit("duration_s: 15.0", "duration_s: [12]"),
            message("duration_s", "expected a number from 0.001 to 3600 s (at most one hour of simulated time), got a list"));
  EXPECT_EQ(errorOfEdit("frequency_hz: 0", "frequency_hz: '0'"),
            message("coupler.frequency_hz", "expected a number >= 0 (Hz), got the string \"0\""));
}

TEST_F(BadScenario, Ranges) {
  EXPECT_EQ(errorOfEdit("speed_mph: 17.5", "speed_mph: 0"),
            message("speed_mph", "expected a number from 1 to 150 mph (speeds a freight car runs), got 0"));
  EXPECT_EQ(errorOfEdit("duration_s: 15.0", "duration_s: -1"),
            message("duration_s", "expected a number from 0.001 to 3600 s (at most one hour of simulated time), got -1"));
  EXPECT_EQ(errorOfEdit("output_interval_s: 0.005", "output_interval_s: 0"),
            message("output_interval_s", "expected a number from 1e-05 to 3600 s (10 us up to the longest run), got 0"));
  EXPECT_EQ(errorOfEdit("output_interval_s: 0.005", "output_interval_s: 20"),
            message("output_interval_s", "expected a positive number (s) no greater than duration_s = 15, got 20"));
  // the sample count and the output size (issue 15: 1e7 s at 0.005 s, 2e9 samples, ~1.3 TB)
  EXPECT_EQ(errorOfEdit("output_interval_s: 0.005", "output_interval_s: 0.00001"),
            message("duration_s",
                    "duration 15 s / output interval 1e-05 s = 1500001 samples, about 2117 MB of timeseries.csv and "
                    "996 MB of memory; at most 1e+06 samples (raise output_interval_s or shorten the run)"));
  EXPECT_EQ(errorOfEdit("amplitude_in: 0.75", "amplitude_in: -0.75"),
            message("track.amplitude_in", "expected a number >= 0 (in), got -0.75"));
  EXPECT_EQ(errorOfEdit("amplitude_ramp_in_per_s: 0", "amplitude_ramp_in_per_s: -2"),
            message("track.amplitude_ramp_in_per_s", "expected a number >= 0 (in/s), got -2"));
  EXPECT_EQ(errorOfEdit("input_end_s: 0", "input_end_s: -1.728"),
            message("track.input_end_s", "expected a number >= 0 (s), got -1.728"));
  EXPECT_EQ(errorOfEdit("lateral_to_vertical_ratio: 0.5", "lateral_to_vertical_ratio: -0.5"),
            message("track.lateral_to_vertical_ratio", "expected a number >= 0, got -0.5"));
  EXPECT_EQ(errorOfEdit("amplitude_in: 0", "amplitude_in: -1", "coupler:"),
            message("coupler.amplitude_in", "expected a number >= 0 (in), got -1"));
  EXPECT_EQ(errorOfEdit("frequency_hz: 0", "frequency_hz: -1"),
            message("coupler.frequency_hz", "expected a number >= 0 (Hz), got -1"));
  EXPECT_EQ(errorOfEdit("amplitude_in: 0", "amplitude_in: 0.5", "coupler:"),
            message("coupler.frequency_hz", "expected a positive number (Hz) when coupler.amplitude_in > 0, got 0"));

  test::writeText(path_, test::replaced(test::replaced(shipped_, "amplitude_in: 0", "amplitude_in: 0.5", "coupler:"),
                                        "frequency_hz: 0", "frequency_hz: 2"));
  const Scenario s = loadScenario(path_, boxcar());
  EXPECT_DOUBLE_EQ(s.coupler.amplitude_in, 0.5);
  EXPECT_DOUBLE_EQ(s.coupler.frequency_hz, 2.0);
  EXPECT_DOUBLE_EQ(loadEdit("output_interval_s: 0.005", "output_interval_s: 15").output_interval_s, 15.0);
}

TEST_F(BadScenario, BadEnum) {
  EXPECT_EQ(errorOfEdit("stagger: half_staggered", "stagger: staggered"),
            message("track.stagger", "expected one of: half_staggered, in_phase; got \"staggered\""));
  EXPECT_EQ(errorOfEdit("initial_equilibrium: track_at_start", "initial_equilibrium: 1"),
            message("initial_equilibrium", "expected one of: track_at_start, level_track; got 1"));
  EXPECT_EQ(loadEdit("initial_equilibrium: track_at_start", "initial_equilibrium: level_track").initial_equilibrium,
            InitialEquilibrium::LevelTrack);
}

TEST_F(BadScenario, FreightLocation) {
  const std::string expected =
      "expected one of: cg, roof, front_floor, or a mapping with keys lateral_in, longitudinal_in, "
      "vertical_in; got ";
  EXPECT_EQ(errorOfEdit("freight_location: roof", "freight_location: attic"),
            message("freight_location", expected + "\"attic\""));
  EXPECT_EQ(errorOfEdit("freight_location: roof", "freight_location: [0, 0, 48]"),
            message("freight_location", expected + "a list"));
  EXPECT_EQ(errorOfEdit("freight_location: roof", "freight_location: {lateral_in: 0, vertical_in: 48}"),
            message("freight_location.longitudinal_in", "missing required key"));
  EXPECT_EQ(errorOfEdit("freight_location: roof",
                        "freight_location: {lateral_in: 0, longitudinal_in: 0, vertical_in: 48, x_in: 1}"),
            message("freight_location.x_in",
                    "unknown key (expected one of: lateral_in, longitudinal_in, vertical_in)"));
  EXPECT_EQ(errorOfEdit("freight_location: roof",
                        "freight_location: {lateral_in: 0, longitudinal_in: up, vertical_in: 48}"),
            message("freight_location.longitudinal_in", "expected a number (in), got \"up\""));

  const FreightLocation custom =
      loadEdit("freight_location: roof", "freight_location: {lateral_in: 10, longitudinal_in: -100, vertical_in: -2.5}")
          .freight;
  EXPECT_EQ(custom.name, "custom");
  EXPECT_DOUBLE_EQ(custom.lateral_in, 10.0);
  EXPECT_DOUBLE_EQ(custom.longitudinal_in, -100.0);
  EXPECT_DOUBLE_EQ(custom.vertical_in, -2.5);

  const FreightLocation front = loadEdit("freight_location: roof", "freight_location: front_floor").freight;
  EXPECT_EQ(front.name, "front_floor");
  EXPECT_DOUBLE_EQ(front.longitudinal_in, 331.2);
  EXPECT_DOUBLE_EQ(front.vertical_in, -70.0);
}

// ---- command-line overrides

TEST(ScenarioOverrides, Applied) {
  Scenario s = loadScenario(kRocking, boxcar());
  applyScenarioOverrides(s, 30.0, 2.0, "front_floor", boxcar());
  EXPECT_DOUBLE_EQ(s.speed_mph, 30.0);
  EXPECT_DOUBLE_EQ(s.duration_s, 2.0);
  EXPECT_EQ(s.freight.name, "front_floor");
  EXPECT_DOUBLE_EQ(s.freight.longitudinal_in, 331.2);

  Scenario unchanged = loadScenario(kRocking, boxcar());
  applyScenarioOverrides(unchanged, std::nullopt, std::nullopt, "", boxcar());
  EXPECT_DOUBLE_EQ(unchanged.speed_mph, 17.5);
  EXPECT_DOUBLE_EQ(unchanged.duration_s, 15.0);
  EXPECT_EQ(unchanged.freight.name, "roof");
}

TEST(ScenarioOverrides, Rejected) {
  Scenario s = loadScenario(kRocking, boxcar());
  const auto apply = [&](std::optional<double> speed, std::optional<double> duration, const std::string& freight) {
    return errorOf([&] { applyScenarioOverrides(s, speed, duration, freight, boxcar()); });
  };
  EXPECT_EQ(apply(-3.0, std::nullopt, ""), "expected a number from 1 to 150 mph (speeds a freight car runs), got -3");
  EXPECT_EQ(apply(0.0, std::nullopt, ""), "expected a number from 1 to 150 mph (speeds a freight car runs), got 0");
  EXPECT_EQ(apply(std::numeric_limits<double>::infinity(), std::nullopt, ""),
            "expected a number from 1 to 150 mph (speeds a freight car runs), got inf");
  EXPECT_EQ(apply(std::nullopt, 0.0, ""), "expected a number from 0.001 to 3600 s (at most one hour of simulated time), got 0");
  EXPECT_EQ(apply(std::nullopt, 0.001, ""),
            "expected a number no less than the scenario's output_interval_s = 0.005, got 0.001");
  EXPECT_EQ(apply(std::nullopt, std::nullopt, "attic"),
            "expected one of: cg, roof, front_floor; got \"attic\"");
  // A rejected set of overrides changes nothing, even the valid ones.
  EXPECT_EQ(apply(30.0, 2.0, "attic").substr(0, 17), "expected one of: ");
  // the library names its inputs ("speed_mph"), the CLI and Python add their own spelling
  try {
    applyScenarioOverrides(s, -3.0, std::nullopt, "", boxcar());
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_EQ(e.argument(), "speed_mph");
  }
  EXPECT_DOUBLE_EQ(s.speed_mph, 17.5);
  EXPECT_DOUBLE_EQ(s.duration_s, 15.0);
  EXPECT_EQ(s.freight.name, "roof");
}

}  // namespace
}  // namespace railcar
