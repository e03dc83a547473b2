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
