// Issue 13: one loaded model (include/railcar/Model.h), many concurrent runs. The Model's
// vehicle and scenario are shared, never copied; each run builds its own engine (the per-run
// state), so runs in threads give exactly the serial runs' numbers.
#include <exception>
#include <thread>
#include <utility>

#include <gtest/gtest.h>

#include "railcar/railcar.h"

namespace railcar {
namespace {

const Overrides kShort = {{"scenario.duration_s", "0.3"}};

/// Issue 13: one loaded model, many concurrent runs. Each run builds its own engine from the
/// shared (never copied) vehicle; two runs in two threads give exactly the serial runs' numbers.
TEST(PublicApi, TwoThreadsOnOneModelGiveTheSerialResults) {
  const Model m = loadModelFiles("", "rocking", kShort);
  const Model copy = m;   // shares the vehicle and scenario
  EXPECT_EQ(copy.vehicle.get(), m.vehicle.get());
  EXPECT_EQ(copy.scenario.get(), m.scenario.get());
  RunOptions a, b;
  a.engine = "closedform";
  b.engine = "simbody";
  const RunResult serial_a = runModel(m, a), serial_b = runModel(m, b);
  RunResult concurrent_a, concurrent_b;
  std::exception_ptr error;
  std::thread other([&] {
    try {
      concurrent_b = runModel(copy, b);
    } catch (...) {
      error = std::current_exception();
    }
  });
  concurrent_a = runModel(m, a);
  other.join();
  if (error) std::rethrow_exception(error);
  for (const auto& [serial, concurrent] : {std::pair{&serial_a, &concurrent_a}, std::pair{&serial_b, &concurrent_b}}) {
    ASSERT_EQ(serial->series.size(), concurrent->series.size());
    EXPECT_GT(serial->series.size(), 10u);
    for (const std::string& name : serial->series.channelNames())
      EXPECT_EQ(serial->series.column(name), concurrent->series.column(name)) << name;
    EXPECT_EQ(serial->final_state, concurrent->final_state);
    EXPECT_EQ(summarizeRun(*serial).dump(), summarizeRun(*concurrent).dump());
  }
  // the engines did differ: the check compares two different runs, not one run with itself
  EXPECT_NE(serial_a.series.column("carbody_roll_deg"), serial_b.series.column("carbody_roll_deg"));
}

}  // namespace
}  // namespace railcar
