// The one table of summary keys (output/SummaryKeys.h): in the enum's order, unique, each
// documented in docs/outputs.md, and the check that the writer's keys are the table's.
#include "output/SummaryKeys.h"

#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "TestPaths.h"
#include "core/Error.h"

namespace railcar {
namespace {

TEST(SummaryKeys, TableInEnumOrderWithUniqueNames) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < summaryKeyTable().size(); ++i) {
    const SummaryKeyInfo& k = summaryKeyTable()[i];
    EXPECT_EQ(static_cast<std::size_t>(k.key), i) << k.name;
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    EXPECT_STRNE(k.meaning, "") << k.name;
  }
  EXPECT_STREQ(summaryKeyName(SummaryKey::MaxRollPpDeg), "max_roll_pp_deg");
}

TEST(SummaryKeys, DocumentedInOutputsMd) {
  std::ifstream in(RAILCAR_SOURCE_DIR "/docs/outputs.md");
  std::stringstream text;
  text << in.rdbuf();
  for (const SummaryKeyInfo& k : summaryKeyTable())
    EXPECT_NE(text.str().find("`" + std::string(k.name) + "`"), std::string::npos)
        << "docs/outputs.md does not document the summary key " << k.name;
}

TEST(SummaryKeys, AKeyOutsideTheTableOrMissingFailsNamingIt) {
  nlohmann::json s;
  for (const SummaryKeyInfo& k : summaryKeyTable())
    if (k.key != SummaryKey::SteadyState) s[k.name] = 1.0;
  s["definitions"] = nlohmann::json::object();
  EXPECT_NO_THROW(checkSummaryKeys(s));
  EXPECT_THROW(checkSummaryKeys(s, /*steady_state=*/true), Error);
  nlohmann::json extra = s;
  extra["max_rol_pp_deg"] = 2.0;
  try {
    checkSummaryKeys(extra);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "summary: key 'max_rol_pp_deg' is not in the table of summary keys (output/SummaryKeys.cpp)");
  }
  nlohmann::json missing = s;
  missing.erase("first_wheel_lift_s");
  try {
    checkSummaryKeys(missing);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "summary: the table's key 'first_wheel_lift_s' was not written");
  }
  s["first_wheel_lift_s"] = nullptr;   // never lifted
  EXPECT_EQ(summaryNumber(s, SummaryKey::FirstWheelLiftS, -1.0), -1.0);
  EXPECT_EQ(summaryNumber(s, SummaryKey::MaxRollPpDeg), 1.0);
  EXPECT_THROW(summaryValue(nlohmann::json::object(), SummaryKey::MaxRollPpDeg), Error);
}

}  // namespace
}  // namespace railcar
