// Several freight elements (scenario/FreightElements.h): one element in the list is today's
// freight element exactly (both engines); two identical elements at the same place have
// identical channels, and two half elements together move as the whole one; the closed form
// refuses more than one; the scenario key's errors.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "closedform/ClosedFormModel.h"
#include "core/Error.h"
#include "engines/EngineRegistry.h"
#include "scenario/FreightElements.h"
#include "scenario/ScenarioLoader.h"
#include "sim/Simulation.h"
#include "simbody/SimbodyModel.h"
#include "support/EnergyBalance.h"
#include "support/ShippedModels.h"
#include "support/TempFiles.h"

namespace railcar::simbody {
namespace {

/// The paper's element as a list entry named `name` (the vehicle's freight at the scenario's place).
FreightElement paperElement(const test_support::ShippedCase& f, const std::string& name) {
  FreightElement e = freightElements(f.vehicle, f.scenario).front();
  e.name = name;
  e.location.name = name;
  return e;
}

RunResult runOn(Engine& e, const Scenario& s) { return simulate(e, s, defaultIntegratorOptions(e.name())); }

TEST(FreightElements, OneElementInTheListIsTodaysFreightElementExactly) {
  auto f = test_support::loadShipped("rocking");   // freight at the roof
  f.scenario.duration_s = 1.0;
  Scenario listed = f.scenario;
  listed.freight_elements = {paperElement(f, "roof")};
  SimbodyModel a(f.vehicle, f.scenario, {f.vehicle.damping.model}), b(f.vehicle, listed, {f.vehicle.damping.model});
  closedform::ClosedFormModel ca(f.vehicle, f.scenario, {f.vehicle.damping.model}),
      cb(f.vehicle, listed, {f.vehicle.damping.model});
  for (auto [x, y] : {std::pair<Engine*, Engine*>{&a, &b}, {&ca, &cb}}) {
    const RunResult ra = runOn(*x, f.scenario), rb = runOn(*y, listed);
    ASSERT_EQ(ra.series.size(), rb.series.size());
    ASSERT_EQ(rb.series.channelNames().size(), ra.series.channelNames().size() + 3) << x->name();
    for (const std::string& c : ra.series.channelNames())
      for (std::size_t k = 0; k < ra.series.size(); ++k)
        ASSERT_EQ(ra.series.column(c)[k], rb.series.column(c)[k]) << x->name() << " " << c << " at sample " << k;
    for (const char* axis : {"lateral", "longitudinal", "vertical"})
      EXPECT_EQ(rb.series.column(std::string("freight_roof_") + axis + "_accel_g"),
                ra.series.column(std::string("freight_") + axis + "_accel_g"))
          << x->name() << " " << axis;
  }
}

TEST(FreightElements, TwoIdenticalElementsAtOnePlaceHaveIdenticalChannels) {
  auto f = test_support::loadShipped("rocking");
  f.scenario.duration_s = 1.0;
  Scenario two = f.scenario;
  two.freight_elements = {paperElement(f, "a"), paperElement(f, "b")};
  SimbodyModel m(f.vehicle, two, {f.vehicle.damping.model});
  EXPECT_EQ(m.numCoordinates(), 30);
  EXPECT_EQ(m.numMobilities(), 30);
  // tight tolerances: the energy balance below is the integration error of the energy states
  IntegratorOptions io;
  io.relative_tolerance = 1e-9;
  io.absolute_tolerance = 1e-11;
  const RunResult r = simulate(m, two, io);
  // identical to round-off (the static equilibrium's Newton steps mix the coordinates: 1e-18 g
  // at t = 0), and the first is the paper's element's channels
  for (const char* axis : {"lateral", "longitudinal", "vertical"}) {
    const auto& ca = r.series.column(std::string("freight_a_") + axis + "_accel_g");
    const auto& cb = r.series.column(std::string("freight_b_") + axis + "_accel_g");
    EXPECT_EQ(ca, r.series.column(std::string("freight_") + axis + "_accel_g")) << axis;
    const double scale = test_support::maxAbs(ca);
    ASSERT_GT(scale, 1e-3) << axis;
    double diff = 0;
    for (std::size_t k = 0; k < ca.size(); ++k) diff = std::max(diff, std::fabs(ca[k] - cb[k]));
    EXPECT_LT(diff, 1e-10 * scale) << axis;
  }
  // energy bookkeeping closes with the extra body (stored + dissipated - input = constant) as
  // well as with the paper's one element: the imbalance is the integration error of the energy
  // states at this tolerance (docs/simbody.md), not an energy the extra body adds or loses
  SimbodyModel one(f.vehicle, f.scenario, {f.vehicle.damping.model});
  const auto b1 = test_support::energyBalance(simulate(one, f.scenario, io).series);
  const auto b2 = test_support::energyBalance(r.series);
  ASSERT_GT(b2.dissipated_in_lb, 100.0);
  RecordProperty("imbalance_one_element_in_lb", std::to_string(b1.worst_imbalance_in_lb));
  RecordProperty("imbalance_two_elements_in_lb", std::to_string(b2.worst_imbalance_in_lb));
  EXPECT_LT(b2.worst_imbalance_in_lb, 1e-4 * b2.dissipated_in_lb);
  EXPECT_LT(b2.worst_imbalance_in_lb, 3.0 * b1.worst_imbalance_in_lb + 1e-6 * b2.dissipated_in_lb);
}

TEST(FreightElements, TwoHalfElementsTogetherMoveAsTheWholeOne) {
  // two elements of half the weight, stiffness and damping at the same place: the same motion as
  // the paper's element (to the integrator's tolerance: the state vectors differ in size)
  auto f = test_support::loadShipped("rocking");
  f.scenario.duration_s = 2.0;
  Scenario halves = f.scenario;
  FreightElement h = paperElement(f, "h1");
  h.weight_lb *= 0.5;
  for (int k = 0; k < 3; ++k) {
    h.stiffness_lb_per_in[k] *= 0.5;
    h.damping_lb_s_per_in[k] *= 0.5;
  }
  FreightElement h2 = h;
  h2.name = "h2";
  halves.freight_elements = {h, h2};
  SimbodyModel whole(f.vehicle, f.scenario, {f.vehicle.damping.model}), split(f.vehicle, halves, {f.vehicle.damping.model});
  const RunResult rw = runOn(whole, f.scenario), rs = runOn(split, halves);
  for (const char* c : {"freight_lateral_accel_g", "freight_vertical_accel_g", "carbody_roll_deg"}) {
    const auto& a = rw.series.column(c);
    const auto& b = rs.series.column(c);
    double pp_lo = a[0], pp_hi = a[0], diff = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      pp_lo = std::min(pp_lo, a[k]);
      pp_hi = std::max(pp_hi, a[k]);
      diff = std::max(diff, std::fabs(a[k] - b[k]));
    }
    EXPECT_LT(diff, 2e-3 * (pp_hi - pp_lo)) << c;
  }
}

TEST(FreightElements, ClosedFormRefusesMoreThanOne) {
  auto f = test_support::loadShipped("rocking");
  Scenario two = f.scenario;
  two.freight_elements = {paperElement(f, "door"), paperElement(f, "roof")};
  try {
    closedform::ClosedFormModel m(f.vehicle, two, {f.vehicle.damping.model});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "closedform: the scenario " + two.source_file +
                                         " lists 2 freight elements (door, roof); the closedform engine has the "
                                         "paper's one freight element: use engine = simbody");
  }
  Scenario aniso = f.scenario;
  aniso.freight_elements = {paperElement(f, "door")};
  aniso.freight_elements[0].stiffness_lb_per_in[2] *= 2;
  EXPECT_THROW(closedform::ClosedFormModel(f.vehicle, aniso, {f.vehicle.damping.model}), Error);
}

std::string withElements(const std::string& scenario_text, const std::string& elements) {
  std::string s = test::replaced(scenario_text, "freight_location: roof", elements);
  return s;
}

TEST(FreightElements, ScenarioKeyIsReadAndChecked) {
  const auto f = test_support::loadShipped("rocking");
  const std::string text = test::readText(f.scenario.source_file);
  const std::string one =
      "freight_elements:\n"
      "  door:\n    weight_lb: 150\n    stiffness_lateral_lb_per_in: 100\n    stiffness_longitudinal_lb_per_in: 200\n"
      "    stiffness_vertical_lb_per_in: 300\n    damping_lateral_lb_s_per_in: 1\n    damping_longitudinal_lb_s_per_in: 2\n"
      "    damping_vertical_lb_s_per_in: 3\n    lateral_in: 10\n    longitudinal_in: 300\n    vertical_in: -70\n"
      "  roof:\n    weight_lb: 50\n    stiffness_lateral_lb_per_in: 1\n    stiffness_longitudinal_lb_per_in: 1\n"
      "    stiffness_vertical_lb_per_in: 1\n    damping_lateral_lb_s_per_in: 0\n    damping_longitudinal_lb_s_per_in: 0\n"
      "    damping_vertical_lb_s_per_in: 0\n    lateral_in: 0\n    longitudinal_in: 0\n    vertical_in: 48\n";
  test::TempDir d;
  test::writeText(d.file("plan.yaml"), withElements(text, one));
  const Scenario s = loadScenario(d.file("plan.yaml"), f.vehicle);
  ASSERT_EQ(s.freight_elements.size(), 2u);
  EXPECT_EQ(s.freight_elements[0].name, "door");
  EXPECT_EQ(s.freight_elements[0].stiffness_lb_per_in[1], 200);
  EXPECT_EQ(s.freight_elements[0].damping_lb_s_per_in[2], 3);
  EXPECT_EQ(s.freight.longitudinal_in, 300);   // the first element's place
  EXPECT_EQ(freightElementChannelNames(s)[3], "freight_roof_lateral_accel_g");
  // both keys: refused
  test::writeText(d.file("both.yaml"), withElements(text, "freight_location: roof\n" + one));
  try {
    loadScenario(d.file("both.yaml"), f.vehicle);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), d.file("both.yaml") +
                                         ": freight_location: give either freight_location (the paper's one freight "
                                         "element) or freight_elements, not both");
  }
  // a negative weight names the element and field
  test::writeText(d.file("neg.yaml"), withElements(text, test::replaced(one, "weight_lb: 50", "weight_lb: -5")));
  try {
    loadScenario(d.file("neg.yaml"), f.vehicle);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("freight_elements.roof.weight_lb"), std::string::npos) << e.what();
  }
  // --freight-location cannot move a listed element
  Scenario sc = s;
  EXPECT_THROW(applyScenarioOverrides(sc, std::nullopt, std::nullopt, "roof", f.vehicle), Error);
}

}  // namespace
}  // namespace railcar::simbody
