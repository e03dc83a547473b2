// The engine table (src/engines/EngineRegistry.h): every entry builds an engine that answers to
// its names, the one default tolerance per engine, the errors, and the layering it exists for
// (sim/ names no engine).
#include "engines/EngineRegistry.h"

#include <fstream>
#include <filesystem>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "TestPaths.h"
#include "core/Error.h"
#include "core/InputSpelling.h"
#include "support/ShippedModels.h"

namespace railcar {
namespace {

TEST(EngineRegistry, NamesInTableOrder) {
  EXPECT_EQ(engineNames(), (std::vector<std::string>{"closedform", "simbody", "compiled"}));
  EXPECT_EQ(engineNameList(), "closedform, simbody, compiled");
  EXPECT_EQ(defaultToleranceList(), "1e-05 for closedform, 1e-05 for simbody (1e-06 with friction_wedge), 1e-05 for compiled");
}

TEST(EngineRegistry, EveryEntryBuildsAnEngineThatAnswersToItsName) {
  const test_support::ShippedCase c = test_support::loadShipped("rocking");
  for (const EngineInfo& info : engineRegistry()) {
    auto engine = makeEngine(info.name, c.vehicle, c.scenario);
    EXPECT_EQ(engine->name(), info.run_names.front());
    EXPECT_EQ(&engineInfo(engine->name()), &info);
    EXPECT_EQ(engine->numCoordinates(), 27) << info.name;
  }
  EngineSettings corrected;
  corrected.closedform_variant = ClosedFormVariant::Corrected;
  auto engine = makeEngine("closedform", c.vehicle, c.scenario, corrected);
  EXPECT_EQ(engine->name(), "closedform-corrected");
  // a run name is a label, not a name to build from
  EXPECT_THROW(makeEngine("closedform-corrected", c.vehicle, c.scenario), Error);
}

TEST(EngineRegistry, OneDefaultTolerancePerEngineAlsoForItsVariants) {
  EXPECT_EQ(defaultRelativeTolerance("closedform"), 1e-5);
  EXPECT_EQ(defaultRelativeTolerance("closedform-corrected"), 1e-5);
  EXPECT_EQ(defaultRelativeTolerance("simbody"), 1e-5);
  const IntegratorOptions o = defaultIntegratorOptions("simbody");
  EXPECT_EQ(o.relative_tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(o.absolute_tolerance, 1e-7);
  EXPECT_EQ(o.kind, IntegratorKind::DormandPrince45);
}

TEST(EngineRegistry, UnknownNamesAreErrorsListingTheTable) {
  try {
    defaultRelativeTolerance("simbdy");
    FAIL();
  } catch (const ArgumentError& e) {
    // the library names no flag: the CLI prefixes "--engine: ", Python "engine: " (core/InputSpelling.h)
    EXPECT_STREQ(e.what(), "unknown engine 'simbdy' (expected: closedform, simbody, compiled)");
    EXPECT_EQ(e.argument(), "engine");
    EXPECT_EQ(argumentMessage(e), "engine: unknown engine 'simbdy' (expected: closedform, simbody, compiled)");
  }
  EXPECT_THROW(registeredEngine("closedform-corrected"), ArgumentError);   // a run name, not a registered one
  EXPECT_EQ(engineOption("closedform_variant").values, (std::vector<std::string>{"paper", "corrected"}));
  try {
    engineOption("closedform_varient");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown engine option 'closedform_varient'");
  }
}

TEST(EngineRegistry, TheRigidOnlyEngineRefusesAFlexibleCarBody) {
  test_support::ShippedCase c = test_support::loadShipped("rocking");
  c.vehicle.carbody.model = CarBodyModel::Beam;
  for (const EngineInfo& info : engineRegistry()) {
    const bool builds = std::find(info.carbody_models.begin(), info.carbody_models.end(), CarBodyModel::Beam) !=
                        info.carbody_models.end();
    if (!builds) EXPECT_THROW(makeEngine(info.name, c.vehicle, c.scenario), Error) << info.name;
  }
}

/// The layering the table exists for: no file of src/sim/ includes an engine's folder, the table or a higher layer.
TEST(EngineRegistry, SimNamesNoEngine) {
  const std::regex engine_include(R"(#include\s+"(closedform|simbody|compiled|engines|analysis|studies|app)/)");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RAILCAR_SOURCE_DIR "/src/sim")) {
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_FALSE(std::regex_search(text.str(), engine_include)) << entry.path();
    ++files;
  }
  EXPECT_GE(files, 4);
}

}  // namespace
}  // namespace railcar

// The one exception of the table (docs/performance.md "Simbody's stick-slip wedges at the default
// tolerance"): Simbody's friction_wedge runs at 1e-6, every other engine and damping model at the
// engine's one default; the help texts say so.
TEST(EngineRegistry, DampingModelTolerances) {
  using railcar::DampingModel;
  EXPECT_EQ(railcar::defaultRelativeTolerance("simbody", DampingModel::FrictionWedge), 1e-6);
  EXPECT_EQ(railcar::defaultRelativeTolerance("simbody", DampingModel::Viscous), 1e-5);
  EXPECT_EQ(railcar::defaultRelativeTolerance("simbody", DampingModel::Coulomb), 1e-5);
  EXPECT_EQ(railcar::defaultRelativeTolerance("closedform", DampingModel::FrictionWedge), 1e-5);
  EXPECT_EQ(railcar::defaultRelativeTolerance("closedform-corrected", DampingModel::FrictionWedge), 1e-5);
  const railcar::IntegratorOptions o = railcar::defaultIntegratorOptions("simbody", DampingModel::FrictionWedge);
  EXPECT_EQ(o.relative_tolerance, 1e-6);
  EXPECT_EQ(o.absolute_tolerance, 1e-8);   // the help texts' list: NamesInTableOrder
}
