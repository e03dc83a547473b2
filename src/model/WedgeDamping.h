#pragma once
// The friction wedge's equivalent viscous coefficient (App. C-1), one function for
// every engine: C = 4 F / (pi omega A), omega = 2 pi f, with f the rail-joint passing
// frequency V/RL of the run unless the vehicle file fixes it (docs/model.md [choice 11]).
#include "core/Error.h"
#include "core/Units.h"
#include "model/VehicleParameters.h"

namespace railcar {

/// Frequency f (Hz) at which the wedge's equivalent viscous coefficient is taken.
inline double wedgeEquivalentFrequency_hz(const VehicleParameters& v, double speed_mph) {
  return v.damping.equivalent_frequency_hz > 0.0
             ? v.damping.equivalent_frequency_hz
             : speed_mph * units::kInPerSecPerMph / v.track.rail_length_in;
}

/// C = 4 F / (pi * 2 pi f * A), lb s/in, per wedge. Throws railcar::Error when f <= 0
/// (a standing car with f = V/RL) or A <= 0.
inline double wedgeEquivalentViscous_lb_s_per_in(const VehicleParameters& v, double speed_mph) {
  const double f_hz = wedgeEquivalentFrequency_hz(v, speed_mph);
  RAILCAR_CHECK(f_hz > 0.0, "friction wedge",
                "equivalent_frequency_hz: the frequency f of C = 4F/(pi 2 pi f A) must be > 0 "
                "(V/RL is 0 at speed 0: give damping.equivalent_frequency_hz a number)");
  RAILCAR_CHECK(v.damping.equivalent_amplitude_in > 0.0, "friction wedge",
                "equivalent_amplitude_in must be > 0");
  return 4.0 * v.damping.wedge_friction_force_lb /
         (units::kPi * 2.0 * units::kPi * f_hz * v.damping.equivalent_amplitude_in);
}

}  // namespace railcar
