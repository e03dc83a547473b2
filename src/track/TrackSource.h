#pragma once
// One source of rail geometry (docs/track.md "Input model"). A track is a sum of sources;
// each adds its rail inputs V1..V8, R9..R16 and their rates to a RailInputs.
//
// Geometry of one point of track at distance s (in, along the line):
//   z_left, z_right  vertical position of each rail head, in, positive up;
//   y_left, y_right  lateral position of each rail head, in, positive toward the left (+x);
// and their slopes d/ds. Each wheel samples the track at its own position
//   s_wheel(t) = s_lead(0) + V t - x_axle,  x_axle = 0, B1, D, D + B1
// (axles behind the leading one: truck.axle_spacing_in B1, track.truck_center_distance_in D),
// and its rates are slope x V (analytic slope of the source's own function, no numerical
// differencing in the ODE). Mapping to the model's inputs (App. C-5, docs/model.md):
//   V(2a+1) = z_left, V(2a+2) = z_right  (positive raises the rail),
//   R(2a+9) = -y_left, R(2a+10) = +y_right  (positive toward the track centerline).
#include <array>
#include <memory>
#include <vector>

#include "track/RailInputs.h"

namespace railcar {

struct RailPoint {
  double z_left = 0.0, z_right = 0.0, y_left = 0.0, y_right = 0.0;                  // in
  double dz_left = 0.0, dz_right = 0.0, dy_left = 0.0, dy_right = 0.0;              // in/in
};

/// Where the car's wheels are: speed and the axles' distances behind the leading axle.
struct WheelBase {
  double speed_in_per_s = 0.0;
  std::array<double, 4> axle_behind_lead_in{};   // 0, B1, D, D + B1
  double span_in() const { return axle_behind_lead_in[3]; }
};

class TrackSource {
 public:
  virtual ~TrackSource() = default;
  /// Adds this source's inputs at time t (s) to `in` (v, v_dot, r, r_dot; not the coupler).
  virtual void addInputs(double t, RailInputs& in) const = 0;
  /// The geometry at distance s (in) on this source's own coordinate, with the leading axle at
  /// s = 0 when t = 0 (measured files: shifted so). For `railcar track generate` and checks.
  virtual RailPoint geometry(double s_in) const = 0;
  /// Appends the times in (0, t_end) where this source's inputs have a kink (their rates jump,
  /// e.g. the cusps of |sin|): integrator breakpoints (docs/numerics.md "Event location"). None
  /// by default (a smooth source, or one sampled on a grid fine against the steps).
  virtual void appendKinkTimes(double /*t_end*/, std::vector<double>& /*times*/) const {}
};

/// A source that is a pure function of distance: inputs at the wheels from geometry().
class ProfileSource : public TrackSource {
 public:
  explicit ProfileSource(const WheelBase& wheels) : wheels_(wheels) {}
  void addInputs(double t, RailInputs& in) const override;

 protected:
  const WheelBase& wheels() const { return wheels_; }

 private:
  WheelBase wheels_;
};

/// Adds the RailPoint of one wheel set (axle 0..3) to the inputs, rates = slope x speed.
void addAxleInputs(const RailPoint& p, int axle, double speed_in_per_s, RailInputs& in);

}  // namespace railcar
