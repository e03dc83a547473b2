#pragma once
// The inputs of a run: the scenario's track (src/track: the sum of its sources, each wheel
// at its own axle position, rates = slope x speed) and the coupler displacement, as
// functions of time for a car moving at constant speed. Both engines read it.
#include <memory>

#include "model/VehicleParameters.h"
#include "scenario/Scenario.h"
#include "track/Track.h"

namespace railcar {

class TrackInput {
 public:
  /// Builds the track for the scenario's speed and duration. Throws railcar::Error /
  /// InputError for a bad track source (e.g. a geometry file shorter than the run).
  TrackInput(const Scenario& scenario, const VehicleParameters& vehicle);

  /// Inputs and their time derivatives at time t (s).
  RailInputs at(double t) const;

  /// Rail-joint passing frequency V/RL of the vehicle's rail length, Hz: the fundamental
  /// of the C-5 input |sin(omega t)|, omega = pi V / RL.
  double jointPassingFrequency_hz() const { return joint_passing_hz_; }
  /// Times in (0, t_end) where the inputs have a kink (Track::kinkTimes), sorted.
  std::vector<double> kinkTimes(double t_end) const { return track_->kinkTimes(t_end); }
  const Track& track() const { return *track_; }

 private:
  std::shared_ptr<const Track> track_;   // immutable, shared by copies
  CouplerInput coupler_;
  double joint_passing_hz_;
};

}  // namespace railcar
