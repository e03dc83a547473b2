// Accuracy of the runs: the default adaptive tolerance is converged for the
// headline outputs, RK4 converges at fourth order on the model, the two
// integrators agree.
#include "engines/EngineRegistry.h"
#include "sim/Simulation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/Error.h"
#include "model/VehicleLoader.h"
#include "output/Summary.h"
#include "scenario/ScenarioLoader.h"
#include "solver/Integrators.h"
#include "support/ShippedModels.h"

namespace railcar {
namespace {

using RunSetup = test_support::ShippedCase;
RunSetup setup(const std::string& name) { return test_support::loadShipped(name); }

nlohmann::json runSummary(const RunSetup& s, const IntegratorOptions& io) {
  auto engine = makeEngine("closedform", s.vehicle, s.scenario);
  return summarizeRun(simulate(*engine, s.scenario, io, {}, runControlFor(s.scenario, s.vehicle)));
}

const char* kHeadline[] = {"max_roll_pp_deg",           "max_centerplate_front_lb",
                           "max_centerplate_rear_lb",   "max_bolster_front_lateral_lb",
                           "max_wheels_front_left_lb",  "max_wheel_load_lb",
                           "freight_lateral_pp_g",      "freight_vertical_pp_g"};

/// Issue contract: halving the default tolerance changes the headline outputs by < 0.1%.
TEST(SimulationAccuracy, HalvingTheDefaultToleranceChangesHeadlinesByLessThanTenthPercent) {
  for (const char* name : {"rocking", "bounce"}) {
    const RunSetup s = setup(name);
    IntegratorOptions def;
    IntegratorOptions half = def;
    half.relative_tolerance *= 0.5;
    half.absolute_tolerance *= 0.5;
    const auto a = runSummary(s, def), b = runSummary(s, half);
    for (const char* key : kHeadline) {
      const double x = a[key].get<double>(), y = b[key].get<double>();
      if (std::fabs(y) < 1e-9) {   // zero by symmetry (bounce: roll, lateral): stays zero
        EXPECT_LT(std::fabs(x), 1e-9) << name << " " << key;
        continue;
      }
      EXPECT_LT(std::fabs(x - y), 1e-3 * std::fabs(y)) << name << " " << key << ": " << x << " vs " << y;
    }
  }
}

TEST(SimulationAccuracy, RK4AndAdaptiveAgreeOnRocking) {
  const RunSetup s = setup("rocking");
  IntegratorOptions rk4;
  rk4.kind = IntegratorKind::RK4;
  rk4.rk4_step_s = 2e-4;
  const auto a = runSummary(s, rk4), b = runSummary(s, IntegratorOptions{});
  for (const char* key : kHeadline)
    EXPECT_LT(std::fabs(a[key].get<double>() - b[key].get<double>()), 1e-4 * std::fabs(b[key].get<double>()))
        << key;
}

/// RK4 on the 27-DOF model: smooth case (free vibration from a kick, viscous damping,
/// clearances open, no rail input), error at t = 0.5 s against a tight adaptive run.
TEST(SimulationAccuracy, RK4ConvergesAtFourthOrderOnTheModel) {
  RunSetup s = setup("bounce");
  s.scenario.track = TrackSpec{};   // smooth track
  s.scenario.coupler.amplitude_in = 0.0;
  auto engine = makeEngine("closedform", s.vehicle, s.scenario);
  Eigen::VectorXd y0 = engine->stateAtRest(engine->staticEquilibrium(RailInputs{}));
  const int n = engine->numCoordinates();
  y0[n + 0] = 1.0;    // lateral velocity, in/s
  y0[n + 2] = 2.0;    // bounce
  y0[n + 3] = 0.02;   // roll rate, rad/s
  y0[n + 15] = 1.0;   // front truck bounce
  auto f = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& yd) { engine->derivative(t, y, yd); };
  solver::OutputGrid grid{0.0, 0.5, 0.5};
  Eigen::VectorXd ref, y;
  solver::AdaptiveOptions tight;
  tight.relative_tolerance = 1e-12;
  tight.absolute_tolerance = 1e-14;
  solver::integrateDopri5(f, y0, grid, tight, {}, [&](double, const Eigen::VectorXd& yy) { ref = yy; });
  auto err = [&](double h) {
    solver::integrateRK4(f, y0, grid, h, {}, [&](double, const Eigen::VectorXd& yy) { y = yy; });
    return (y.head(2 * n) - ref.head(2 * n)).lpNorm<Eigen::Infinity>();
  };
  const double e1 = err(8e-4), e2 = err(4e-4), e3 = err(2e-4);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.3) << e1 << " " << e2;
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.3) << e2 << " " << e3;
}

TEST(Simulation, UnknownEngineIsAnError) {
  const RunSetup s = setup("rocking");
  try {
    makeEngine("bogus", s.vehicle, s.scenario);
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_STREQ(e.what(), "unknown engine 'bogus' (expected: closedform, simbody, compiled)");
    EXPECT_EQ(e.argument(), "engine");
  }
}

}  // namespace
}  // namespace railcar
