// The static reference of the criteria (studies/RegimeStudy.h levelTrackReference): the
// equilibrium on level track even when the case's track is not level at t = 0.
#include "studies/RegimeStudy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Error.h"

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

CaseOutcome outcomeAt(double speed_mph, double normalized_margin, bool pass) {
  CaseOutcome o;
  o.result.speed_mph = speed_mph;
  o.result.pass = pass;
  o.result.governing = "roll";
  o.result.normalized_margin = normalized_margin;
  CriterionResult r;
  r.id = "roll";
  r.value = 1.0 / 3.0;
  r.unit = "deg";
  r.component = "carbody";
  r.limit = 6.0;
  r.margin = 6.0 - 1.0 / 3.0;
  r.normalized_margin = normalized_margin;
  r.judged = true;
  r.pass = pass;
  o.result.criteria.push_back(r);
  o.history = TimeSeries({"carbody_roll_deg"});
  o.history.append(0.0, {std::nextafter(0.1, 1.0)});
  o.history.append(0.01, {-1e-300});
  return o;
}

TEST(RegimeStudy, ACaseOutcomeTravelsAsTextBitForBit) {
  const CaseOutcome a = outcomeAt(17.0, 0.1 + 0.2, true);
  const CaseOutcome b = caseOutcomeFromJson(caseOutcomeJson(a));
  EXPECT_EQ(b.result.speed_mph, a.result.speed_mph);
  EXPECT_EQ(b.result.normalized_margin, a.result.normalized_margin);   // == : the same double
  ASSERT_EQ(b.result.criteria.size(), 1u);
  EXPECT_EQ(b.result.criteria[0].value, 1.0 / 3.0);
  EXPECT_EQ(b.result.criteria[0].margin, 6.0 - 1.0 / 3.0);
  EXPECT_EQ(*b.result.criteria[0].limit, 6.0);
  EXPECT_EQ(b.result.criteria[0].component, "carbody");
  ASSERT_EQ(b.history.size(), 2u);
  EXPECT_EQ(b.history.column(0)[0], std::nextafter(0.1, 1.0));
  EXPECT_EQ(b.history.column(0)[1], -1e-300);
  EXPECT_EQ(b.history.time()[1], 0.01);
  EXPECT_THROW(caseOutcomeFromJson("{\"speed_mph\": 1}"), Error);
}

TEST(RegimeStudy, AssemblyPicksTheWorstCaseByMarginThenSpeedAndChecksTheOutcomes) {
  StudyPlan plan;
  RegimeResult rr;
  rr.name = "rock";
  for (double v : {17.0, 18.0, 19.0}) {
    CaseResult c;
    c.speed_mph = v;
    rr.cases.push_back(c);
  }
  plan.result.regimes.push_back(rr);
  for (std::size_t k = 0; k < 3; ++k) {
    StudyCase c;
    c.index = k;
    plan.cases.push_back(c);
  }
  // 18 and 19 mph tie on the smallest margin: the lower speed is the worst case
  const StudyResult r = assembleStudy(plan, {outcomeAt(17.0, 0.5, true), outcomeAt(18.0, -0.25, false),
                                             outcomeAt(19.0, -0.25, false)}, 2, 1.5);
  EXPECT_EQ(r.regimes[0].worst_case, 1u);
  EXPECT_EQ(r.regimes[0].worst_history.column(0)[1], -1e-300);
  EXPECT_FALSE(r.pass);
  EXPECT_TRUE(r.regimes[0].judged);
  EXPECT_EQ(r.cases, 3u);
  EXPECT_EQ(r.jobs, 2);
  EXPECT_THROW(assembleStudy(plan, {outcomeAt(17.0, 0.5, true)}, 1, 0.0), Error);
  EXPECT_THROW(assembleStudy(plan, {outcomeAt(17.0, 0.5, true), outcomeAt(19.0, 0.5, true), outcomeAt(18.0, 0.5, true)},
                             1, 0.0),
               Error);   // outcomes out of case order
}

}  // namespace
}  // namespace railcar::studies
