// Issue 10: numbers that do not depend on how they are measured. The summary comes from
// the integrator's own samples (independent of the output interval); the steady-state
// mode gives answers independent of the run's length; sweeps continue from the previous
// speed's state and show both branches of the roll resonance.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analysis/Sweep.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "sim/Simulation.h"
#include "support/ShippedModels.h"

namespace railcar {
namespace {

using test_support::loadShipped;
using test_support::ShippedCase;

RunResult runClosedForm(const ShippedCase& c, const RunControl& control) {
  auto engine = makeEngine("closedform", c.vehicle, c.scenario);
  return simulate(*engine, c.scenario, defaultIntegratorOptions("closedform"), {}, control);
}

// Changing the output interval by 10x changes no headline (the summary never sees the
// output grid); the bounce case's ~100 Hz center-plate peak is the one that moved before.
TEST(DenseSummary, OutputIntervalDoesNotChangeAnyHeadline) {
  ShippedCase coarse = loadShipped("bounce");
  ShippedCase fine = coarse;
  fine.scenario.output_interval_s = coarse.scenario.output_interval_s / 10.0;
  const nlohmann::json a = summarizeRun(runClosedForm(coarse, runControlFor(coarse.scenario, coarse.vehicle)));
  const nlohmann::json b = summarizeRun(runClosedForm(fine, runControlFor(fine.scenario, fine.vehicle)));
  int compared = 0;
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (!it.value().is_number()) continue;
    const double x = it.value().get<double>(), y = b.at(it.key()).get<double>();
    EXPECT_LE(std::fabs(x - y), 1e-3 * std::max(std::fabs(x), 1e-12)) << it.key();
    ++compared;
  }
  EXPECT_GT(compared, 20);
}

// The dense, refined peak converges to the tight-tolerance run's peak (0.1%), where the
// 0.0025-s output grid read 549/552 klb against 555/564 klb.
TEST(DenseSummary, CenterPlatePeaksMatchATightToleranceRun) {
  const ShippedCase c = loadShipped("bounce");
  const RunControl control = runControlFor(c.scenario, c.vehicle);
  const nlohmann::json def = summarizeRun(runClosedForm(c, control));
  auto engine = makeEngine("closedform", c.vehicle, c.scenario);
  IntegratorOptions tight = defaultIntegratorOptions("closedform");
  tight.relative_tolerance = 1e-10;
  tight.absolute_tolerance = 1e-12;
  const nlohmann::json ref = summarizeRun(simulate(*engine, c.scenario, tight, {}, control));
  for (const char* k : {"max_centerplate_front_lb", "max_centerplate_rear_lb", "max_wheel_load_lb"}) {
    const double x = def.at(k).get<double>(), y = ref.at(k).get<double>();
    EXPECT_LE(std::fabs(x - y), 1e-3 * y) << k << ": " << x << " vs " << y;
  }
  // Table 4 I.c: the filtered count is the car's response, not the plate's ringing
  EXPECT_LT(def.at("centerplate_front_response_cycles").get<int>(),
            def.at("centerplate_front_response_cycles_unfiltered").get<int>() / 2);
  EXPECT_TRUE(def.at("definitions").contains("count_filter"));
}

TEST(SteadyState, SettlesOnACycleBoundaryIndependentlyOfTheMaximumDuration) {
  ShippedCase c = loadShipped("rocking");
  c.scenario.speed_mph = 12.0;
  RunControl control = runControlFor(c.scenario, c.vehicle);
  const double period = control.excitation_period_s;
  EXPECT_NEAR(period, 468.0 / (12.0 * 17.6), 1e-12);   // rail length / speed
  control.steady_state.enabled = true;
  control.steady_state.tolerance = 0.02;
  control.steady_state.max_duration_s = 45.0;
  const RunResult a = runClosedForm(c, control);
  control.steady_state.max_duration_s = 90.0;
  const RunResult b = runClosedForm(c, control);
  ASSERT_TRUE(a.steady_state.settled);
  ASSERT_TRUE(b.steady_state.settled);
  EXPECT_EQ(a.steady_state.settle_time_s, b.steady_state.settle_time_s);
  EXPECT_EQ(a.steady_state.amplitude, b.steady_state.amplitude);
  EXPECT_LT(a.steady_state.settle_time_s, 45.0);
  // the run ends where it settled, on a whole number of excitation periods
  EXPECT_DOUBLE_EQ(a.series.time().back(), a.steady_state.settle_time_s);
  const double cycles = a.steady_state.settle_time_s / period;
  EXPECT_NEAR(cycles, std::round(cycles), 1e-9);
  // the last cycles agree to the tolerance
  const auto& amp = a.steady_state.cycle_amplitudes;
  ASSERT_GE(amp.size(), 6u);
  for (std::size_t i = amp.size() - 5; i < amp.size(); ++i)
    EXPECT_NEAR(amp[i], a.steady_state.amplitude, 0.02 * a.steady_state.amplitude);
  const nlohmann::json s = summarizeRun(a);
  EXPECT_TRUE(s.at("steady_state").at("settled").get<bool>());
}

TEST(SteadyState, NotSettledByTheMaximumDurationIsReported) {
  ShippedCase c = loadShipped("rocking");
  c.scenario.speed_mph = 12.0;
  RunControl control = runControlFor(c.scenario, c.vehicle);
  control.steady_state.enabled = true;
  control.steady_state.tolerance = 0.001;
  control.steady_state.max_duration_s = 6.0;
  const RunResult r = runClosedForm(c, control);
  EXPECT_FALSE(r.steady_state.settled);
  EXPECT_NEAR(r.series.time().back(), std::ceil(6.0 / control.excitation_period_s - 1e-9) * control.excitation_period_s,
              1e-9);
  EXPECT_FALSE(summarizeRun(r).at("steady_state").at("settled").get<bool>());
}

TEST(SteadyState, NeedsAPeriodicTrack) {
  const ShippedCase c = loadShipped("bounce");   // two bumps, then smooth track
  RunControl control = runControlFor(c.scenario, c.vehicle);
  control.steady_state.enabled = true;
  try {
    runClosedForm(c, control);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "steady state needs a periodic track excitation (rail joints without an amplitude ramp or an input "
              "end); scenario 'bounce' has none");
  }
}

analysis::SweepResult steadySweep(const ShippedCase& c, const std::vector<double>& speeds, double max_duration_s,
                                  analysis::SweepDirection direction) {
  analysis::SweepOptions o;
  o.engine = "closedform";
  o.integrator = defaultIntegratorOptions("closedform");
  o.jobs = 2;
  o.direction = direction;
  o.steady_state.enabled = true;
  o.steady_state.tolerance = 0.005;
  o.steady_state.cycles = 5;
  o.steady_state.max_duration_s = max_duration_s;
  return analysis::runSweep(c.vehicle, c.scenario, speeds, o);
}

// The complaint: 15-s and 40-s runs gave different critical speeds. Settled runs
// give the same rows, and so the same critical speed, for any long enough maximum.
TEST(SteadyStateSweep, CriticalSpeedDoesNotDependOnTheMaximumDuration) {
  const ShippedCase c = loadShipped("rocking");
  const analysis::SweepResult a = steadySweep(c, {16.0, 17.0, 18.0}, 60.0, analysis::SweepDirection::Independent);
  const analysis::SweepResult b = steadySweep(c, {16.0, 17.0, 18.0}, 120.0, analysis::SweepDirection::Independent);
  EXPECT_EQ(a.critical_metric, "steady_amplitude");
  EXPECT_EQ(a.critical_speed_mph, b.critical_speed_mph);
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    EXPECT_TRUE(a.rows[i].settled) << a.rows[i].speed_mph;
    EXPECT_EQ(a.rows[i].steady_amplitude, b.rows[i].steady_amplitude) << a.rows[i].speed_mph;
  }
}

// Away from the jump the response has one branch: rising and falling sweeps agree to the
// settle tolerance (measured: 0.1%).
TEST(SteadyStateSweep, UpAndDownBranchesAgreeAwayFromTheJump) {
  const ShippedCase c = loadShipped("rocking");
  const analysis::SweepResult r = steadySweep(c, {15.0, 15.5}, 120.0, analysis::SweepDirection::Both);
  ASSERT_EQ(r.up.size(), 2u);
  ASSERT_EQ(r.down.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(r.up[i].speed_mph, r.down[i].speed_mph);
    EXPECT_TRUE(r.up[i].settled && r.down[i].settled);
    EXPECT_NEAR(r.up[i].steady_amplitude, r.down[i].steady_amplitude, 2 * 0.005 * r.up[i].steady_amplitude)
        << r.up[i].speed_mph;
  }
  const nlohmann::json j = analysis::sweepJson(r);
  EXPECT_EQ(j.at("branches").at("up").size(), 2u);
  EXPECT_EQ(j.at("branches").at("down").size(), 2u);
  EXPECT_TRUE(j.at("rows")[0].contains("settled"));
  EXPECT_EQ(j.at("direction"), "both");
}

}  // namespace
}  // namespace railcar
