#pragma once
// Rail inputs of App. C-5: rectified-sine vertical profiles V1..V8 at the eight
// wheels, lateral profiles R9..R16, and the coupler displacement, as functions
// of time for a car moving at constant speed.
#include "model/VehicleParameters.h"
#include "scenario/Scenario.h"

namespace railcar {

class TrackInput {
 public:
  TrackInput(const Scenario& scenario, const VehicleParameters& vehicle);

  /// Inputs and their time derivatives at time t (s).
  RailInputs at(double t) const;

  /// omega = pi V / RL (C-5), rad/s.
  double omega_rad_per_s() const { return omega_; }
  /// Rail-joint passing frequency V/RL, Hz: the fundamental of |sin(omega t)|.
  double jointPassingFrequency_hz() const;

 private:
  TrackProfile profile_;
  CouplerInput coupler_;
  double omega_;
  std::array<double, 8> phase_;    // phi of each wheel (C-5)
};

}  // namespace railcar
