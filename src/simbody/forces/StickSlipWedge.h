#pragma once
// Stick-slip friction wedge (docs/damping.md): the truck's friction shoe between bolster and
// side frame, acting on the relative motion g of a PointPair (vertically with its spring, or
// laterally), with the elasto-plastic bristle law of model/StickSlipFriction.h:
//
//   F = k_b z + c_b zdot,   zdot = v (1 - alpha(z, v) |z| / z_ss),   z_ss = F_lim(z, g) / k_b
//   (and F = +-F_lim, the excess of z relaxing, if the limit falls under k_b |z|)
//   F_lim = up0 + up_per_in * max(-g, 0)     for z >= 0 (loaded by an upstroke, extension)
//         = down0 + down_per_in * max(-g, 0) for z < 0 (downstroke)
// (constant-damped: the slopes are 0; variable-damped: up0 = down0 = 0 and the slopes are
// kappa * P/deflection, model/WedgeDamping.h). F > 0 resists extension (pulls the bolster
// point toward the side-frame point along d).
//
// State: one Simbody Z (the bristle deflection z, in), allocated in realizeTopology on the
// force subsystem given to the constructor; its derivative is written in realizeAcceleration.
// The engine's integrated state carries it (SimbodyModel: y = [q; qdot; energies; z]).
// Energy: potential 1/2 k_b min(|z|, z_ss)^2 (in lb), dissipated power F gdot - dV/dt (in lb/s).
// Units: in, in/s, lb, lb/in, lb s/in. Valid: k_b > 0, c_b >= 0, 0 < beta < 1, limits and
// slopes >= 0, all finite; throws railcar::Error otherwise.
#include <algorithm>

#include "model/StickSlipFriction.h"
#include "simbody/forces/Element.h"
#include "simbody/forces/PointPair.h"

namespace railcar::simbody {

class StickSlipWedge : public Element {
 public:
  using Limits = StickSlipLimits;   // model/StickSlipFriction.h, shared with the closed form

  StickSlipWedge(const std::string& name, const PointPair& pair, const SimTK::Subsystem& forces,
                 const StickSlipLaw& law, const Limits& limits)
      : Element(name), pair_(pair), forces_(forces), law_(law), lim_(limits) {
    requirePositive("damping.stick_slip_stiffness_lb_per_in", law_.stiffness_lb_per_in);
    requireNonNegative("damping.stick_slip_damping_lb_s_per_in", law_.damping_lb_s_per_in);
    require(std::isfinite(law_.breakaway_fraction) && law_.breakaway_fraction > 0.0 &&
                law_.breakaway_fraction < 1.0,
            "damping.stick_slip_breakaway_fraction", law_.breakaway_fraction, "in (0, 1)");
    requireNonNegative("upstroke friction limit (lb)", lim_.up_lb);
    requireNonNegative("downstroke friction limit (lb)", lim_.down_lb);
    requireNonNegative("upstroke friction per compression (lb/in)", lim_.up_lb_per_in);
    requireNonNegative("downstroke friction per compression (lb/in)", lim_.down_lb_per_in);
  }
  void setFreeConfiguration(const SimTK::State& s) override { pair_.setFreeConfiguration(s); }
  void shareKinematics(BodyKinematics* k) override { pair_.share(k); }

  void realizeTopology(SimTK::State& s) const override {
    z_index_ = forces_.allocateZ(s, SimTK::Vector(1, 0.0));
  }
  void realizeAcceleration(const SimTK::State& s) const override {
    forces_.updZDot(s)[z_index_] = law(pair_.kinematics(s), z(s)).zdot;
  }

  /// The friction limit (lb) for the bristle deflection z (z >= 0: upstroke) at deflection g.
  double limit(double z, double g) const { return lim_.limit(z, g); }
  /// The law's branch-switch witnesses (StickSlipLaw::witnesses) at the state of the last report.
  void witnesses(const SimTK::State& s, double* w) const {
    const DeflectionReport& d = last().deflections[0];
    law_.witnesses(z(s), d.g, d.gdot, lim_, w);
  }
  double z(const SimTK::State& s) const { return forces_.getZ(s)[z_index_]; }
  SimTK::ZIndex zIndex() const { return z_index_; }
  const StickSlipLaw& law() const { return law_; }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    const PointPair::Kinematics k = pair_.kinematics(s);
    DeflectionReport& d = slot(out, 0, name());
    d.g = k.g;
    d.gdot = k.gdot;
    const StickSlipLaw::Result r = law(k, z(s));
    d.damper_force = r.force_lb;
    out.potential_energy_in_lb = r.stored_energy_in_lb;
    out.dissipated_power_in_lb_per_s = r.dissipated_power_in_lb_per_s;
    if (forces) pair_.apply(k, d.damper_force, *forces);
  }

 private:
  StickSlipLaw::Result law(const PointPair::Kinematics& k, double zz) const {
    return law_.evaluate(zz, k.g, k.gdot, lim_);
  }

  PointPair pair_;
  const SimTK::Subsystem& forces_;
  StickSlipLaw law_;
  Limits lim_;
  mutable SimTK::ZIndex z_index_;
};

}  // namespace railcar::simbody
