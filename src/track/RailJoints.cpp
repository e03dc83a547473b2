#include "track/RailJoints.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/Units.h"

namespace railcar {

RailJoints::RailJoints(const RailJointsSpec& spec, const VehicleParameters& vehicle, const WheelBase& wheels)
    : spec_(spec) {
  const double pi = units::kPi;
  rail_length_in_ = spec.rail_length_in > 0.0 ? spec.rail_length_in : vehicle.track.rail_length_in;
  RAILCAR_CHECK(rail_length_in_ > 0.0, "rail_joints", "rail_length_in must be positive");
  if (spec_.shape == JointShape::HalfCosine) {
    if (spec_.joint_length_in <= 0.0) spec_.joint_length_in = rail_length_in_;
    RAILCAR_CHECK(spec_.joint_length_in <= rail_length_in_, "rail_joints",
                  "joint_length_ft must not exceed the rail length");
  }
  const double RL = rail_length_in_;
  omega_ = pi * wheels.speed_in_per_s / RL;                        // C-5: omega = pi VEL / RL
  const double phi2 = pi * vehicle.truck.axle_spacing_in / RL;          // trailing axle
  const double phi3 = pi * vehicle.track.truck_center_distance_in / RL;  // rear truck
  const double phi5 = phi2 + phi3;
  axle_phase_ = {0.0, phi2, phi3, phi5};
  switch (spec_.stagger) {
    case JointStagger::HalfStaggered: right_phase_ = pi / 2.0; break;   // C-5 (a): phi1 = pi/2
    case JointStagger::InPhase: right_phase_ = 0.0; break;              // C-5 bounce
    case JointStagger::Offset: right_phase_ = pi * spec_.stagger_offset_in / RL; break;
  }
  for (int i = 0; i < 8; ++i) {
    const double phase = (i % 2 == 0) ? axle_phase_[i / 2] : axle_phase_[i / 2] + right_phase_;
    cos_phase_[i] = std::cos(phase);
    sin_phase_[i] = std::sin(phase);
  }
}

void RailJoints::shape(double u, double& f, double& df) const {
  f = df = 0.0;
  if (spec_.cycles > 0 && (u < 0.0 || u >= spec_.cycles)) return;
  const double pi = units::kPi;
  switch (spec_.shape) {
    case JointShape::RectifiedSine: {
      const double s = std::sin(pi * u);
      const double sgn = (s > 0.0) - (s < 0.0);
      f = std::fabs(s);
      df = pi * std::cos(pi * u) * sgn;
      break;
    }
    case JointShape::Versine: {
      const double s = std::sin(pi * u);
      f = s * s;
      df = pi * std::sin(2.0 * pi * u);
      break;
    }
    case JointShape::HalfCosine: {
      const double d = u - std::floor(u + 0.5);   // rails from the nearest joint, [-1/2, 1/2)
      const double l = spec_.joint_length_in / rail_length_in_;
      if (std::fabs(d) < 0.5 * l) {
        f = 1.0 - std::cos(pi * d / l);
        df = (pi / l) * std::sin(pi * d / l);
      } else {
        f = 1.0;
      }
      break;
    }
  }
}

void RailJoints::addInputs(double t, RailInputs& in) const {
  // right-continuous: smooth track from input_end_s on (integrators stop there)
  const bool ended = spec_.input_end_s > 0.0 && t >= spec_.input_end_s;
  if (ended || !(spec_.amplitude_in > 0.0)) return;
  // Amplitude S(t): ramp SI*t capped at S (listing ACCELN 000763-000766), or S.
  double S = spec_.amplitude_in, S_dot = 0.0;
  if (spec_.amplitude_ramp_in_per_s > 0.0 && spec_.amplitude_ramp_in_per_s * t < S) {
    S = spec_.amplitude_ramp_in_per_s * t;
    S_dot = spec_.amplitude_ramp_in_per_s;
  }
  const bool paper_form = spec_.shape == JointShape::RectifiedSine && spec_.cycles == 0;
  const double ratio = spec_.lateral_to_vertical_ratio;
  // The paper's form: one sincos(omega t) for the 8 wheels by the angle-difference identity
  // (within a few ulp of sin(omega t - phase); at a rail joint's cusp the breakpoint stages sit
  // 1e-12 s inside their side, |arg| ~ 1e-11, far above that, so each side keeps its sign).
  double sin_wt = 0.0, cos_wt = 1.0;
  if (paper_form) {
    sin_wt = std::sin(omega_ * t);
    cos_wt = std::cos(omega_ * t);
  }
  for (int i = 0; i < 8; ++i) {
    double v, v_dot;
    if (paper_form) {   // C-5: V = S |sin(omega t - phase)|
      const double s = sin_wt * cos_phase_[i] - cos_wt * sin_phase_[i];
      const double c = cos_wt * cos_phase_[i] + sin_wt * sin_phase_[i];
      const double sgn = (s > 0.0) - (s < 0.0);
      v = S * std::fabs(s);
      v_dot = S_dot * std::fabs(s) + S * omega_ * c * sgn;
    } else {
      const int axle = i / 2;
      const double phase = (i % 2 == 0) ? axle_phase_[axle] : axle_phase_[axle] + right_phase_;
      const double arg = omega_ * t - phase;
      double f, df;
      shape(arg / units::kPi, f, df);
      v = S * f;
      v_dot = S_dot * f + S * df * omega_ / units::kPi;
    }
    in.v[i] += v;
    in.v_dot[i] += v_dot;
    // C-5 (b): lateral inputs on the left rail (R9, R11, R13, R15 = ratio x V1, V3, V5, V7)
    if (i % 2 == 0 && ratio != 0.0) {
      in.r[i] += ratio * v;
      in.r_dot[i] += ratio * v_dot;
    }
  }
}

RailPoint RailJoints::geometry(double s_in) const {
  RailPoint p;
  const double S = spec_.amplitude_in;
  const double u = s_in / rail_length_in_;
  double f, df;
  shape(u, f, df);
  p.z_left = S * f;
  p.dz_left = S * df / rail_length_in_;
  shape(u - right_phase_ / units::kPi, f, df);
  p.z_right = S * f;
  p.dz_right = S * df / rail_length_in_;
  p.y_left = -spec_.lateral_to_vertical_ratio * p.z_left;    // toward the centerline
  p.dy_left = -spec_.lateral_to_vertical_ratio * p.dz_left;
  return p;
}

}  // namespace railcar

namespace railcar {

void RailJoints::appendKinkTimes(double t_end, std::vector<double>& times) const {
  if (!(spec_.amplitude_in > 0.0)) return;
  const double t_stop = spec_.input_end_s > 0.0 ? std::min(t_end, spec_.input_end_s) : t_end;
  auto add = [&](double t) {
    if (t > 0.0 && t < t_stop) times.push_back(t);
  };
  if (spec_.amplitude_ramp_in_per_s > 0.0) add(spec_.amplitude_in / spec_.amplitude_ramp_in_per_s);   // ramp ends
  // the kinks of f(u) in rails u (period 1): rectified_sine's cusps at whole u, half_cosine's dip
  // ends at whole u -+ l/2; versine is smooth (f and f' vanish at whole u)
  std::vector<double> kinks_in_u;
  if (spec_.shape == JointShape::RectifiedSine) kinks_in_u = {0.0};
  if (spec_.shape == JointShape::HalfCosine) {
    const double l = spec_.joint_length_in / rail_length_in_;
    kinks_in_u = {-0.5 * l, 0.5 * l};
  }
  if (kinks_in_u.empty() || !(omega_ > 0.0)) return;
  const double pi = units::kPi;
  for (int i = 0; i < 8; ++i) {   // each wheel: arg = omega t - phase = pi u (addInputs)
    const int axle = i / 2;
    const double phase = (i % 2 == 0) ? axle_phase_[axle] : axle_phase_[axle] + right_phase_;
    const double u_first = -phase / pi, u_last = (omega_ * t_stop - phase) / pi;
    for (double k = std::floor(u_first) - 1.0; k <= u_last + 1.0; k += 1.0)
      for (double du : kinks_in_u) {
        const double u = k + du;
        if (spec_.cycles > 0 && (u < 0.0 || u > spec_.cycles)) continue;   // smooth outside the cycles
        add((pi * u + phase) / omega_);
      }
  }
}

}  // namespace railcar
