#pragma once
// What a track is made of (docs/track.md): a list of sources whose rail inputs are summed.
// Plain data, read by TrackSpecLoader from a scenario's `track:` key or from a track spec
// file (schema railcar-track-1); turned into rail inputs by Track. Lengths in inches
// inside (files give ft and in; converted at the boundary).
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace railcar {

class SampledTrack;   // track/SampledTrack.h

/// Joints of the right rail relative to the left (App. C-5): half a rail length behind
/// (rocking), at the same place (bounce), or `stagger_offset_in` behind.
enum class JointStagger { HalfStaggered, InPhase, Offset };
/// Shape of the rail surface between joints, u in [0, 1) along one rail (docs/track.md):
/// rectified sine S sin(pi u) (C-5), versine S sin^2(pi u), half cosine: a dip of length l
/// at each joint, S (1 - cos(pi d / l)) for |d| < l/2 (d: distance from the joint), S elsewhere.
enum class JointShape { RectifiedSine, Versine, HalfCosine };

/// `rail_joints`: the C-5 cusps, generalized. With the defaults below and a ramp/end as
/// in the paper's listings, exactly today's C-5 inputs (tested bit-identical).
struct RailJointsSpec {
  double amplitude_in = 0.0;                 // S
  double rail_length_in = 0.0;               // RL; 0: the vehicle file's track.rail_length_in
  JointShape shape = JointShape::RectifiedSine;
  double joint_length_in = 0.0;              // half_cosine dip length l; 0: the rail length
  JointStagger stagger = JointStagger::HalfStaggered;
  double stagger_offset_in = 0.0;            // Offset only
  int cycles = 0;                            // rails with joints on each rail, then smooth; 0: no end
  double amplitude_ramp_in_per_s = 0.0;      // S = ramp t capped at S (listing 000763); 0: none
  double input_end_s = 0.0;                  // smooth track from this time on (listing 000767); 0: never
  double lateral_to_vertical_ratio = 0.0;    // left-rail lateral = ratio x left vertical (C-5 b)
};

/// `measured`: a geometry file (docs/track.md "Geometry files").
enum class PastEnd { Error, Smooth };
struct MeasuredSpec {
  std::string file;                          // path (relative paths: to the spec's folder)
  double spacing_in = 0.0;                   // resampling spacing; 0: the file's median spacing
  double band_min_wavelength_in = 0.0;       // optional band-pass; both 0: none
  double band_max_wavelength_in = 0.0;
  bool start_given = false;
  double start_in = 0.0;                     // leading axle at t = 0; default: the file's first
                                             // distance + the car's axle span (all wheels on the file)
  PastEnd past_end = PastEnd::Error;
  double scale = 1.0;                        // multiplies every channel
  /// The file read and resampled once (shareMeasuredTracks, track/MeasuredTrack.h: a sweep's
  /// cases share it, immutable); empty: each MeasuredTrack reads and resamples the file itself.
  std::shared_ptr<const SampledTrack> resampled;
};

/// `random`: FRA class spectra (Hamid et al. 1983; docs/track.md "Random track").
enum class RandomChannel { Surface, CrossLevel, Alignment, Gauge };
struct RandomSpec {
  int fra_class = 0;                         // 1..6
  std::uint64_t seed = 0;
  double min_wavelength_in = 36.0;           // band of the synthesis (3 ft .. 300 ft default)
  double max_wavelength_in = 3600.0;
  double period_in = 52800.0 * 12.0;         // the realization repeats every period (10 miles)
  std::vector<RandomChannel> channels = {RandomChannel::Surface, RandomChannel::CrossLevel,
                                         RandomChannel::Alignment, RandomChannel::Gauge};
  double scale = 1.0;
};

/// `perturbation`: one isolated or repeated event on one channel.
enum class PerturbationKind { Bump, Cosines, Warp, Runoff };
enum class TrackChannel {
  Surface, CrossLevel, LeftVertical, RightVertical, Alignment, Gauge, LeftAlignment, RightAlignment
};
enum class BumpShape { Versine, HalfSine, Triangle };
struct PerturbationSpec {
  PerturbationKind kind = PerturbationKind::Bump;
  TrackChannel channel = TrackChannel::Surface;
  double amplitude_in = 0.0;                 // bump: height (negative: a dip); cosines: peak to peak;
                                             // warp: cross-level change over the base; runoff: the raise
  double at_in = 0.0;                        // where the event starts (leading axle at 0 when t = 0)
  double length_in = 0.0;                    // bump length; cosines wavelength; warp base; runoff ramp
  BumpShape shape = BumpShape::Versine;      // bump only
  int cycles = 1;                            // cosines only
};

struct TrackSpec {
  std::vector<RailJointsSpec> rail_joints;
  std::vector<MeasuredSpec> measured;
  std::vector<RandomSpec> random;
  std::vector<PerturbationSpec> perturbations;
  std::string source_file;                   // where it was read from ("" if built in code)

  /// Times (s) where the inputs jump (rail joints' input_end_s), sorted: integrator breakpoints.
  std::vector<double> breakpoints_s() const {
    std::vector<double> out;
    for (const RailJointsSpec& j : rail_joints)
      if (j.input_end_s > 0.0) out.push_back(j.input_end_s);
    std::sort(out.begin(), out.end());
    return out;
  }
  /// The wavelength of the excitation, in: the first rail-joints source's rail length
  /// (`default_rail_length_in`, the vehicle's, when it gives none), else a repeated-cosines
  /// perturbation's wavelength; 0 when the track has neither (measured, random, bumps).
  /// Divided by the speed it is the window of the summary's peak-to-peak values.
  double excitationWavelengthIn(double default_rail_length_in) const {
    if (!rail_joints.empty())
      return rail_joints.front().rail_length_in > 0.0 ? rail_joints.front().rail_length_in : default_rail_length_in;
    for (const PerturbationSpec& p : perturbations)
      if (p.kind == PerturbationKind::Cosines && p.length_in > 0.0) return p.length_in;
    return 0.0;
  }
  /// True when the inputs repeat for ever: rail joints only, all of one rail length, with no
  /// amplitude ramp, input end or cycle count (the steady state needs this).
  bool periodic() const {
    if (rail_joints.empty() || !measured.empty() || !random.empty() || !perturbations.empty()) return false;
    for (const RailJointsSpec& j : rail_joints)
      if (j.cycles != 0 || j.amplitude_ramp_in_per_s > 0.0 || j.input_end_s > 0.0 ||
          j.rail_length_in != rail_joints.front().rail_length_in)
        return false;
    return true;
  }
  bool empty() const {
    return rail_joints.empty() && measured.empty() && random.empty() && perturbations.empty();
  }
  /// True when the vertical input is the same on both rails: rail joints in phase (the
  /// bounce input) and surface bumps, cosines or run-offs only, no measured or random track;
  /// e.g. for choosing a sweep's critical metric (center-plate load instead of roll).
  bool symmetricVertical() const {
    if (empty() || !measured.empty() || !random.empty()) return false;
    for (const RailJointsSpec& j : rail_joints)
      if (j.stagger != JointStagger::InPhase) return false;
    for (const PerturbationSpec& p : perturbations)
      if (p.kind == PerturbationKind::Warp || p.channel != TrackChannel::Surface) return false;
    return true;
  }
};

}  // namespace railcar
