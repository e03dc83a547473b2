#pragma once
// The shipped vehicle (models/boxcar70.yaml) with one of the shipped scenarios,
// loaded through the same loaders as the command line.
#include <string>

#include "model/VehicleLoader.h"
#include "scenario/ScenarioLoader.h"

namespace railcar::test_support {

struct ShippedCase {
  VehicleParameters vehicle;
  Scenario scenario;
};

inline ShippedCase loadShipped(const std::string& scenario_name) {
  ShippedCase c;
  c.vehicle = loadVehicle(resolveVehiclePath(""));
  c.scenario = loadScenario(resolveScenarioPath(scenario_name), c.vehicle);
  return c;
}

}  // namespace railcar::test_support
