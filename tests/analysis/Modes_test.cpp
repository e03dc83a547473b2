// Linear modes of the closed-form engine against hand calculations from the vehicle
// parameters (docs/analysis.md "Modes").
#include "analysis/Modes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "output/Channels.h"
#include "sim/Simulation.h"
#include "support/ShippedModels.h"

namespace railcar::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

ModesResult modesOf(VehicleParameters v, const Scenario& sc) {
  v.damping.model = DampingModel::Viscous;
  auto engine = makeEngine("closedform", v, levelTrackScenario(sc));
  ModesOptions o;
  o.coordinate_scale_in = radiusOfGyrationScales(v);
  return computeModes(*engine, o);
}

int dofIndex(const std::string& name) {
  const auto& c = channels::coordinateNames();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].rfind(name + "_", 0) == 0 && c[i].size() - name.size() <= 4) return static_cast<int>(i);
  ADD_FAILURE() << name;
  return 0;
}

/// The mode (not rigid-body) in which `dof` takes the largest share of the shape.
const Mode& modeOf(const ModesResult& r, const std::string& dof, ModeKind kind) {
  const int i = dofIndex(dof);
  const Mode* best = nullptr;
  for (const Mode& m : r.modes)
    if (m.kind == kind && (best == nullptr || m.shape[i] > best->shape[i])) best = &m;
  EXPECT_NE(best, nullptr);
  return *best;
}

TEST(Modes, EveryEigenvalueBelongsToOneModeSortedByFrequency) {
  const auto c = test_support::loadShipped("rocking");
  const ModesResult r = modesOf(c.vehicle, c.scenario);
  std::size_t eigenvalues = 0;
  for (const Mode& m : r.modes) eigenvalues += m.eigenvalues_re.size();
  EXPECT_EQ(eigenvalues, 54u);
  EXPECT_EQ(r.modes.size(), 27u);
  for (std::size_t i = 1; i < r.modes.size(); ++i) EXPECT_LE(r.modes[i - 1].frequency_hz, r.modes[i].frequency_hz);
  for (const Mode& m : r.modes) {
    EXPECT_FALSE(m.dominant_dofs.empty());
    EXPECT_FALSE(m.description.empty());
  }
}

TEST(Modes, LongitudinalRigidBodyModeWithoutCouplerStiffnessHasFrequencyZero) {
  const auto c = test_support::loadShipped("rocking");
  ASSERT_EQ(c.vehicle.coupler.stiffness_lb_per_in, 0.0);   // KC = 0 (listing 000241)
  const ModesResult r = modesOf(c.vehicle, c.scenario);
  int rigid = 0;
  for (const Mode& m : r.modes)
    if (m.kind == ModeKind::RigidBody) {
      ++rigid;
      EXPECT_EQ(m.frequency_hz, 0.0);
      EXPECT_FALSE(m.damping_ratio.has_value());
      EXPECT_NE(std::find(m.dominant_dofs.begin(), m.dominant_dofs.end(), "carbody_longitudinal"),
                m.dominant_dofs.end());
      EXPECT_NE(m.description.find("rigid-body"), std::string::npos);
    }
  EXPECT_EQ(rigid, 1);
  EXPECT_EQ(r.modes.front().kind, ModeKind::RigidBody);
}

TEST(Modes, FreightElementOnItsCushionIsOverdamped) {
  // m6 on KF with CF: omega_n = sqrt(KF / m6) = 3.61 Hz, zeta = CF / (2 sqrt(KF m6)) = 1.02.
  // The cushion is fixed to the car body, which is 1370 times heavier and moves by
  // m6/m1 of the freight's motion: the hand model (a fixed base) is right to 0.1%;
  // tolerance 0.5%.
  const auto c = test_support::loadShipped("rocking");
  const double m6 = c.vehicle.freightMass(), kf = c.vehicle.freight.cushion_stiffness_lb_per_in,
               cf = c.vehicle.freight.cushion_damping_lb_s_per_in;
  const double f_hand = std::sqrt(kf / m6) / (2 * kPi), zeta_hand = cf / (2 * std::sqrt(kf * m6));
  EXPECT_NEAR(f_hand, 3.61, 0.01);
  EXPECT_NEAR(zeta_hand, 1.02, 0.01);
  const ModesResult r = modesOf(c.vehicle, c.scenario);
  for (const char* dof : {"freight_lateral", "freight_longitudinal", "freight_vertical"}) {
    const Mode& m = modeOf(r, dof, ModeKind::Overdamped);
    EXPECT_EQ(m.dominant_dofs.front(), dof);
    EXPECT_NEAR(m.frequency_hz, f_hand, 0.005 * f_hand) << dof;
    ASSERT_TRUE(m.damping_ratio.has_value());
    EXPECT_NEAR(*m.damping_ratio, zeta_hand, 0.005 * zeta_hand) << dof;
    EXPECT_EQ(m.damped_frequency_hz, 0.0);
    EXPECT_NE(m.description.find("overdamped"), std::string::npos) << m.description;
  }
}

// Car body + bolsters on the series springs, per truck: 2 center-plate springs K1, then
// 4 suspension springs K13.., then 4 track springs K21.. (wheels). Wedge damping off
// (friction force 0, so the equivalent viscous c = 0): with it, the dampers in parallel
// with the suspension springs but in series with the track springs stiffen the chain
// and raise |lambda| (bounce 1.861 -> 1.869 Hz, pitch 2.485 -> 2.506 Hz at the C-1
// coefficient for 17.5 mph), which the undamped hand model does not include.
struct Hand {
  double k_truck;   // lb/in, one truck's series stiffness
  double bounce_hz, pitch_hz;
};

Hand handValues(const VehicleParameters& v) {
  Hand h;
  const double kcp = 2 * v.centerplate.stiffness_lb_per_in, ks = 4 * v.suspension.vertical_stiffness_lb_per_in,
               kt = 4 * v.track.vertical_stiffness_lb_per_in;
  h.k_truck = 1.0 / (1.0 / kcp + 1.0 / ks + 1.0 / kt);
  const double m = v.carbodyMass() + 2 * v.bolsterMass() + v.freightMass();
  h.bounce_hz = std::sqrt(2 * h.k_truck / m) / (2 * kPi);
  const double d1 = v.centerplateFromCg_in();
  const double inertia = v.carbody.pitch_inertia_lb_in_s2 + 2 * v.bolsterMass() * d1 * d1;
  h.pitch_hz = std::sqrt(2 * h.k_truck * d1 * d1 / inertia) / (2 * kPi);
  return h;
}

TEST(Modes, CarBodyBounceAndPitchOnTheSeriesSprings) {
  auto c = test_support::loadShipped("rocking");
  c.vehicle.damping.wedge_friction_force_lb = 0.0;
  const Hand h = handValues(c.vehicle);
  EXPECT_NEAR(h.bounce_hz, 1.86, 0.01);
  EXPECT_NEAR(h.pitch_hz, 2.49, 0.01);
  const ModesResult r = modesOf(c.vehicle, c.scenario);
  // The hand model neglects the truck masses (2 x 18.9 lb s^2/in, sitting between the
  // suspension and the 10 times stiffer track springs, so they move by 1/11 of the car
  // body: an effective mass of 0.3 of 539 lb s^2/in), the bolsters' rotation, the
  // freight's cushion (the 150 lb element moves with the car body below its 3.6 Hz)
  // and the coupling through the truck pitch springs: each 1e-4 or less of the
  // frequency (the model agrees to 2e-5). Tolerance 0.2%.
  const Mode& bounce = modeOf(r, "carbody_vertical", ModeKind::Oscillatory);
  EXPECT_NEAR(bounce.frequency_hz, h.bounce_hz, 0.002 * h.bounce_hz);
  EXPECT_NE(bounce.description.find("car body bounce"), std::string::npos) << bounce.description;
  const Mode& pitch = modeOf(r, "carbody_pitch", ModeKind::Oscillatory);
  EXPECT_NEAR(pitch.frequency_hz, h.pitch_hz, 0.002 * h.pitch_hz);
  EXPECT_NE(pitch.description.find("car body pitch"), std::string::npos) << pitch.description;
  EXPECT_NEAR(*bounce.damping_ratio, 0.0, 1e-3);   // undamped springs
}

TEST(Modes, LowestModeIsTheLowerSway) {
  const auto c = test_support::loadShipped("rocking");
  const ModesResult r = modesOf(c.vehicle, c.scenario);
  const Mode& first = r.modes[1];   // after the rigid-body mode
  EXPECT_EQ(first.kind, ModeKind::Oscillatory);
  EXPECT_NE(first.description.find("lower sway"), std::string::npos) << first.description;
  EXPECT_GT(first.frequency_hz, 0.3);
  EXPECT_LT(first.frequency_hz, 1.0);
}

TEST(Modes, EngineWithRailInputsIsRejected) {
  const auto c = test_support::loadShipped("rocking");
  auto engine = makeEngine("closedform", c.vehicle, c.scenario);   // track profile on
  EXPECT_THROW(computeModes(*engine), Error);
}

}  // namespace
}  // namespace railcar::analysis

namespace railcar::analysis {
namespace {

// Issue 10: the undamped system's frequencies eig(K, M) beside the damped modes. Without
// damping (wedge friction F = 0 makes C-1's C = 0; cushion CF = 0) every eigenvalue is
// imaginary: the damped modes' |lambda| / 2 pi are then exactly the undamped frequencies,
// and zeta = 0 reads "undamped", not "unstable".
TEST(Modes, WithoutDampingTheModesAreTheUndampedFrequencies) {
  auto c = test_support::loadShipped("rocking");
  c.vehicle.damping.wedge_friction_force_lb = 0.0;
  c.vehicle.freight.cushion_damping_lb_s_per_in = 0.0;
  const ModesResult r = modesOf(c.vehicle, c.scenario);
  ASSERT_EQ(r.undamped_frequencies_hz.size(), 27u);
  EXPECT_TRUE(std::is_sorted(r.undamped_frequencies_hz.begin(), r.undamped_frequencies_hz.end()));
  int checked = 0;
  for (const Mode& m : r.modes) {
    if (m.kind != ModeKind::Oscillatory) continue;
    ASSERT_TRUE(m.damping_ratio.has_value());
    EXPECT_LE(std::fabs(*m.damping_ratio), kZeroDampingRatio) << m.description;
    EXPECT_NE(m.description.find("(undamped)"), std::string::npos) << m.description;
    EXPECT_EQ(m.description.find("unstable"), std::string::npos) << m.description;
    double best = 1e300;
    for (double f : r.undamped_frequencies_hz) best = std::min(best, std::fabs(f - m.frequency_hz));
    EXPECT_LE(best, 1e-6 * m.frequency_hz) << m.description;
    ++checked;
  }
  EXPECT_GE(checked, 20);
  EXPECT_TRUE(modesJson(r).contains("undamped_frequencies_hz"));
}

}  // namespace
}  // namespace railcar::analysis
