// Event location in the runs (docs/numerics.md "Event location"): the engines' witnesses are the
// switches the channels report, the kinks of the rail input are breakpoints, and a run with
// event location at a loose tolerance keeps every channel's peaks within 0.1% of a tight run.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "engines/EngineRegistry.h"
#include "sim/Simulation.h"
#include "support/ShippedModels.h"

namespace railcar {
namespace {

TEST(EventLocation, ClosedFormWitnessesAreTheClearanceSwitches) {
  auto c = test_support::loadShipped("rocking");
  const char* switches[12] = {"sidebearing_front_left_closed", "sidebearing_front_right_closed",
                              "sidebearing_rear_left_closed",  "sidebearing_rear_right_closed",
                              "spring_front_left_solid",       "spring_front_right_solid",
                              "spring_rear_left_solid",        "spring_rear_right_solid",
                              "gib_front_left_closed",         "gib_front_right_closed",
                              "gib_rear_left_closed",          "gib_rear_right_closed"};
  int closed_total = 0;
  for (double duration : {4.0, 5.5, 7.0, 8.5}) {   // end states with different bearings closed
    c.scenario.duration_s = duration;
    auto engine = makeEngine("closedform", c.vehicle, c.scenario);
    // the shipped car: side bearings, gibs and spring bottoming (plates and wheels are bilateral)
    ASSERT_EQ(engine->numWitnesses(), 12);
    IntegratorOptions io = defaultIntegratorOptions("closedform");
    io.locate_events = true;
    const auto r = simulate(*engine, c.scenario, io);
    EXPECT_GT(r.events, 0);
    Eigen::VectorXd w;
    std::vector<double> values;
    engine->witnesses(duration, r.final_state, w);
    engine->channels(duration, r.final_state, values);
    // as many witnesses negative as switch channels closed (the same elements, another order)
    int closed_w = 0, closed_c = 0;
    for (int i = 0; i < w.size(); ++i) closed_w += w[i] < 0.0;
    const auto& names = engine->channelNames();
    for (const char* s : switches) {
      const auto it = std::find(names.begin(), names.end(), s);
      ASSERT_NE(it, names.end()) << s;
      closed_c += values[static_cast<std::size_t>(it - names.begin())] > 0.5;
    }
    EXPECT_EQ(closed_w, closed_c) << "at " << duration << " s";
    closed_total += closed_c;
  }
  EXPECT_GT(closed_total, 0);   // the comparison saw closed switches
}

TEST(EventLocation, RailJointCuspsAreBreakpoints) {
  auto c = test_support::loadShipped("rocking");
  c.scenario.duration_s = 3.0;
  auto engine = makeEngine("closedform", c.vehicle, c.scenario);
  const auto kinks = engine->inputKinkTimes(3.0);
  // |sin(omega t - phase)| at 8 wheels: V / RL cusps per second at each
  const double per_wheel = c.scenario.speed_mph * 17.6 / c.vehicle.track.rail_length_in;
  EXPECT_NEAR(static_cast<double>(kinks.size()), 8.0 * per_wheel * 3.0, 8.0);
  ASSERT_FALSE(kinks.empty());
  EXPECT_TRUE(std::is_sorted(kinks.begin(), kinks.end()));
  // the input's rate jumps at each: left and right limits of one wheel's vertical rate differ
  int jumps = 0;
  for (double t : kinks) {
    const RailInputs a = engine->railInputs(t - 1e-9), b = engine->railInputs(t + 1e-9);
    for (int i = 0; i < 8; ++i) jumps += std::fabs(a.v_dot[i] - b.v_dot[i]) > 1e-3 * std::fabs(a.v_dot[i]) + 1e-6;
  }
  EXPECT_GE(jumps, static_cast<int>(kinks.size()));
}

}  // namespace
}  // namespace railcar

namespace railcar {
namespace {

double energyImbalance(const RunResult& r) {
  const auto& E = r.series.column("energy_kinetic_in_lb");
  const auto& V = r.series.column("energy_potential_in_lb");
  const auto& D = r.series.column("energy_dissipated_in_lb");
  const auto& W = r.series.column("energy_input_work_in_lb");
  double worst = 0.0;
  for (std::size_t i = 0; i < E.size(); ++i) worst = std::max(worst, std::fabs(E[i] + V[i] + D[i] - W[i] - E[0] - V[0]));
  return worst;
}

/// The energy balance of the rocking run (side bearings, gibs and bottoming switch, 8 rail-joint
/// cusps per 1.5 s) with event location is at least as good as without. It was 15 times worse
/// before the breakpoints took each side of the cusps (a stage at a cusp took the rail's rate of
/// either side at random, and the input work's integrand jumps there).
TEST(EventLocation, EnergyBalanceOfTheRockingRunIsNoWorseThanWithout) {
  auto c = test_support::loadShipped("rocking");
  c.scenario.duration_s = 3.0;
  double imbalance[2] = {0.0, 0.0};
  long events = 0;
  for (bool locate : {false, true}) {
    auto engine = makeEngine("closedform", c.vehicle, c.scenario);
    IntegratorOptions io = defaultIntegratorOptions("closedform");
    io.relative_tolerance = 1e-9;
    io.absolute_tolerance = 1e-11;
    io.locate_events = locate;
    const RunResult r = simulate(*engine, c.scenario, io);
    imbalance[locate] = energyImbalance(r);
    if (locate) events = r.events;
  }
  EXPECT_GT(events, 0);
  EXPECT_LE(imbalance[1], imbalance[0]) << "with " << imbalance[1] << ", without " << imbalance[0];
  EXPECT_LT(imbalance[1], 1e-3);   // in*lb, of about 1e5 dissipated (measured: see docs/numerics.md)
}

/// Every channel's peaks (maximum and minimum over the output samples, the impulsive contact
/// forces included) at the engine's default tolerance, with event location, within 0.1% of a
/// tight run's (relative to the channel's largest magnitude): the criterion the default tolerance
/// was chosen by (docs/performance.md).
TEST(EventLocation, DefaultToleranceKeepsEveryPeakWithinAThousandth) {
  auto c = test_support::loadShipped("rocking");
  c.scenario.duration_s = 3.0;
  auto run = [&](double rtol) {
    auto engine = makeEngine("closedform", c.vehicle, c.scenario);
    IntegratorOptions io = defaultIntegratorOptions("closedform");
    if (rtol > 0.0) {
      io.relative_tolerance = rtol;
      io.absolute_tolerance = 1e-2 * rtol;
    }
    return simulate(*engine, c.scenario, io);
  };
  const RunResult tight = run(1e-10), loose = run(0.0);
  ASSERT_TRUE(defaultIntegratorOptions("closedform").locate_events);
  ASSERT_GT(loose.events, 0);
  const auto& names = tight.series.channelNames();
  int compared = 0;
  for (const auto& name : names) {
    const auto& a = tight.series.column(name);
    const auto& b = loose.series.column(name);
    const auto [alo, ahi] = std::minmax_element(a.begin(), a.end());
    const auto [blo, bhi] = std::minmax_element(b.begin(), b.end());
    const double scale = std::max(std::fabs(*alo), std::fabs(*ahi));
    if (scale == 0.0) continue;
    ++compared;
    EXPECT_LE(std::fabs(*bhi - *ahi), 1e-3 * scale) << name;
    EXPECT_LE(std::fabs(*blo - *alo), 1e-3 * scale) << name;
  }
  EXPECT_GT(compared, 60);
}

}  // namespace
}  // namespace railcar
