// The comparison of two runs: hand-made series with known differences.
#include "analysis/Compare.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/Error.h"

namespace railcar::analysis {
namespace {

TimeSeries series(double amplitude, double offset_at_half) {
  TimeSeries s({"a_in", "flat_lb"});
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.01 * i;
    s.append(t, {amplitude * std::sin(2 * M_PI * t) + (i == 50 ? offset_at_half : 0.0), 7.0});
  }
  return s;
}

TEST(Compare, KnownDifferenceIsFoundNormalizedAndTimed) {
  const auto a = series(2.0, 0.0), b = series(2.0, 0.3);
  const Comparison c = compareSeries(a, b, "ref", "other");
  ASSERT_EQ(c.channels.size(), 2u);
  const auto& d = c.channels[0];   // ranked first: the channel that differs
  EXPECT_EQ(d.channel, "a_in");
  EXPECT_NEAR(d.max_abs_diff, 0.3, 1e-12);
  EXPECT_NEAR(d.time_of_max_diff_s, 0.5, 1e-12);
  EXPECT_NEAR(d.peak_to_peak, 4.0, 1e-12);
  EXPECT_NEAR(d.max_abs_diff_over_pp, 0.3 / 4.0, 1e-12);
  EXPECT_NEAR(d.rms_diff, 0.3 / std::sqrt(101.0), 1e-12);
  EXPECT_EQ(c.channels[1].max_abs_diff_over_pp, 0.0);   // identical constant channel: 0, not NaN
  const auto j = comparisonJson(c);
  EXPECT_EQ(j["channels"]["a_in"]["time_of_max_diff_s"].get<double>(), 0.5);
  for (const char* key : {"max_abs_diff", "rms_diff", "max_abs_diff_over_pp", "rms_diff_over_pp",
                          "time_of_max_diff_s"})
    EXPECT_TRUE(j["channels"]["a_in"].contains(key)) << key;
}

TEST(Compare, MismatchedSampleTimesAreAnError) {
  TimeSeries a({"x"}), b({"x"});
  a.append(0.0, {1.0});
  b.append(0.5, {1.0});
  try {
    compareSeries(a, b, "closedform", "simbody");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "compare: sample 0 is at t = 0 s in closedform but at t = 0.5 s in simbody");
  }
}

}  // namespace
}  // namespace railcar::analysis
