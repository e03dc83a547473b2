// The friction wedges' damping study (include/railcar/Damping.h), for `railcar damping` and Python.
#include "railcar/Damping.h"

#include <cmath>

#include "core/Error.h"
#include "core/InputSpelling.h"
#include "core/Units.h"
#include "model/WedgeDamping.h"
#include "output/FiniteJson.h"

namespace railcar {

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

nlohmann::json dampingStudy(VehicleParameters v, const DampingStudyOptions& o) {
  if (o.frequency_hz && o.speed_mph)
    throw Error("damping: give " + spellInput("frequency_hz") + " or " + spellInput("speed_mph") + ", not both");
  double f_hz = 0.0;
  if (o.frequency_hz) {
    if (!(std::isfinite(*o.frequency_hz) && *o.frequency_hz > 0.0))
      throw Error("damping: " + spellInput("frequency_hz") + " must be > 0 (Hz), got " + std::to_string(*o.frequency_hz));
    f_hz = *o.frequency_hz;
  } else if (o.speed_mph) {
    if (!(std::isfinite(*o.speed_mph) && *o.speed_mph > 0.0))
      throw Error("damping: " + spellInput("speed_mph") + " must be > 0 (f = V/RL), got " + std::to_string(*o.speed_mph));
    v.damping.equivalent_frequency_hz = 0.0;   // f = V/RL of this speed (model/WedgeDamping.h)
    f_hz = wedgeEquivalentFrequency_hz(v, *o.speed_mph);
  } else {
    throw Error("damping: give the frequency: " + spellInput("frequency_hz", "F") + " (or " + spellInput("speed_mph", "V") +
                " for f = V/RL)");
  }
  const double A_in = o.amplitude_in ? *o.amplitude_in : v.damping.equivalent_amplitude_in;
  if (!(std::isfinite(A_in) && A_in > 0.0))
    throw Error("damping: " + spellInput("amplitude_in") + " must be > 0 (in), got " + std::to_string(A_in));
  nlohmann::json j = dampingReport(v, f_hz, A_in);
  requireFiniteJson(j, "damping");   // text or JSON: no inf or NaN leaves (issue 15)
  return j;
}

}  // namespace railcar
