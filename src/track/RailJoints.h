#pragma once
// `rail_joints` source (App. C-5, generalized; docs/track.md "Rail joints").
//
// Each rail has joints every RL; along one rail, u = s / RL - u_stagger (rails travelled),
// the surface is S f(u) with f of JointShape (TrackSpec.h), period 1 in u. Left rail:
// u_stagger = 0; right rail: 1/2 (half staggered), 0 (in phase), offset / RL. With `cycles`
// N > 0 each rail has joints only for 0 <= u < N, smooth track elsewhere. Lateral (C-5 b):
// the left rail head moves toward the centerline by ratio x its vertical input; the right
// rail has none.
//
// In time, for the wheel of axle a on a rail (C-5): arg = omega t - phase, omega = pi V / RL,
// phase = pi x_a / RL (+ pi u_stagger on the right rail), x_a = 0, B1, D, D + B1 behind the
// leading axle, computed in exactly the paper's order (phi2 + phi3 for the fourth axle), so
// that the C-5 cases are bit-identical to the former TrackInput. The amplitude ramp and
// input end are in time, as in the listing (ACCELN 000763-000767).
//
// Throws railcar::Error for a non-positive rail length, a joint length outside (0, RL].
#include "model/VehicleParameters.h"
#include "track/TrackSource.h"
#include "track/TrackSpec.h"

namespace railcar {

class RailJoints : public TrackSource {
 public:
  RailJoints(const RailJointsSpec& spec, const VehicleParameters& vehicle, const WheelBase& wheels);
  void addInputs(double t, RailInputs& in) const override;
  RailPoint geometry(double s_in) const override;
  /// The cusps of rectified_sine and the ends of each half_cosine dip at each wheel, the end
  /// of the amplitude ramp and of the joints' cycles.
  void appendKinkTimes(double t_end, std::vector<double>& times) const override;

  double omega_rad_per_s() const { return omega_; }

 private:
  /// f(u) and df/du of the shape, zero outside the joints' cycles.
  void shape(double u, double& f, double& df_du) const;

  RailJointsSpec spec_;
  double rail_length_in_;
  double omega_;
  double right_phase_;               // pi u_stagger of the right rail
  std::array<double, 4> axle_phase_; // pi x_a / RL as C-5 forms them
  // cos and sin of each wheel's phase (left, right per axle), so that the paper's form takes one
  // sincos(omega t) per evaluation: sin(omega t - phase) = sin cos(phase) - cos sin(phase)
  std::array<double, 8> cos_phase_{}, sin_phase_{};
};

}  // namespace railcar
