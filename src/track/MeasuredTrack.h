#pragma once
// `measured` source: a geometry file (GeometryFile.h), resampled and optionally band-passed
// (docs/track.md "Measured track"):
//  1. linear interpolation onto a uniform grid at the file's median spacing h0 (the samples
//     themselves for a uniformly spaced file);
//  2. anti-aliasing when the resampling spacing h > h0: zero-phase low-pass, gain 1 up to
//     0.8 of the new Nyquist wavenumber 1/(2h), raised-cosine to 0 at 1/(2h);
//  3. optional band-pass [min, max] wavelength: gain 1 for 1/max <= k <= 1/min, raised-cosine
//     edges to 0 at 0.8/max and 1.25/min (the straight line through the ends is removed);
//  4. cubic Hermite samples on the grid of spacing h (SampledTrack).
// The leading axle is at file distance start at t = 0 (default: the file's first distance
// plus the car's axle span, so every wheel starts on the file); no looping. A run that needs
// track outside the file is an error naming the file (past_end: error) or runs on smooth
// track there (past_end: smooth).
#include <memory>
#include <string>

#include "track/GeometryFile.h"
#include "track/SampledTrack.h"
#include "track/TrackSource.h"
#include "track/TrackSpec.h"

namespace railcar {

/// Steps 1-4 for a file already read; `spacing_in` 0: h0.
SampledTrack resampleGeometry(const GeometryData& g, double spacing_in, double band_min_in,
                              double band_max_in, SampledTrack::Outside outside);

/// Steps 1-4 for the spec's file: reads it and resamples it (what MeasuredTrack does when the spec
/// holds no `resampled` track). Throws railcar::InputError naming the file for a bad file.
std::shared_ptr<const SampledTrack> readMeasuredTrack(const MeasuredSpec& spec);

/// Reads and resamples every measured source of `spec` once into its `resampled` (those not
/// yet read), so that the tracks built from copies of `spec` (a sweep's cases, on any thread)
/// share the one immutable result instead of each parsing the file again: the same samples
/// bit for bit, the speed and run-length checks still made by each MeasuredTrack.
void shareMeasuredTracks(TrackSpec& spec);

class MeasuredTrack : public ProfileSource {
 public:
  /// `run_length_in`: distance the leading axle travels (V x duration); 0: no range check.
  /// Throws railcar::InputError naming the file for a bad file, a spacing too coarse for
  /// the speed (Nyquist V/(2h) below kMinNyquist_hz) or a run longer than the file.
  MeasuredTrack(const MeasuredSpec& spec, const WheelBase& wheels, double run_length_in);
  RailPoint geometry(double s_in) const override;

  const SampledTrack& samples() const { return *track_; }
  double start_in() const { return start_in_; }

  /// The input at the file's Nyquist wavenumber reaches the wheels at V/(2h); below this a
  /// file cannot represent the car's suspension modes (the paper's are 1-10 Hz, Table 2).
  static constexpr double kMinNyquist_hz = 10.0;

 private:
  MeasuredSpec spec_;
  std::shared_ptr<const SampledTrack> track_;   // immutable, possibly shared (shareMeasuredTracks)
  double start_in_ = 0.0;
};

}  // namespace railcar
