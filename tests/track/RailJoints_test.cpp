// The rail_joints source reproduces the former C-5 TrackInput to round-off (it takes sin(omega t -
// phase) by the angle-difference identity, one sincos per evaluation); each wheel sees
// the same track delayed by its axle position; rates are the analytic slope x speed.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/Units.h"
#include "scenario/TrackInput.h"
#include "support/ShippedModels.h"
#include "track/Track.h"
#include "track/TrackSpecLoader.h"

namespace railcar {
namespace {

/// The C-5 inputs exactly as src/scenario/TrackInput.cpp computed them before the track
/// layer (git history, commit aedcb45), kept here as the reference.
RailInputs formerC5(const RailJointsSpec& p, const VehicleParameters& vehicle, double speed_mph, double t) {
  const double pi = units::kPi;
  const double RL = vehicle.track.rail_length_in;
  const double speed_in_per_s = speed_mph * units::kInPerSecPerMph;
  const double omega = pi * speed_in_per_s / RL;
  const double phi1 = pi / 2.0;
  const double phi2 = pi * vehicle.truck.axle_spacing_in / RL;
  const double phi3 = pi * vehicle.track.truck_center_distance_in / RL;
  const double phi4 = phi1 + phi3;
  const double phi5 = phi2 + phi3;
  std::array<double, 8> phase;
  if (p.stagger == JointStagger::HalfStaggered)
    phase = {0.0, phi1, phi2, phi2 + phi1, phi3, phi4, phi5, phi5 + phi1};
  else
    phase = {0.0, 0.0, phi2, phi2, phi3, phi3, phi5, phi5};
  RailInputs in;
  const bool ended = p.input_end_s > 0.0 && t >= p.input_end_s;
  if (!ended && p.amplitude_in > 0.0) {
    double S = p.amplitude_in, S_dot = 0.0;
    if (p.amplitude_ramp_in_per_s > 0.0 && p.amplitude_ramp_in_per_s * t < S) {
      S = p.amplitude_ramp_in_per_s * t;
      S_dot = p.amplitude_ramp_in_per_s;
    }
    for (int i = 0; i < 8; ++i) {
      const double arg = omega * t - phase[i];
      const double s = std::sin(arg);
      const double sgn = (s > 0.0) - (s < 0.0);
      in.v[i] = S * std::fabs(s);
      in.v_dot[i] = S_dot * std::fabs(s) + S * omega * std::cos(arg) * sgn;
    }
    for (int axle = 0; axle < 4; ++axle) {
      in.r[2 * axle] = p.lateral_to_vertical_ratio * in.v[2 * axle];
      in.r_dot[2 * axle] = p.lateral_to_vertical_ratio * in.v_dot[2 * axle];
    }
  }
  return in;
}

void expectBitIdentical(const RailInputs& a, const RailInputs& b, double t) {
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(a.v[i], b.v[i]) << "V" << i + 1 << " t=" << t;
    EXPECT_EQ(a.v_dot[i], b.v_dot[i]) << "V" << i + 1 << "dot t=" << t;
    EXPECT_EQ(a.r[i], b.r[i]) << "R" << i + 9 << " t=" << t;
    EXPECT_EQ(a.r_dot[i], b.r_dot[i]) << "R" << i + 9 << "dot t=" << t;
  }
}

/// Within a few ulp of the argument omega t (the former form's omega t - phase rounds to ulp(omega t),
/// which grows with t) times S (inputs) and S omega (rates). Rates may take the other side's sign only
/// where |sin| is itself round-off (a cusp hit exactly).
void expectRoundOffClose(const RailInputs& a, const RailInputs& b, double S, double omega, double t) {
  const double ulps = 8.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, omega * t);
  const double tol_v = ulps * S, tol_rate = ulps * S * omega;
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(a.v[i], b.v[i], tol_v) << "V" << i + 1 << " t=" << t;
    EXPECT_NEAR(a.r[i], b.r[i], tol_v) << "R" << i + 9 << " t=" << t;
    if (b.v[i] > 1e3 * tol_v) {
      EXPECT_NEAR(a.v_dot[i], b.v_dot[i], tol_rate) << "V" << i + 1 << "dot t=" << t;
      EXPECT_NEAR(a.r_dot[i], b.r_dot[i], tol_rate) << "R" << i + 9 << "dot t=" << t;
    }
  }
}

TEST(RailJoints, ThePapersTwoCasesAgreeWithTheFormerC5InputsToRoundOff) {
  for (const char* name : {"rocking", "bounce"}) {
    const auto c = test_support::loadShipped(name);
    ASSERT_EQ(c.scenario.track.rail_joints.size(), 1u);
    const TrackInput input(c.scenario, c.vehicle);
    const RailJointsSpec& spec = c.scenario.track.rail_joints[0];
    const double omega = units::kPi * c.scenario.speed_mph * units::kInPerSecPerMph / c.vehicle.track.rail_length_in;
    for (int k = 0; k <= 20000; ++k) {
      const double t = c.scenario.duration_s * k / 20000.0;
      expectRoundOffClose(input.at(t), formerC5(spec, c.vehicle, c.scenario.speed_mph, t), spec.amplitude_in, omega, t);
    }
  }
}

TEST(RailJoints, EachSideOfACuspKeepsItsOwnRateSign) {
  // 1e-12 s either side of every cusp of the first 4 s (where the integrator's breakpoint stages
  // evaluate), the rate has the sign of its own side: falling into the cusp, rising out of it.
  const auto c = test_support::loadShipped("rocking");
  const TrackInput input(c.scenario, c.vehicle);
  const std::vector<double> kinks = input.kinkTimes(4.0);
  ASSERT_GT(kinks.size(), 20u);
  int checked = 0;
  for (double b : kinks) {
    if (b <= 0.0) continue;
    const double d = 1e-12 * std::max(1.0, b);
    const RailInputs before = input.at(b - d), after = input.at(b + d);
    for (int i = 0; i < 8; ++i) {
      if (before.v[i] > 1e-9 || after.v[i] > 1e-9) continue;   // another wheel's cusp
      EXPECT_LT(before.v_dot[i], 0.0) << "V" << i + 1 << " before the cusp at t=" << b;
      EXPECT_GT(after.v_dot[i], 0.0) << "V" << i + 1 << " after the cusp at t=" << b;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(RailJoints, TheShippedPaperSpecsAreTheScenariosTracks) {
  for (const char* name : {"rocking", "bounce"}) {
    auto c = test_support::loadShipped(name);
    const RailInputs a = TrackInput(c.scenario, c.vehicle).at(0.437);
    c.scenario.track = loadTrackSpec(tracksDirectory() + "/paper_" + name + ".yaml", tracksDirectory());
    expectBitIdentical(a, TrackInput(c.scenario, c.vehicle).at(0.437), 0.437);
  }
}

/// Every wheel sees the leading wheel's input on its own rail, x_axle / V later.
void expectWheelDelays(const Track& track, double V, const std::array<double, 4>& x, double t0, double t1) {
  for (int k = 0; k <= 400; ++k) {
    const double t = t0 + (t1 - t0) * k / 400.0;
    const RailInputs now = track.at(t);
    for (int axle = 1; axle < 4; ++axle) {
      const RailInputs lead = track.at(t - x[axle] / V);
      for (int side = 0; side < 2; ++side) {
        EXPECT_NEAR(now.v[2 * axle + side], lead.v[side], 1e-12) << "axle " << axle << " t " << t;
        EXPECT_NEAR(now.r[2 * axle + side], lead.r[side], 1e-12) << "axle " << axle << " t " << t;
        EXPECT_NEAR(now.v_dot[2 * axle + side], lead.v_dot[side], 1e-9) << "axle " << axle << " t " << t;
      }
    }
  }
}

TEST(TrackWheels, EachWheelsDelayMatchesItsAxlePosition) {
  const auto c = test_support::loadShipped("rocking");
  const double B1 = c.vehicle.truck.axle_spacing_in, D = c.vehicle.track.truck_center_distance_in;
  const double V = 40.0 * units::kInPerSecPerMph;
  TrackSpec spec;
  RailJointsSpec joints;
  joints.amplitude_in = 0.75;
  joints.shape = JointShape::Versine;
  joints.lateral_to_vertical_ratio = 0.5;
  spec.rail_joints.push_back(joints);
  PerturbationSpec bump;
  bump.kind = PerturbationKind::Bump;
  bump.channel = TrackChannel::LeftVertical;
  bump.amplitude_in = -1.0;
  bump.length_in = 120.0;
  bump.at_in = 600.0;
  spec.perturbations.push_back(bump);
  PerturbationSpec lateral = bump;
  lateral.channel = TrackChannel::Gauge;
  lateral.at_in = 900.0;
  spec.perturbations.push_back(lateral);
  const Track track(spec, c.vehicle, V, 0.0);
  ASSERT_EQ(track.wheels().axle_behind_lead_in[1], B1);
  ASSERT_EQ(track.wheels().axle_behind_lead_in[2], D);
  ASSERT_EQ(track.wheels().axle_behind_lead_in[3], D + B1);
  expectWheelDelays(track, V, track.wheels().axle_behind_lead_in, 0.5, 3.0);
}

TEST(TrackWheels, RatesAreTheAnalyticSlopeTimesSpeed) {
  const auto c = test_support::loadShipped("rocking");
  const double V = 30.0 * units::kInPerSecPerMph;
  for (BumpShape shape : {BumpShape::Versine, BumpShape::HalfSine}) {
    TrackSpec spec;
    PerturbationSpec bump;
    bump.channel = TrackChannel::CrossLevel;
    bump.amplitude_in = 0.8;
    bump.length_in = 240.0;
    bump.at_in = 100.0;
    bump.shape = shape;
    spec.perturbations.push_back(bump);
    const Track track(spec, c.vehicle, V, 0.0);
    const double pi = units::kPi;
    for (int k = 1; k < 100; ++k) {
      const double t = (bump.at_in + bump.length_in * k / 100.0) / V;   // leading axle on the bump
      const double u = V * t - bump.at_in, L = bump.length_in;
      const double slope = shape == BumpShape::Versine ? bump.amplitude_in * pi / L * std::sin(2 * pi * u / L)
                                                       : bump.amplitude_in * pi / L * std::cos(pi * u / L);
      const RailInputs in = track.at(t);
      EXPECT_NEAR(in.v_dot[0], 0.5 * slope * V, 1e-12 * V);   // left rail: +c/2
      EXPECT_NEAR(in.v_dot[1], -0.5 * slope * V, 1e-12 * V);  // right rail: -c/2
    }
  }
}

}  // namespace
}  // namespace railcar
