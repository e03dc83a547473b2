// The 49 CFR 213 checker: a planted warp is found at its position with its value; a track
// within the class limits passes; the 213.63 harmonics footnote at and above its limit.
#include <cmath>

#include <gtest/gtest.h>

#include "scenario/ScenarioLoader.h"
#include "support/ShippedModels.h"
#include "track/Track.h"
#include "track/TrackCheck.h"
#include "track/TrackSpecLoader.h"

namespace railcar {
namespace {

constexpr double kFt = 12.0;

SampledTrack sampled(const TrackSpec& spec, double length_ft, double h_ft = 1.0) {
  const auto c = test_support::loadShipped("rocking");
  const Track track(spec, c.vehicle, 0.0, length_ft * kFt);
  std::array<std::vector<double>, 4> ch;
  for (double s = 0.0; s <= length_ft * kFt + 1e-9; s += h_ft * kFt) {
    const RailPoint p = track.geometry(s);
    ch[0].push_back(p.z_left);
    ch[1].push_back(p.z_right);
    ch[2].push_back(p.y_left);
    ch[3].push_back(p.y_right);
  }
  return SampledTrack(0.0, h_ft * kFt, ch);
}

PerturbationSpec event(PerturbationKind kind, TrackChannel channel, double amplitude_in, double at_ft, double length_ft) {
  PerturbationSpec p;
  p.kind = kind;
  p.channel = channel;
  p.amplitude_in = amplitude_in;
  p.at_in = at_ft * kFt;
  p.length_in = length_ft * kFt;
  return p;
}

/// A class-3 track: features inside every class-3 limit.
TrackSpec compliantClass3() {
  TrackSpec t;
  t.perturbations.push_back(event(PerturbationKind::Bump, TrackChannel::Surface, -1.0, 100, 40));     // mco 62 ft: 1.0 < 2.25
  t.perturbations.push_back(event(PerturbationKind::Warp, TrackChannel::CrossLevel, 1.5, 300, 25));    // warp 1.5 < 2
  t.perturbations.push_back(event(PerturbationKind::Bump, TrackChannel::Alignment, 1.0, 500, 40));    // mco 1.0 < 1.75
  t.perturbations.push_back(event(PerturbationKind::Runoff, TrackChannel::Surface, 1.0, 700, 31));    // 1.0 < 2
  return t;
}

const CheckResult& result(const TrackCheckReport& r, const std::string& name) {
  for (const CheckResult& c : r.checks)
    if (c.name == name) return c;
  throw std::runtime_error("no check " + name);
}

TrackLimits limits() { return loadTrackLimits(modelsDirectory() + "/track-limits/cfr213.yaml"); }

TEST(TrackCheck, AClassCompliantTrackPasses) {
  const TrackCheckReport r = checkTrack(sampled(compliantClass3(), 1000), limits(), 3, 39 * kFt, true);
  for (const CheckResult& c : r.checks) EXPECT_TRUE(c.exceedances.empty()) << c.name << " max " << c.max_in;
  EXPECT_TRUE(r.compliant());
  EXPECT_NEAR(std::fabs(result(r, "warp_62ft").max_in), 1.5, 1e-3);
  EXPECT_NEAR(std::fabs(result(r, "crosslevel_deviation").max_in), 1.5, 1e-3);
  EXPECT_NEAR(std::fabs(result(r, "runoff_31ft").max_in), 1.0, 1e-9);
  EXPECT_FALSE(result(checkTrack(sampled(compliantClass3(), 1000), limits(), 3, 39 * kFt), "runoff_31ft").applicable);
}

TEST(TrackCheck, APlantedWarpIsFoundAtItsPositionWithItsValue) {
  TrackSpec t = compliantClass3();
  // warp: cross level 0 -> 2.4 in over 20 ft and back at 820-860 ft; class 3 warp limit 2 in
  t.perturbations.push_back(event(PerturbationKind::Warp, TrackChannel::CrossLevel, 2.4, 820, 20));
  const TrackCheckReport r = checkTrack(sampled(t, 1000), limits(), 3, 39 * kFt);
  const CheckResult& w = result(r, "warp_62ft");
  ASSERT_EQ(w.exceedances.size(), 1u);
  const Exceedance& e = w.exceedances[0];
  EXPECT_NEAR(e.value_in, 2.4, 1e-3);
  EXPECT_GE(e.at_in, 820 * kFt - 31 * kFt);
  EXPECT_LE(e.at_in, 860 * kFt + 31 * kFt);
  EXPECT_LE(e.from_in, 840 * kFt);   // the windows holding the peak (840 ft) and a zero
  EXPECT_GE(e.to_in, 840 * kFt);
  EXPECT_FALSE(r.compliant());
  // the same warp passes class 1 (3 in)
  const TrackCheckReport class1 = checkTrack(sampled(t, 1000), limits(), 1, 39 * kFt);
  EXPECT_TRUE(result(class1, "warp_62ft").exceedances.empty());
}

TEST(TrackCheck, TheHarmonicsFootnoteAtItsLimitPassesAndAboveItFails) {
  const TrackSpec at_limit = loadTrackSpec(tracksDirectory() + "/harmonic_roll.yaml", tracksDirectory());
  const TrackCheckReport ok = checkTrack(sampled(at_limit, 400, 0.5), limits(), 3, 39 * kFt);
  const CheckResult& h = result(ok, "harmonic_crosslevel");
  EXPECT_TRUE(h.exceedances.empty());
  EXPECT_NEAR(h.max_in, 1.25, 1e-9);
  TrackSpec above = at_limit;
  above.perturbations[0].amplitude_in = 1.3;
  const TrackCheckReport above_report = checkTrack(sampled(above, 400, 0.5), limits(), 3, 39 * kFt);
  const CheckResult& bad = result(above_report, "harmonic_crosslevel");
  ASSERT_EQ(bad.exceedances.size(), 1u);
  EXPECT_NEAR(bad.exceedances[0].at_in, 60 * kFt, 1e-9);   // the first of the seven low joints
  // class 1 has no harmonics limit
  const TrackCheckReport class1 = checkTrack(sampled(above, 400, 0.5), limits(), 1, 39 * kFt);
  EXPECT_FALSE(result(class1, "harmonic_crosslevel").applicable);
}

TEST(TrackCheck, ClassSixAndHigherAreNotInThisTable) {
  try {
    checkTrack(sampled(compliantClass3(), 200), limits(), 6, 39 * kFt);
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_EQ(e.argument(), "class");
    EXPECT_STREQ(e.what(), "class 6: classes 6 and higher are 49 CFR 213 Subpart G (213.327, 213.331), not in this "
                           "checker; expected 1, 2, 3, 4 or 5");
  }
}

}  // namespace
}  // namespace railcar
