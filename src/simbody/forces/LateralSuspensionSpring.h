#pragma once
// Lateral suspension spring (paper K13L..K20L; V13L..V20L): the lateral shear stiffness of
// one spring group's springs between the bolster and a side frame.
//
// Law: g = d . (p_bolster - p_truck) - g_free with d the track's lateral direction (paper +x,
// fixed in ground: no couple), p_bolster at the bolster CG height (+-h2, +-d2, 0) and p_truck
// at the spring seat (+-h2, +-d4, r4) as the paper's SCE..SCH use them. F = k g, V = 1/2 k g^2.
// The line of action is the ground's lateral axis, not a truck-fixed one, because the
// paper's two points lie 4.9 in apart vertically (the data's heights): a truck-fixed lateral
// axis would add a spurious first-order roll coupling (4.9 in x psi4) that neither the paper
// nor a physical spring has (docs/simbody.md).
// Units: in, lb, lb/in. Valid: k >= 0, finite; throws railcar::Error.
// Relation to the paper: the two springs of a truck end share g = SCE (SCF, ...) to first order.
#include "simbody/forces/Element.h"
#include "simbody/forces/PointPair.h"

namespace railcar::simbody {

class LateralSuspensionSpring : public Element {
 public:
  LateralSuspensionSpring(const std::string& name, const PointPair& pair,
                          double stiffness_lb_per_in)
      : Element(name), pair_(pair), k_(stiffness_lb_per_in) {
    requireNonNegative("suspension.lateral_stiffness_lb_per_in", k_);
  }
  void setFreeConfiguration(const SimTK::State& s) override { pair_.setFreeConfiguration(s); }
  void shareKinematics(BodyKinematics* k) override { pair_.share(k); }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    const PointPair::Kinematics k = pair_.kinematics(s);
    DeflectionReport& d = slot(out, 0, name());
    d.g = k.g;
    d.gdot = k.gdot;
    d.spring_force = k_ * d.g;
    out.potential_energy_in_lb = 0.5 * k_ * d.g * d.g;
    if (forces) pair_.apply(k, d.spring_force, *forces);
  }

 private:
  PointPair pair_;
  double k_;
};

}  // namespace railcar::simbody
