#pragma once
// Friction wedge (paper C13..C20 vertical, C13L..C20L lateral; App. C-1, SGNFUN): the
// truck's damping, acting on the same relative motion as the spring it accompanies.
//
// Law, on the rate gdot of the deflection g = d . (p_bolster - p_truck) - g_free:
//   equivalent viscous (C-1):  F = C gdot,  C = 4F0/(pi 2 pi f A) from the shared
//                              railcar::wedgeEquivalentViscous_lb_s_per_in (model/WedgeDamping.h)
//   Coulomb (SGNFUN):          F = F0 tanh(gdot / v_eps)  (the closed-form model's regularization)
// F > 0 resists extension. Dissipated power F gdot >= 0; no potential energy.
// The direction d is the truck's vertical axis (vertical wedges; the couple is applied) or
// the track's lateral axis (lateral wedges, as the lateral springs).
// Units: lb, lb s/in, in/s. Valid: C >= 0, F0 >= 0, v_eps > 0, finite; throws railcar::Error.
#include "simbody/forces/Element.h"
#include "simbody/forces/PointPair.h"

namespace railcar::simbody {

class FrictionWedge : public Element {
 public:
  enum class Law { Viscous, Coulomb };
  /// `pair` measures g (bolster point minus truck point along d).
  FrictionWedge(const std::string& name, const PointPair& pair, Law law,
                double viscous_lb_s_per_in, double coulomb_force_lb,
                double regularization_velocity_in_per_s)
      : Element(name), pair_(pair), law_(law), c_(viscous_lb_s_per_in), f0_(coulomb_force_lb),
        v_eps_(regularization_velocity_in_per_s) {
    requireNonNegative("damping coefficient C (lb s/in)", c_);
    requireNonNegative("damping.wedge_friction_force_lb", f0_);
    requirePositive("damping.coulomb_regularization_velocity_in_per_s", v_eps_);
  }
  void setFreeConfiguration(const SimTK::State& s) override { pair_.setFreeConfiguration(s); }
  void shareKinematics(BodyKinematics* k) override { pair_.share(k); }

  /// The law alone (for tests): force along g at rate gdot.
  double force(double gdot) const {
    return law_ == Law::Viscous ? c_ * gdot : f0_ * std::tanh(gdot / v_eps_);
  }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    const PointPair::Kinematics k = pair_.kinematics(s);
    DeflectionReport& d = slot(out, 0, name());
    d.g = k.g;
    d.gdot = k.gdot;
    d.damper_force = force(d.gdot);
    out.dissipated_power_in_lb_per_s = d.damper_force * d.gdot;
    if (forces) pair_.apply(k, d.damper_force, *forces);
  }

 private:
  PointPair pair_;
  Law law_;
  double c_, f0_, v_eps_;
};

}  // namespace railcar::simbody
