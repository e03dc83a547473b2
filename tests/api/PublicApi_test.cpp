// The public C++ API (include/railcar/, docs/library.md): overrides by dotted key change what
// they name and pass the loaders' checks; a run through the API is the CLI's run.
#include "railcar/railcar.h"

#include <functional>

#include <gtest/gtest.h>

#include "model/VehicleLoader.h"

namespace railcar {
namespace {

const Overrides kShort = {{"scenario.duration_s", "0.3"}};

TEST(PublicApi, OverridesChangeTheKeysTheyName) {
  const VehicleParameters shipped = loadVehicleFile();
  const VehicleParameters light = loadVehicleFile("", {{"carbody.weight_lb", "150000"}});
  EXPECT_DOUBLE_EQ(shipped.carbody.weight_lb, 206000.0);
  EXPECT_DOUBLE_EQ(light.carbody.weight_lb, 150000.0);
  EXPECT_EQ(light.source_file, shipped.source_file);
  const Scenario fast = loadScenarioFile("rocking", shipped, {{"speed_mph", "30"}});
  const Scenario same = loadScenarioFile("rocking", shipped, {{"scenario.speed_mph", "30"}});
  EXPECT_DOUBLE_EQ(fast.speed_mph, 30.0);
  EXPECT_DOUBLE_EQ(same.speed_mph, 30.0);
  EXPECT_EQ(fast.source_file, resolveScenarioPath("rocking"));
  const Model m = loadModelFiles("", "rocking", {{"carbody.weight_lb", "150000"}, {"scenario.speed_mph", "30"}});
  EXPECT_DOUBLE_EQ(m.vehicle->carbody.weight_lb, 150000.0);
  EXPECT_DOUBLE_EQ(m.scenario->speed_mph, 30.0);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(PublicApi, BadKeysAndValuesNameTheKey) {
  const std::string boxcar = resolveVehiclePath("");
  EXPECT_EQ(errorOf([] { loadVehicleFile("", {{"carbody.weight_lbs", "1"}}); }),
            "carbody.weight_lbs: not a parameter of " + boxcar +
                " (expected the dotted path of a number or keyword in that file, e.g. "
                "suspension.travel_to_solid_in or scenario.initial_equilibrium)");
  EXPECT_EQ(errorOf([] { loadVehicleFile("", {{"scenario.speed_mph", "30"}}); }),
            "scenario.speed_mph: a scenario key; give it to the scenario's overrides");
  // a value the loader refuses: the loader's message after the key and value
  const std::string bad = errorOf([] { loadVehicleFile("", {{"carbody.weight_lb", "heavy"}}); });
  EXPECT_EQ(bad.rfind("carbody.weight_lb = heavy: ", 0), 0u) << bad;
  EXPECT_EQ(errorOf([] { loadModelFiles("", "rocking", {{"scenario.speed_mhp", "3"}}); }).rfind("scenario.speed_mhp: ", 0),
            0u);
}

TEST(PublicApi, ARunIsTheEnginesRun) {
  const Model m = loadModelFiles("", "rocking", kShort);
  RunOptions o;
  o.engine = "closedform";
  const RunResult api = runModel(m, o);
  auto engine = makeEngine("closedform", *m.vehicle, *m.scenario);
  const RunResult direct =
      simulate(*engine, *m.scenario, defaultIntegratorOptions("closedform"), {}, runControlFor(*m.scenario, *m.vehicle));
  ASSERT_EQ(api.series.size(), direct.series.size());
  EXPECT_EQ(api.final_state, direct.final_state);
  EXPECT_EQ(summarizeRun(api).dump(), summarizeRun(direct).dump());
  EXPECT_EQ(integratorOptionsFor(o).relative_tolerance, 1e-5);   // the engine's default
  o.relative_tolerance = 1e-6;
  EXPECT_EQ(integratorOptionsFor(o).absolute_tolerance, 1e-8);
  EXPECT_STREQ(libraryVersion(), RAILCAR_VERSION);
}

}  // namespace
}  // namespace railcar
