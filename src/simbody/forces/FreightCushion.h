#pragma once
// Freight cushion (paper KF, CF; VF and its dissipation): the packaging between the freight
// element (a point mass) and the car body, tied to the car-body point of the scenario's
// freight location (docs/model.md [choice 16]).
//
// Law: along each car-body axis a (paper lateral +x, longitudinal +y, vertical +z; fixed in the
// car body: the couple is applied), g_a = a . (p_freight - p_car) - g_free with p_car the
// attachment point; F_a = KF_a g_a + CF_a gdot_a, V = 1/2 sum KF_a g_a^2, dissipated
// sum CF_a gdot_a^2 (KF_a, CF_a per axis for a freight element of a load plan,
// scenario/FreightElements.h; the paper's one KF, CF for all three). Deflections are named
// PREFIX_lateral, PREFIX_longitudinal, PREFIX_vertical (PREFIX "freight" for the paper's element).
// Units: in, lb, lb/in, lb s/in. Valid: KF >= 0, CF >= 0, finite; throws railcar::Error.
// Relation to the paper: g = x6 - (x1 + fz sin psi1 - fy sin alpha1), ... to first order.
#include "simbody/Frames.h"
#include "simbody/forces/Element.h"
#include "simbody/forces/PointPair.h"

namespace railcar::simbody {

class FreightCushion : public Element {
 public:
  FreightCushion(const std::string& name, const SimTK::MobilizedBody& carbody,
                 const SimTK::Vec3& attachment_on_carbody, const SimTK::MobilizedBody& freight,
                 const SimTK::Vec3& stiffness_lb_per_in, const SimTK::Vec3& damping_lb_s_per_in)
      : Element(name), k_(stiffness_lb_per_in), c_(damping_lb_s_per_in) {
    for (int i = 0; i < 3; ++i) {
      requireNonNegative("freight.cushion_stiffness_lb_per_in", k_[i]);
      requireNonNegative("freight.cushion_damping_lb_s_per_in", c_[i]);
      axis_names_[i] = name + "_" + kAxis[i];
    }
    const SimTK::UnitVec3 axes[3] = {paperLateral(), SimTK::UnitVec3(0, 1, 0),
                                     SimTK::UnitVec3(0, 0, 1)};
    for (int i = 0; i < 3; ++i)
      pairs_[i] = PointPair(carbody, attachment_on_carbody, freight, SimTK::Vec3(0), carbody, axes[i]);
  }
  /// The paper's element: one KF and one CF along the three axes.
  FreightCushion(const std::string& name, const SimTK::MobilizedBody& carbody,
                 const SimTK::Vec3& attachment_on_carbody, const SimTK::MobilizedBody& freight,
                 double stiffness_lb_per_in, double damping_lb_s_per_in)
      : FreightCushion(name, carbody, attachment_on_carbody, freight, SimTK::Vec3(stiffness_lb_per_in),
                       SimTK::Vec3(damping_lb_s_per_in)) {}
  void setFreeConfiguration(const SimTK::State& s) override {
    for (auto& p : pairs_) p.setFreeConfiguration(s);
  }
  void shareKinematics(BodyKinematics* k) override {
    for (auto& p : pairs_) p.share(k);
  }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    const bool vel = s.getSystemStage() >= SimTK::Stage::Velocity;
    for (int i = 0; i < 3; ++i) {
      const PointPair::Kinematics k = pairs_[i].kinematics(s);
      DeflectionReport& d = slot(out, i, axis_names_[i]);
      d.g = k.g;
      if (vel) d.gdot = k.gdot;
      d.spring_force = k_[i] * d.g;
      d.damper_force = c_[i] * d.gdot;
      out.potential_energy_in_lb += 0.5 * k_[i] * d.g * d.g;
      out.dissipated_power_in_lb_per_s += d.damper_force * d.gdot;
      if (forces) pairs_[i].apply(k, d.spring_force + d.damper_force, *forces);
    }
  }

 private:
  static constexpr const char* kAxis[3] = {"lateral", "longitudinal", "vertical"};
  SimTK::Vec3 k_, c_;
  std::string axis_names_[3];
  PointPair pairs_[3];
};

}  // namespace railcar::simbody
