// The beam car body for every segment count the loader allows, N = 2..40 (issue 15: from N = 7
// the shipped car's slices broke the triangle inequality): each slice is a rigid body, the
// slices keep the body's mass and roll inertia, keep its pitch and yaw inertia exactly where the
// data allow (N <= 6 for the shipped car) and raise them by the least section factor otherwise
// (docs/flexible.md "Segment inertia"); the Simbody engine builds and finds the static
// equilibrium for each N.
#include <gtest/gtest.h>

#include <algorithm>

#include "engines/EngineRegistry.h"
#include "sim/Simulation.h"
#include "simbody/CarBody.h"
#include "support/ShippedModels.h"

namespace railcar::simbody {
namespace {

TEST(BeamSegments, EverySegmentCountFrom2To40GivesRigidSlices) {
  railcar::test_support::ShippedCase f = railcar::test_support::loadShipped("rocking");
  const VehicleParameters& base = f.vehicle;
  const double m = base.carbodyMass(), L = base.carbody.flexibility.mass_length_in;
  const double Jx = base.carbody.pitch_inertia_lb_in_s2 - m * L * L / 12.0;
  const double Jz = base.carbody.yaw_inertia_lb_in_s2 - m * L * L / 12.0;
  for (int N = 2; N <= 40; ++N) {
    VehicleParameters v = base;
    v.carbody.model = CarBodyModel::Beam;
    v.carbody.flexibility.segments = N;
    const CarBodyLayout layout = carBodyLayout(v);
    ASSERT_EQ(layout.numSegments(), N);
    double mass = 0, roll = 0, pitch = 0, yaw = 0;
    for (const CarBodySegment& s : layout.segments) {
      EXPECT_LE(s.roll_inertia_lb_in_s2, (s.pitch_inertia_lb_in_s2 + s.yaw_inertia_lb_in_s2) * (1 + 1e-12)) << N;
      EXPECT_LE(s.pitch_inertia_lb_in_s2, s.roll_inertia_lb_in_s2 + s.yaw_inertia_lb_in_s2) << N;
      EXPECT_LE(s.yaw_inertia_lb_in_s2, s.roll_inertia_lb_in_s2 + s.pitch_inertia_lb_in_s2) << N;
      mass += s.mass_lb_s2_per_in;
      roll += s.roll_inertia_lb_in_s2;
      pitch += s.pitch_inertia_lb_in_s2 + s.mass_lb_s2_per_in * s.cg_y_in * s.cg_y_in;
      yaw += s.yaw_inertia_lb_in_s2 + s.mass_lb_s2_per_in * s.cg_y_in * s.cg_y_in;
    }
    EXPECT_NEAR(mass, m, 1e-12 * m) << N;
    EXPECT_NEAR(roll, base.carbody.roll_inertia_lb_in_s2, 1e-9 * roll) << N;
    // pitch and yaw: the body's plus (scale - 1) times the section parts, exactly
    EXPECT_NEAR(pitch, base.carbody.pitch_inertia_lb_in_s2 + (layout.section_scale - 1) * Jx, 1e-9 * pitch) << N;
    EXPECT_NEAR(yaw, base.carbody.yaw_inertia_lb_in_s2 + (layout.section_scale - 1) * Jz, 1e-9 * yaw) << N;
    if (N <= 6) EXPECT_EQ(layout.section_scale, 1.0) << N;   // the shipped data allow these as they are
    if (N >= 7) EXPECT_GT(layout.section_scale, 1.0) << N;
    // and the smallest factor: the slices' roll equals pitch + yaw when it is raised
    if (layout.section_scale > 1.0) {
      const CarBodySegment& s = layout.segments[0];
      EXPECT_NEAR(s.roll_inertia_lb_in_s2, s.pitch_inertia_lb_in_s2 + s.yaw_inertia_lb_in_s2, 1e-9 * s.roll_inertia_lb_in_s2);
    }
  }
}

TEST(BeamSegments, TheSimbodyEngineFindsTheStaticEquilibriumForEveryN) {
  railcar::test_support::ShippedCase f = railcar::test_support::loadShipped("rocking");
  auto verticalAtRest = [](Engine& engine) {
    const Eigen::VectorXd q = engine.staticEquilibrium(RailInputs{});
    EXPECT_TRUE(q.allFinite());
    std::vector<double> ch;
    engine.channels(0.0, engine.stateAtRest(q), ch);
    const auto& names = engine.channelNames();
    const auto it = std::find(names.begin(), names.end(), "carbody_vertical_in");
    EXPECT_NE(it, names.end());
    return ch[it - names.begin()];
  };
  const double rigid = verticalAtRest(*makeEngine("simbody", f.vehicle, f.scenario));   // -2.84 in
  double lowest = 0.0, highest = -1e9;
  for (int N = 2; N <= 40; ++N) {
    VehicleParameters v = f.vehicle;
    v.carbody.model = CarBodyModel::Beam;
    v.carbody.flexibility.segments = N;
    auto engine = makeEngine("simbody", v, f.scenario);
    const double z = verticalAtRest(*engine);
    // segment 0 settles by the rigid car's deflection plus the body's own sag (~0.05 in, docs/flexible.md)
    EXPECT_NEAR(z, rigid, 0.1) << N;
    lowest = std::min(lowest, z);
    highest = std::max(highest, z);
  }
  EXPECT_LT(highest - lowest, 0.01);   // the segment count hardly changes the static state
}

}  // namespace
}  // namespace railcar::simbody
