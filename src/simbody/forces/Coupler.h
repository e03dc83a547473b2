#pragma once
// Coupler input (paper KC, CC, ys in the q2 equation; section 3.5): a longitudinal spring and
// damper between the car-body CG and a point moving with the coupler displacement
// ys(t) = A sin(2 pi f t) of the scenario.
//
// Law: g = (p_cg - p_cg,free) . y - ys(t); F = KC g + CC gdot, gdot = vcg . y - ys'(t);
// V = 1/2 KC g^2, dissipated CC gdot^2, input power (F) * (-ys'). The line of action is the
// track's longitudinal axis (fixed in ground). With KC = CC = 0 (the paper's runs) it exerts
// nothing. Units: in, lb, lb/in, lb s/in. Valid: KC >= 0, CC >= 0, finite; throws railcar::Error.
#include <memory>

#include "simbody/forces/Element.h"
#include "simbody/forces/PointPair.h"

namespace railcar::simbody {

class Coupler : public Element {
 public:
  Coupler(const std::string& name, const SimTK::MobilizedBody& carbody,
          const SimTK::Vec3& cg_free_in_ground, double stiffness_lb_per_in,
          double damping_lb_s_per_in, std::shared_ptr<const InputSource> inputs)
      : Element(name), k_(stiffness_lb_per_in), c_(damping_lb_s_per_in), inputs_(std::move(inputs)) {
    requireNonNegative("coupler.stiffness_lb_per_in", k_);
    requireNonNegative("coupler.damping_lb_s_per_in", c_);
    require(inputs_ != nullptr, "coupler input source", 0, "given");
    const auto& ground = carbody.getMatterSubsystem().getGround();
    pair_ = PointPair(ground, cg_free_in_ground, carbody, SimTK::Vec3(0), ground,
                      SimTK::UnitVec3(0, 1, 0));
  }
  void setFreeConfiguration(const SimTK::State& s) override { pair_.setFreeConfiguration(s); }
  void shareKinematics(BodyKinematics* k) override { pair_.share(k); }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    const RailInputs& in = inputs_->at(s.getTime());
    const PointPair::Kinematics k = pair_.kinematics(s);
    DeflectionReport& d = slot(out, 0, name());
    d.g = k.g - in.coupler_in;
    d.g_input_rate = -in.coupler_dot_in_per_s;
    if (s.getSystemStage() >= SimTK::Stage::Velocity) d.gdot = k.gdot + d.g_input_rate;
    d.spring_force = k_ * d.g;
    d.damper_force = c_ * d.gdot;
    out.potential_energy_in_lb = 0.5 * k_ * d.g * d.g;
    out.dissipated_power_in_lb_per_s = d.damper_force * d.gdot;
    out.input_power_in_lb_per_s = (d.spring_force + d.damper_force) * d.g_input_rate;
    if (forces) pair_.apply(k, d.spring_force + d.damper_force, *forces);
  }

 private:
  double k_, c_;
  std::shared_ptr<const InputSource> inputs_;
  PointPair pair_;
};

}  // namespace railcar::simbody
