// The moving-window minimum/maximum of the criteria (analysis/SustainedLevel.h) on
// constructed signals with hand-computed answers.
#include "analysis/SustainedLevel.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/LateralToVertical.h"
#include "core/Error.h"

namespace railcar::analysis {
namespace {

// A load fraction of 1 with one trapezoidal dip to `depth` whose bottom lasts `bottom_s`,
// with linear edges of `edge_s`, starting at 1 s, on 1-ms samples (1 s .. 3 s record).
struct Dip {
  std::vector<double> t, x;
};
Dip dip(double depth, double bottom_s, double edge_s) {
  Dip d;
  const double a = 1.0, b = a + edge_s, c = b + bottom_s, e = c + edge_s;
  for (int i = 0; i <= 3000; ++i) {
    const double t = 0.0 + 0.001 * i;
    double x = 1.0;
    if (t > a && t < b) x = 1.0 - (1.0 - depth) * (t - a) / edge_s;
    else if (t >= b && t <= c) x = depth;
    else if (t > c && t < e) x = depth + (1.0 - depth) * (t - c) / edge_s;
    d.t.push_back(t);
    d.x.push_back(x);
  }
  return d;
}

TEST(SustainedLevel, A40msDipDoesNotCountForA50msWindowA60msOneDoes) {
  // Steep 1-ms edges: a 50-ms window never fits inside a 40-ms dip to 5 %, so the lowest
  // level held for 50 ms lies on the edges, where the dip is 50 ms wide:
  // width(v) = 40 ms + 2 x 1 ms x (v - 0.05) / 0.95 = 50 ms  ->  v = 0.05 + 0.95 x 5 = 4.8 (>= 1: the top).
  const Dip short_dip = dip(0.05, 0.040, 0.001);
  const SustainedLevel s = sustainedMinimum(short_dip.t, short_dip.x, 0.050);
  EXPECT_GT(s.value, 0.10);                // passes a 10 % limit
  EXPECT_NEAR(s.value, 1.0, 1e-9);         // the window always reaches the undisturbed load
  const Dip long_dip = dip(0.05, 0.060, 0.001);
  const SustainedLevel l = sustainedMinimum(long_dip.t, long_dip.x, 0.050);
  EXPECT_NEAR(l.value, 0.05, 1e-9);        // fails a 10 % limit
  EXPECT_LT(l.value, 0.10);
  EXPECT_NEAR(l.start_s, 1.001, 1e-9);     // the dip's bottom starts after the 1-ms edge
  EXPECT_NEAR(l.end_s, 1.061, 1e-9);
}

TEST(SustainedLevel, OnSlopedEdgesTheLevelIsWhereTheDipIsOneWindowWide) {
  // 40-ms bottom at 0.05, 10-ms edges: width(v) = 40 + 2 x 10 (v - 0.05) / 0.95 ms = 50 ms
  // at v = 0.05 + 0.95 / 2 = 0.525 (the samples are 1 ms apart; the edges are linear).
  const Dip d = dip(0.05, 0.040, 0.010);
  EXPECT_NEAR(sustainedMinimum(d.t, d.x, 0.050).value, 0.525, 1e-9);
  EXPECT_NEAR(sustainedMinimum(d.t, d.x, 0.0).value, 0.05, 1e-12);   // no window: the minimum
}

TEST(SustainedLevel, MaximumIsTheMirrorImage) {
  Dip d = dip(0.05, 0.040, 0.010);
  for (double& v : d.x) v = 2.0 - v;   // a 40-ms spike to 1.95 on 1.0, 10-ms edges
  EXPECT_NEAR(sustainedMaximum(d.t, d.x, 0.050).value, 2.0 - 0.525, 1e-9);
  EXPECT_NEAR(sustainedMaximum(d.t, d.x, 0.0).value, 1.95, 1e-12);
}

TEST(SustainedLevel, NonUniformSamplesGiveTheSameLevel) {
  // the same 60-ms dip sampled only at its corners and the record's ends
  const std::vector<double> t = {0.0, 1.0, 1.001, 1.061, 1.062, 3.0};
  const std::vector<double> x = {1.0, 1.0, 0.05, 0.05, 1.0, 1.0};
  EXPECT_NEAR(sustainedMinimum(t, x, 0.050).value, 0.05, 1e-9);
  // 61 ms window: the bottom is 60 ms; at level v the dip is 60 + 2 (v - 0.05)/0.95 ms wide
  EXPECT_NEAR(sustainedMinimum(t, x, 0.061).value, 0.05 + 0.95 * 0.5, 1e-9);
}

std::string errorOf(const std::vector<double>& t, const std::vector<double>& x, double w) {
  try {
    sustainedMinimum(t, x, w);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SustainedLevel, AWindowLongerThanTheRecordIsAnError) {
  EXPECT_EQ(errorOf({0.0, 0.5, 1.0}, {1, 0, 1}, 2.0),
            "sustained level: the window (2 s) is longer than the record (1 s)");
  EXPECT_EQ(errorOf({0.0, 1.0}, {1, 0}, -1.0), "sustained level: the window must be finite and >= 0 s");
  EXPECT_EQ(errorOf({0.0}, {1}, 0.0), "sustained level: the signal needs at least two samples");
}

TEST(LateralToVertical, VAtZeroUsesTheFloor) {
  // V = 0 (wheel lifted) with L = 1000 lb: |L| / floor = 1000 / (0.1 x 10000) = 1
  const auto r = lateralToVertical({1000.0, -2000.0, 500.0}, {0.0, 10000.0, 500.0}, 1000.0);
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  EXPECT_DOUBLE_EQ(r[1], 0.2);    // |L| / V above the floor
  EXPECT_DOUBLE_EQ(r[2], 0.5);    // V below the floor: 500 / 1000, never the 1.0 of L/V
  EXPECT_THROW(lateralToVertical({1.0}, {1.0}, 0.0), Error);
  EXPECT_THROW(lateralToVertical({1.0}, {1.0, 2.0}, 1.0), Error);
}

}  // namespace
}  // namespace railcar::analysis
