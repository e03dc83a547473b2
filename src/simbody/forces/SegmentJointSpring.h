#pragma once
// Torsion or vertical-bending spring-damper of one joint of a flexible car body
// (docs/flexible.md): the elastic restoring moment of the body between two adjacent rigid
// segments, lumped at the joint.
//
// Geometry: the joint is one Pin mobilizer (SimbodyModel builds it, src/simbody/CarBody.h)
// whose angle q is exactly the relative rotation of the child body about the pin axis
// (the parent segment's longitudinal axis for torsion, its lateral axis for bending).
// Law: with g the deflection in the paper's sign convention,
//   torsion:  g = -q   (the rear segment's roll psi relative to the front one's; psi = -theta_Y)
//   bending:  g = +q   (the rear segment's pitch phi relative to the front one's; phi = theta_X)
//   M = k g + c gdot (in*lb), applied as the torque -M sgn(g/q) about the axis on the child
//   body and the opposite torque on the parent, so the power of the applied torques is
//   exactly -M gdot.
//   V = 1/2 k g^2 (in*lb), dissipated power c gdot^2 (in*lb/s), no input power.
// Units: rad, rad/s, in*lb/rad, in*lb*s/rad. Valid: k > 0 and c >= 0, finite; the
// constructor throws railcar::Error naming the element and parameter otherwise. Exact for
// any angle (q is the mobilizer's own coordinate).
#include "simbody/forces/Element.h"

namespace railcar::simbody {

class SegmentJointSpring : public Element {
 public:
  enum class Kind { Torsion, Bending };
  /// `pin`: the joint's Pin mobilizer (its outboard body is the child), `parent`: its
  /// inboard body; `axis_in_parent`: the pin axis in the parent's frame (unit).
  SegmentJointSpring(const std::string& name, Kind kind, const SimTK::MobilizedBody::Pin& pin,
                     const SimTK::MobilizedBody& parent, const SimTK::UnitVec3& axis_in_parent,
                     double stiffness_in_lb_per_rad, double damping_in_lb_s_per_rad)
      : Element(name), pin_(pin), parent_(parent), axis_P_(axis_in_parent),
        sign_(kind == Kind::Torsion ? -1.0 : 1.0), k_(stiffness_in_lb_per_rad),
        c_(damping_in_lb_s_per_rad) {
    requirePositive(kind == Kind::Torsion ? "torsional stiffness (in*lb/rad)" : "bending stiffness (in*lb/rad)", k_);
    requireNonNegative(kind == Kind::Torsion ? "torsional damping (in*lb*s/rad)" : "bending damping (in*lb*s/rad)", c_);
  }
  double stiffness_in_lb_per_rad() const { return k_; }
  double damping_in_lb_s_per_rad() const { return c_; }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    DeflectionReport& d = slot(out, 0, name());
    d.g = sign_ * pin_.getOneQ(s, 0);
    if (s.getSystemStage() >= SimTK::Stage::Velocity) d.gdot = sign_ * pin_.getOneU(s, 0);
    d.spring_force = k_ * d.g;
    d.damper_force = c_ * d.gdot;
    out.potential_energy_in_lb = 0.5 * k_ * d.g * d.g;
    out.dissipated_power_in_lb_per_s = d.damper_force * d.gdot;
    if (forces) {
      const SimTK::Vec3 axis_G = parent_.getBodyRotation(s) * SimTK::Vec3(axis_P_);
      const SimTK::Vec3 tau = -(d.spring_force + d.damper_force) * sign_ * axis_G;
      pin_.applyBodyTorque(s, tau, *forces);
      parent_.applyBodyTorque(s, -tau, *forces);
    }
  }

 private:
  SimTK::MobilizedBody::Pin pin_;
  SimTK::MobilizedBody parent_;
  SimTK::UnitVec3 axis_P_;
  double sign_;
  double k_, c_;
};

}  // namespace railcar::simbody
