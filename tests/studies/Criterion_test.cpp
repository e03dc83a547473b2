// Criterion quantities and evaluators (studies/CriterionQuantity.h, studies/Criterion.h) on
// constructed dense samples with hand-computed answers.
#include "studies/Criterion.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/Error.h"

namespace railcar::studies {
namespace {

constexpr double kStaticWheel = 10000.0;   // lb
constexpr double kStaticCompression = 2.0;  // in
constexpr double kTravelToSolid = 3.6875;   // in

/// 2 s of 1-ms samples of every criterion channel: the car at rest (static loads) unless
/// `edit(name, t)` returns another value.
template <typename Edit>
TimeSeries series(Edit edit) {
  TimeSeries s(criterionChannels());
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.001 * i;
    std::vector<double> v;
    for (const std::string& c : criterionChannels()) v.push_back(edit(c, t));
    s.append(t, v);
  }
  return s;
}
double atRest(const std::string& c) {
  if (c.rfind("wheels_", 0) == 0) return 2 * kStaticWheel;
  if (c.rfind("wheel_", 0) == 0 && c.find("lateral") == std::string::npos) return kStaticWheel;
  if (c.rfind("centerplate_", 0) == 0) return 80000.0;
  if (c.find("compression_in") != std::string::npos) return kStaticCompression;
  return 0.0;
}
StaticReference reference() {
  StaticReference r;
  for (const std::string& c : criterionChannels()) r.values[c] = atRest(c);
  r.travel_to_solid_in = kTravelToSolid;
  return r;
}
Criterion criterion(const std::string& quantity, Evaluation e, double window_s, std::optional<double> limit) {
  Criterion c;
  c.id = "test";
  c.quantity = quantity;
  c.evaluation = e;
  c.window_s = window_s;
  c.limit = limit;
  c.v_floor_fraction = 0.1;
  return c;
}

TEST(Criterion, WheelUnloadingCountsOnlyADipThatLastsTheWindow) {
  // the rear trailing right wheel drops to 5 % of its static load for `dip_s` (steep edges)
  auto run = [](double dip_s) {
    return series([dip_s](const std::string& c, double t) {
      if (c == "wheel_rear_trail_right_lb" && t >= 1.0 && t <= 1.0 + dip_s) return 0.05 * kStaticWheel;
      return atRest(c);
    });
  };
  const Criterion c = criterion("wheel_load_fraction", Evaluation::WindowMinimum, 0.050, 0.10);
  const CriterionResult r40 = evaluateCriterion(c, run(0.040), reference(), 1.0);
  EXPECT_TRUE(r40.pass);
  EXPECT_TRUE(r40.lower_limit);
  const CriterionResult r60 = evaluateCriterion(c, run(0.060), reference(), 1.0);
  EXPECT_FALSE(r60.pass);
  EXPECT_EQ(r60.component, "rear_trail_right");
  EXPECT_NEAR(r60.value, 0.05, 1e-9);
  EXPECT_NEAR(r60.margin, 0.05 - 0.10, 1e-9);
  EXPECT_NEAR(r60.normalized_margin, -0.5, 1e-8);
  // without a window the 40-ms dip counts
  EXPECT_FALSE(evaluateCriterion(criterion("wheel_load_fraction", Evaluation::Minimum, 0.0, 0.10), run(0.040),
                                 reference(), 1.0).pass);
}

TEST(Criterion, WheelLvWithVAtZeroUsesTheFloor) {
  // front leading left wheel lifted (V = 0) for 0.2 s while its lateral spring pushes 1000 lb:
  // L / (0.1 x 10000 lb) = 1.0; elsewhere L = 0
  const TimeSeries s = series([](const std::string& c, double t) {
    const bool lifted = t >= 0.5 && t <= 0.7;
    if (c == "wheel_front_lead_left_lb" && lifted) return 0.0;
    if (c == "wheel_front_lead_left_lateral_lb" && lifted) return -1000.0;
    return atRest(c);
  });
  const CriterionResult r = evaluateCriterion(criterion("wheel_lv", Evaluation::WindowMaximum, 0.050, 1.0), s,
                                              reference(), 1.0);
  EXPECT_NEAR(r.value, 1.0, 1e-9);
  EXPECT_EQ(r.component, "front_lead_left");
  EXPECT_TRUE(r.pass);   // at the limit: margin 0 passes
  // truck side: |L1 + L2| / max(V1 + V2, 0.1 x 20000 lb) = 1000 / max(10000, 2000) = 0.1
  const CriterionResult side = evaluateCriterion(criterion("truck_side_lv", Evaluation::Maximum, 0.0, 0.6), s,
                                                 reference(), 1.0);
  EXPECT_NEAR(side.value, 0.1, 1e-9);
  EXPECT_EQ(side.component, "front_left");
}

TEST(Criterion, SuspensionTravelIsAFractionOfTheReserveToSolid) {
  // the front left group compresses to 3.0 in: (3.0 - 2.0) / (3.6875 - 2.0) = 0.592593
  const TimeSeries s = series([](const std::string& c, double t) {
    if (c == "spring_front_left_compression_in") return kStaticCompression + 1.0 * std::sin(3.14159265358979 * t);
    return atRest(c);
  });
  const CriterionResult r = evaluateCriterion(criterion("suspension_travel_fraction", Evaluation::Maximum, 0.0, 1.0),
                                              s, reference(), 1.0);
  EXPECT_NEAR(r.value, 1.0 / 1.6875, 1e-6);   // the peak of the sine, refined between samples
  EXPECT_NEAR(r.time_s, 0.5, 1e-3);
  EXPECT_EQ(r.component, "front_left");
}

TEST(Criterion, CenterPlateSeparationIsTheLongestInterval) {
  // the rear plate separates twice: 0.1 s and 0.25 s (steep edges)
  const TimeSeries s = series([](const std::string& c, double t) {
    if (c == "centerplate_rear_lb" && ((t >= 0.2 && t <= 0.3) || (t >= 1.0 && t <= 1.25))) return 0.0;
    return atRest(c);
  });
  const CriterionResult r = evaluateCriterion(
      criterion("centerplate_separation", Evaluation::LongestInterval, 0.0, std::nullopt), s, reference(), 1.0);
  EXPECT_NEAR(r.value, 0.25, 1e-9);
  EXPECT_EQ(r.unit, "s");
  EXPECT_EQ(r.component, "rear");
  EXPECT_FALSE(r.judged);   // no limit: reported, never failing
  EXPECT_TRUE(r.pass);
}

TEST(Criterion, RollPeakToPeakAndAccelerationPeak) {
  // roll 2 sin(2 pi t) deg: p-p 4 deg in a 1-s window; vertical CG accel -0.3 g at t = 1.5 (peak of |x|)
  const TimeSeries s = series([](const std::string& c, double t) {
    if (c == "carbody_roll_deg") return 2.0 * std::sin(2 * 3.14159265358979 * t);
    if (c == "carbody_cg_vertical_accel_g") return -0.3 * std::exp(-100.0 * (t - 1.5) * (t - 1.5));
    return atRest(c);
  });
  EXPECT_NEAR(evaluateCriterion(criterion("carbody_roll_deg", Evaluation::PeakToPeak, 0.0, 6.0), s, reference(), 1.0)
                  .value,
              4.0, 1e-6);
  const CriterionResult a =
      evaluateCriterion(criterion("carbody_vertical_accel_g", Evaluation::Peak, 0.0, 0.2), s, reference(), 1.0);
  EXPECT_NEAR(a.value, 0.3, 1e-6);
  EXPECT_EQ(a.component, "cg");
  EXPECT_FALSE(a.pass);
  EXPECT_NEAR(a.margin, -0.1, 1e-6);
}

TEST(Criterion, AWindowLongerThanTheRunNamesTheCriterion) {
  const TimeSeries s = series([](const std::string& c, double) { return atRest(c); });
  try {
    evaluateCriterion(criterion("wheel_load_fraction", Evaluation::WindowMinimum, 5.0, 0.1), s, reference(), 1.0);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "criterion test (wheel_load_fraction): sustained level: the window (5 s) is longer than the record (2 s)");
  }
}

}  // namespace
}  // namespace railcar::studies
