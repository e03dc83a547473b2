#include "app/DampingCommand.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "app/CommonOptions.h"
#include "app/OptionBounds.h"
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

nlohmann::json dampingReport(const VehicleParameters& v, double f_hz, double A_in) {
  RAILCAR_CHECK(std::isfinite(f_hz) && f_hz > 0.0, "damping", "the frequency must be > 0 Hz");
  RAILCAR_CHECK(std::isfinite(A_in) && A_in > 0.0, "damping", "the amplitude must be > 0 in");
  const DampingParameters& d = v.damping;
  const StrokeFactors kappa = wedgeStrokeFactors(d);
  const StrokeForces F = cycleWedgeForces(v, A_in);          // energy-equivalent stroke forces
  const StrokeForces F_static = staticWedgeForces(v);       // the limits at the static state
  const ShoeForces shoe = c1UpstrokeShoeForces(d.wedge_spring_force_lb, d.wedge_angle_deg,
                                               d.slope_friction_coefficient, d.column_friction_coefficient);
  const double omega = 2.0 * units::kPi * f_hz;
  const double c1_force = c1CycleFrictionForce_lb(d);
  nlohmann::json j;
  j["vehicle_file"] = v.source_file;
  j["truck_type"] = truckTypeName(d.truck_type);
  j["frequency_hz"] = f_hz;
  j["amplitude_in"] = A_in;
  j["friction_force_lb"] = F.mean();   // cycle-mean force of one wedge
  j["equivalent_viscous_lb_s_per_in"] = equivalentViscous_lb_s_per_in(F, f_hz, A_in);
  j["equivalent_viscous_times_f_lb"] = equivalentViscous_lb_s_per_in(F, f_hz, A_in) * f_hz;
  j["upstroke_friction_force_lb"] = F.up_lb;     // variable-damped: the cycle's energy-equivalent
  j["downstroke_friction_force_lb"] = F.down_lb;
  j["static_upstroke_friction_force_lb"] = F_static.up_lb;
  j["static_downstroke_friction_force_lb"] = F_static.down_lb;
  j["upstroke_energy_fraction_geometry"] = upstrokeShare(kappa);   // = F_up / (F_up + F_down)
  j["energy_per_cycle_in_lb"] = 2.0 * A_in * (F.up_lb + F.down_lb);
  j["upstroke_column_friction_per_spring_force"] = kappa.up;
  j["downstroke_column_friction_per_spring_force"] = kappa.down;
  j["static_spring_compression_in"] = staticSpringCompression_in(v);
  j["wedge_spring_rate_lb_per_in"] = wedgeSpringRate_lb_per_in(d);
  j["wedge_friction_force_lb"] = d.wedge_friction_force_lb;   // the file's F (or C-1's)
  // C-1's own chain: free body (eqs 2-5) -> F_u -> F = F_u / 0.65 -> C = 4F/(pi omega A)
  j["c1_slope_normal_force_lb"] = shoe.slope_normal_lb;
  j["c1_column_normal_force_lb"] = shoe.column_normal_lb;
  j["c1_upstroke_friction_force_lb"] = c1UpstrokeFrictionForce_lb(d);
  j["c1_cycle_friction_force_lb"] = c1_force;
  j["c1_equivalent_viscous_lb_s_per_in"] = 4.0 * c1_force / (units::kPi * omega * A_in);
  j["c1_equivalent_viscous_times_f_lb"] = 4.0 * c1_force / (units::kPi * omega * A_in) * f_hz;
  return j;
}

nlohmann::json dampingReportFor(VehicleParameters v, const DampingOptions& o) {
  if (o.frequency_hz && o.speed_mph)
    throw Error("damping: give --frequency-hz or --speed-mph, not both");
  double f_hz = 0.0;
  if (o.frequency_hz) {
    if (!(std::isfinite(*o.frequency_hz) && *o.frequency_hz > 0.0))
      throw Error("damping: --frequency-hz must be > 0 (Hz), got " + std::to_string(*o.frequency_hz));
    f_hz = *o.frequency_hz;
  } else if (o.speed_mph) {
    if (!(std::isfinite(*o.speed_mph) && *o.speed_mph > 0.0))
      throw Error("damping: --speed-mph must be > 0 (f = V/RL), got " + std::to_string(*o.speed_mph));
    v.damping.equivalent_frequency_hz = 0.0;   // f = V/RL of this speed (model/WedgeDamping.h)
    f_hz = wedgeEquivalentFrequency_hz(v, *o.speed_mph);
  } else {
    throw Error("damping: give the frequency: --frequency-hz F (or --speed-mph V for f = V/RL)");
  }
  const double A_in = o.amplitude_in ? *o.amplitude_in : v.damping.equivalent_amplitude_in;
  if (!(std::isfinite(A_in) && A_in > 0.0))
    throw Error("damping: --amplitude-in must be > 0 (in), got " + std::to_string(A_in));
  nlohmann::json j = dampingReport(v, f_hz, A_in);
  requireFiniteJson(j, "damping");   // text or JSON: no inf or NaN leaves (issue 15)
  return j;
}

int runDampingCommand(const DampingOptions& o) {
  VehicleParameters v = loadVehicle(resolveVehiclePath(o.vehicle));
  if (o.truck_type == "constant_damped") v.damping.truck_type = TruckType::ConstantDamped;
  if (o.truck_type == "variable_damped") v.damping.truck_type = TruckType::VariableDamped;
  const nlohmann::json j = dampingReportFor(v, o);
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
