#include "scenario/TrackInput.h"

#include <cmath>

#include "core/Units.h"

namespace railcar {

TrackInput::TrackInput(const Scenario& scenario, const VehicleParameters& vehicle)
    : profile_(scenario.track), coupler_(scenario.coupler) {
  const double pi = units::kPi;
  const double RL = vehicle.track.rail_length_in;
  const double speed_in_per_s = scenario.speed_mph * units::kInPerSecPerMph;
  omega_ = pi * speed_in_per_s / RL;                          // C-5: omega = pi VEL / RL
  const double phi1 = pi / 2.0;                               // half a rail: right-rail stagger
  const double phi2 = pi * vehicle.truck.axle_spacing_in / RL;         // trailing axle
  const double phi3 = pi * vehicle.track.truck_center_distance_in / RL;  // rear truck
  const double phi4 = phi1 + phi3;
  const double phi5 = phi2 + phi3;
  if (profile_.stagger == JointStagger::HalfStaggered) {
    // C-5 (a), rocking: V1..V8 = S|sin(wt - phase)|
    phase_ = {0.0, phi1, phi2, phi2 + phi1, phi3, phi4, phi5, phi5 + phi1};
  } else {
    // C-5 bounce: joints in phase, V2 = V1, V4 = V3, V6 = V5, V8 = V7
    phase_ = {0.0, 0.0, phi2, phi2, phi3, phi3, phi5, phi5};
  }
}

double TrackInput::jointPassingFrequency_hz() const { return omega_ / units::kPi; }

RailInputs TrackInput::at(double t) const {
  RailInputs in;
  // right-continuous: smooth track from input_end_s on (integrators stop there)
  const bool ended = profile_.input_end_s > 0.0 && t >= profile_.input_end_s;
  if (!ended && profile_.amplitude_in > 0.0) {
    // Amplitude S(t): ramp SI*t capped at S (listing ACCELN 000763-000766), or S.
    double S = profile_.amplitude_in, S_dot = 0.0;
    if (profile_.amplitude_ramp_in_per_s > 0.0 && profile_.amplitude_ramp_in_per_s * t < S) {
      S = profile_.amplitude_ramp_in_per_s * t;
      S_dot = profile_.amplitude_ramp_in_per_s;
    }
    for (int i = 0; i < 8; ++i) {
      const double arg = omega_ * t - phase_[i];
      const double s = std::sin(arg);
      const double sgn = (s > 0.0) - (s < 0.0);
      in.v[i] = S * std::fabs(s);
      in.v_dot[i] = S_dot * std::fabs(s) + S * omega_ * std::cos(arg) * sgn;
    }
    // C-5 (b): lateral inputs on the left rail (R9, R11, R13, R15 = V1/2, V3/2, V5/2, V7/2),
    // zero on the right rail (R10, R12, R14, R16).
    for (int axle = 0; axle < 4; ++axle) {
      in.r[2 * axle] = profile_.lateral_to_vertical_ratio * in.v[2 * axle];
      in.r_dot[2 * axle] = profile_.lateral_to_vertical_ratio * in.v_dot[2 * axle];
    }
  }
  if (coupler_.amplitude_in > 0.0) {
    const double w = 2.0 * units::kPi * coupler_.frequency_hz;
    in.coupler_in = coupler_.amplitude_in * std::sin(w * t);
    in.coupler_dot_in_per_s = coupler_.amplitude_in * w * std::cos(w * t);
  }
  return in;
}

}  // namespace railcar
