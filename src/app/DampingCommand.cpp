#include "app/DampingCommand.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "app/CommonOptions.h"
#include "railcar/Damping.h"
#include "railcar/OptionBounds.h"
#include "core/Error.h"
#include "core/Units.h"
#include "model/VehicleLoader.h"
#include "scenario/ScenarioBounds.h"
#include "scenario/ScenarioLoader.h"
#include "model/WedgeDamping.h"
#include "output/FiniteJson.h"

namespace railcar::app {

CLI::App* addDampingCommand(CLI::App& app, DampingOptions& o) {
  auto* cmd = app.add_subcommand(
      "damping", "the friction wedges' up- and down-stroke forces and their equivalent viscous coefficient "
                 "(App. C-1's energy balance) at a frequency and amplitude (docs/damping.md)");
  cmd->add_option("--vehicle", o.vehicle, "vehicle file (default: models/boxcar70.yaml)");
  cmd->add_option("--truck-type", o.truck_type,
                  "constant_damped | variable_damped (default: the vehicle file's damping.truck_type)")
      ->check(CLI::IsMember({"constant_damped", "variable_damped"}));
  cmd->add_option("--frequency-hz", o.frequency_hz, "frequency f of the motion x = A sin(2 pi f t), Hz")
      ->check(checkedNumber(option_bounds::kDampingFrequency));
  cmd->add_option("--speed-mph", o.speed_mph,
                  "instead of --frequency-hz: f = V/RL, the rail-joint passing frequency at this speed")
      ->check(checkedNumber(scenario_bounds::kSpeed));
  cmd->add_option("--amplitude-in", o.amplitude_in,
                  "amplitude A of the motion, in (default: the vehicle file's damping.equivalent_amplitude_in)")
      ->check(checkedNumber(option_bounds::kDampingAmplitude));
  cmd->add_flag("--json", o.json, "print JSON");
  return cmd;
}

int runDampingCommand(const DampingOptions& o) {
  VehicleParameters v = loadVehicle(resolveVehiclePath(o.vehicle));
  if (o.truck_type == "constant_damped") v.damping.truck_type = TruckType::ConstantDamped;
  if (o.truck_type == "variable_damped") v.damping.truck_type = TruckType::VariableDamped;
  const nlohmann::json j = dampingStudy(v, {o.frequency_hz, o.speed_mph, o.amplitude_in});
  const double f_hz = j["frequency_hz"].get<double>(), A_in = j["amplitude_in"].get<double>();
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::ostringstream s;
  s << std::fixed;
  s << "friction wedges of " << v.source_file << " (" << j["truck_type"].get<std::string>() << "), per wedge\n";
  s << std::setprecision(3) << "  motion x = A sin(2 pi f t): f = " << f_hz << " Hz, A = " << A_in << " in\n";
  s << std::setprecision(0);
  s << "  friction limit at the static state, upstroke   " << std::setw(8)
    << j["static_upstroke_friction_force_lb"].get<double>() << " lb\n";
  s << "  friction limit at the static state, downstroke " << std::setw(8)
    << j["static_downstroke_friction_force_lb"].get<double>() << " lb\n";
  s << "  energy-equivalent stroke forces over the cycle " << std::setw(8)
    << j["upstroke_friction_force_lb"].get<double>() << " / " << j["downstroke_friction_force_lb"].get<double>()
    << " lb\n";
  s << "  cycle-mean friction force                    " << std::setw(8) << j["friction_force_lb"].get<double>() << " lb\n";
  s << std::setprecision(1);
  s << "  equivalent viscous coefficient              " << std::setw(8) << j["equivalent_viscous_lb_s_per_in"].get<double>()
    << " lb s/in  (= " << j["equivalent_viscous_times_f_lb"].get<double>() << "/f)\n";
  s << std::setprecision(3) << "  upstroke share of the cycle energy           " << std::setw(8)
    << j["upstroke_energy_fraction_geometry"].get<double>() << "  (wedge geometry; C-1 states "
    << std::setprecision(2) << v.damping.upstroke_energy_fraction << ")\n";
  s << std::setprecision(1);
  s << "C-1's chain: F_u = " << j["c1_upstroke_friction_force_lb"].get<double>() << " lb (eqs 2-5), F = F_u / "
    << std::setprecision(2) << v.damping.upstroke_energy_fraction << std::setprecision(1) << " = " << j["c1_cycle_friction_force_lb"].get<double>()
    << " lb, C = 4F/(pi 2 pi f A) = " << j["c1_equivalent_viscous_lb_s_per_in"].get<double>() << " lb s/in (= "
    << j["c1_equivalent_viscous_times_f_lb"].get<double>() << "/f)\n";
  std::cout << s.str();
  return 0;
}

}  // namespace railcar::app
