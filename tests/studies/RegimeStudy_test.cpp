// The static reference of the criteria (studies/RegimeStudy.h levelTrackReference): the
// equilibrium on level track even when the case's track is not level at t = 0.
#include "studies/RegimeStudy.h"

#include <gtest/gtest.h>

#include "support/ShippedModels.h"

namespace railcar::studies {
namespace {

TEST(RegimeStudy, StaticReferenceIsOnLevelTrackWhateverTheCasesTrack) {
  // the rocking scenario's half-staggered joints raise some rails by up to 3/4 in at t = 0
  const test_support::ShippedCase c = test_support::loadShipped("rocking");
  StudyOptions o;
  o.engine = "closedform";
  const StaticReference ref = levelTrackReference(c.scenario, c.vehicle, o);
  const VehicleParameters& v = c.vehicle;
  // vertical equilibrium: the eight wheel loads carry the whole car (C-4 weights)
  const double weight = v.carbody.weight_lb + v.freight.weight_lb + 2.0 * (v.bolster.weight_lb + v.truck.weight_lb);
  double sum = 0.0;
  for (const char* w : {"front_lead_left", "front_lead_right", "front_trail_left", "front_trail_right", "rear_lead_left",
                        "rear_lead_right", "rear_trail_left", "rear_trail_right"})
    sum += ref.values.at(std::string("wheel_") + w + "_lb");
  EXPECT_NEAR(sum, weight, 1e-6 * weight);
  // level track, freight on the roof centerline: left and right alike, front and rear alike
  // (the freight's 150 lb sits at the CG in plan), so every wheel carries an eighth
  EXPECT_NEAR(ref.values.at("wheel_front_lead_left_lb"), weight / 8.0, 1e-3 * weight / 8.0);
  EXPECT_NEAR(ref.values.at("wheel_rear_trail_right_lb"), weight / 8.0, 1e-3 * weight / 8.0);
  EXPECT_NEAR(ref.values.at("wheel_front_lead_left_lateral_lb"), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(ref.travel_to_solid_in, v.suspension.travel_to_solid_in);
}

}  // namespace
}  // namespace railcar::studies
