#pragma once
// The law shared by the clearance contacts between two body points (side bearings,
// gibs): a clearance spring on g = clearance + (signed separation of the points along
// the pair's direction, zero at the free length). Closed while g < 0: F = k g, V =
// 1/2 k g^2; open: F = 0, V = 0; F and V are continuous at contact. Units: in, lb,
// lb/in. The derived classes choose the points, the direction and the parameter names.
#include "simbody/forces/Element.h"
#include "simbody/forces/PointPair.h"

namespace railcar::simbody {

class PointClearance : public Element {
 public:
  void setFreeConfiguration(const SimTK::State& s) override { pair_.setFreeConfiguration(s); }
  void shareKinematics(BodyKinematics* k) override { pair_.share(k); }

 protected:
  PointClearance(const std::string& name, double clearance_in, double stiffness_lb_per_in)
      : Element(name), clearance_(clearance_in), k_(stiffness_lb_per_in) {}

  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    const PointPair::Kinematics k = pair_.kinematics(s);
    DeflectionReport& d = slot(out, 0, name());
    d.g = clearance_ + k.g;
    d.gdot = k.gdot;
    d.engaged = d.g < 0.0;
    if (d.engaged) {
      d.spring_force = k_ * d.g;
      out.potential_energy_in_lb = 0.5 * k_ * d.g * d.g;
      if (forces) pair_.apply(k, d.spring_force, *forces);
    }
  }

  double clearance_, k_;
  PointPair pair_;
};

}  // namespace railcar::simbody
