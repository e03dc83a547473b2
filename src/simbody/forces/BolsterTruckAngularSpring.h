#pragma once
// Bolster/truck yaw (torsional) and pitch springs (paper KT24, KT35; KP24, KP35; VT24, VT35,
// VP24, VP35): the warp and pitch restraint between a bolster and its truck.
//
// Law: with R_TB = R_GT^T R_GB the bolster's orientation relative to the truck and
// theta = its body-fixed X-Y-Z angles, the spring acts on
//   pitch:  g = theta_X   (paper phi2 - phi4 to first order)
//   yaw:    g = -theta_Z  (paper alpha2 - alpha4 to first order; alpha = -theta_Z)
// M = k g (in*lb), V = 1/2 k g^2. The torque is exactly -dV/dg times the gradient of g
// with respect to the relative angular velocity, tau_B = -M R_GT (N^T e_c) s = -tau_T,
// where thetadot = N(theta) w_rel (Simbody's calcNForBodyXYZInParentFrame), so the
// element conserves energy for any rotation (away from theta_Y = +-90 deg).
// Units: rad, in*lb, in*lb/rad. Valid: k >= 0, finite; throws railcar::Error.
#include "simbody/forces/Element.h"

namespace railcar::simbody {

class BolsterTruckAngularSpring : public Element {
 public:
  enum class Axis { Pitch, Yaw };
  BolsterTruckAngularSpring(const std::string& name, const SimTK::MobilizedBody& bolster,
                            const SimTK::MobilizedBody& truck, Axis axis,
                            double stiffness_in_lb_per_rad)
      : Element(name), B_(bolster), T_(truck), iB_(bolster.getMobilizedBodyIndex()),
        iT_(truck.getMobilizedBodyIndex()), axis_(axis), k_(stiffness_in_lb_per_rad) {
    requireNonNegative(axis == Axis::Yaw ? "suspension.yaw_stiffness_in_lb_per_rad"
                                         : "suspension.pitch_stiffness_in_lb_per_rad",
                       k_);
  }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    const bool cached = shared_ && shared_->validFor(s);   // then realized to Velocity
    const SimTK::Rotation& R_GT = cached ? shared_->X(iT_).R() : T_.getBodyRotation(s);
    const SimTK::Rotation R_TB = ~R_GT * (cached ? shared_->X(iB_).R() : B_.getBodyRotation(s));
    const SimTK::Vec3 theta = R_TB.convertRotationToBodyFixedXYZ();
    const int c = axis_ == Axis::Pitch ? 0 : 2;
    const double sgn = axis_ == Axis::Pitch ? 1.0 : -1.0;
    const SimTK::Mat33 N = SimTK::Rotation::calcNForBodyXYZInParentFrame(theta);
    const SimTK::Vec3 n_T = sgn * (~N[c]);   // dg/dw_rel, in T
    DeflectionReport& d = slot(out, 0, name());
    d.g = sgn * theta[c];
    if (cached || s.getSystemStage() >= SimTK::Stage::Velocity) {
      const SimTK::Vec3 w_rel_T =
          cached ? ~R_GT * (shared_->V(iB_)[0] - shared_->V(iT_)[0])
                 : ~R_GT * (B_.getBodyAngularVelocity(s) - T_.getBodyAngularVelocity(s));
      d.gdot = ~n_T * w_rel_T;
    }
    d.spring_force = k_ * d.g;
    out.potential_energy_in_lb = 0.5 * k_ * d.g * d.g;
    if (forces) {
      const SimTK::Vec3 tau_B = -d.spring_force * (R_GT * n_T);
      (*forces)[iB_][0] += tau_B;   // MobilizedBody::applyBodyTorque, without its look-ups
      (*forces)[iT_][0] -= tau_B;
    }
  }

 public:
  void shareKinematics(BodyKinematics* k) override {
    shared_ = k;
    if (!k) return;
    k->use(iB_);
    k->use(iT_);
  }

 private:
  SimTK::MobilizedBody B_, T_;
  SimTK::MobilizedBodyIndex iB_, iT_;
  BodyKinematics* shared_ = nullptr;
  Axis axis_;
  double k_;
};

}  // namespace railcar::simbody
