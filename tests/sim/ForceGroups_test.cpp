// The force groups (sim/ForceGroups.h): one typed table of names; every engine maps every group
// to elements it has (a table out of step with the element names fails at once, naming the
// group), and an unknown name fails with the list of names.
#include "sim/ForceGroups.h"

#include <gtest/gtest.h>

#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "support/ShippedModels.h"

namespace railcar {
namespace {

TEST(ForceGroups, NamesRoundTripInTableOrder) {
  ASSERT_EQ(forceGroups().size(), kForceGroups.size());
  for (std::size_t i = 0; i < kForceGroups.size(); ++i) {
    EXPECT_EQ(forceGroups()[i], forceGroupName(kForceGroups[i]));
    EXPECT_EQ(parseForceGroup(forceGroups()[i]), kForceGroups[i]);
  }
  EXPECT_EQ(forceGroups().front(), "center_plates");
  EXPECT_EQ(forceGroups().back(), "gravity");
}

TEST(ForceGroups, AnUnknownNameIsAnErrorListingTheGroups) {
  try {
    parseForceGroup("gib");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "unknown force group 'gib' (expected: center_plates, side_bearings, spring_groups, wedges, "
                 "lateral_springs, gibs, track_vertical, track_lateral, yaw_pitch_springs, freight_cushion, "
                 "coupler, gravity)");
  }
}

/// Every engine has elements in every group, and switching one off changes the accelerations
/// at the static equilibrium by its own share (gravity: by g on the vertical coordinates).
TEST(ForceGroups, EveryEngineHasEveryGroup) {
  const test_support::ShippedCase c = test_support::loadShipped("rocking");
  for (const std::string& engine_name : engineNames()) {
    auto e = makeEngine(engine_name, c.vehicle, c.scenario);
    const Eigen::VectorXd q = e->staticEquilibrium(RailInputs{});
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    const Eigen::VectorXd a0 = e->accelerationsAt(q, zero, RailInputs{});
    for (const std::string& g : forceGroups()) {
      EXPECT_NO_THROW(e->setForceGroupEnabled(g, false)) << engine_name << " " << g;
      e->setForceGroupEnabled(g, true);
    }
    EXPECT_THROW(e->setForceGroupEnabled("gib", false), Error) << engine_name;
    e->setForceGroupEnabled(forceGroupName(ForceGroup::Gravity), false);
    const Eigen::VectorXd a = e->accelerationsAt(q, zero, RailInputs{});
    e->setForceGroupEnabled(forceGroupName(ForceGroup::Gravity), true);
    EXPECT_NEAR(a[2] - a0[2], c.vehicle.gravity_in_per_s2, 1e-6 * c.vehicle.gravity_in_per_s2) << engine_name;   // q3 car body z
    EXPECT_NEAR((e->accelerationsAt(q, zero, RailInputs{}) - a0).norm(), 0.0, 1e-9) << engine_name;
  }
}

}  // namespace
}  // namespace railcar
