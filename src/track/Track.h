#pragma once
// A track: the sum of its sources (TrackSpec), as rail inputs V1..V8, R9..R16 and rates at
// each instant for a car at constant speed (docs/track.md). Immutable once built; both
// engines read it through TrackInput.
#include <memory>
#include <vector>

#include "model/VehicleParameters.h"
#include "track/TrackSource.h"
#include "track/TrackSpec.h"

namespace railcar {

class Track {
 public:
  /// `run_length_in`: distance the leading axle travels in the run (V x duration), for the
  /// range checks of measured files and the extent of random tracks; 0 for geometry only
  /// (random tracks then cover 0..1 in: use Track::geometryOver). Throws railcar::Error /
  /// InputError for a bad source.
  Track(const TrackSpec& spec, const VehicleParameters& vehicle, double speed_in_per_s, double run_length_in);

  /// The summed inputs at time t (coupler fields zero).
  RailInputs at(double t) const;
  /// The summed geometry at distance s (leading axle at s = 0 when t = 0).
  RailPoint geometry(double s_in) const;
  /// The sources' kink times in (0, t_end), sorted (TrackSource::appendKinkTimes).
  std::vector<double> kinkTimes(double t_end) const;

  const WheelBase& wheels() const { return wheels_; }
  const std::vector<std::unique_ptr<TrackSource>>& sources() const { return sources_; }

 private:
  WheelBase wheels_;
  std::vector<std::unique_ptr<TrackSource>> sources_;
};

/// The wheels of `vehicle` at a speed: axles 0, B1, D, D + B1 behind the leading one.
WheelBase wheelBase(const VehicleParameters& vehicle, double speed_in_per_s);

}  // namespace railcar
