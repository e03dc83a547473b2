#pragma once
// Suspension spring group with bottoming (paper K13..K20, V13..V20; KBOM delta9..delta12,
// VBOM9..VBOM12): one side of a truck. Its springs are modelled, as in the paper, by two
// vertical springs at +-d (fwd, aft) of the group center, and the group goes solid after
// the travel TL from the free length.
//
// Law: each spring acts on g = n . (p_bolster - p_seat) - g_free along the truck's vertical
// axis n (fixed in the truck: the couple is applied), with p_bolster = (+-h2, +-d2, 0) from
// the bolster CG and p_seat = (+-h2, +-d4, r4) from the truck CG (paper frame; the offset
// between them lies along n). F = k g, V = 1/2 k g^2 (g < 0: compression).
// Bottoming: clearance spring on the travel left, g_b = TL + n . (c_bolster - c_seat) - g_free
// at the group centers (+-h2, 0, 0) / (+-h2, 0, r4); closed while g_b < 0: F = K_BOM g_b,
// V = 1/2 K_BOM g_b^2. Compression from the free length = TL - g_b (the channel).
// Units: in, lb, lb/in. Valid: k >= 0, K_BOM >= 0, TL > 0, finite; throws railcar::Error.
// Relation to the paper: g = SAM -+ h2 SAO +- SAQ and g_b = SAM -+ h2 SAO + TL to first order.
#include <array>

#include "simbody/Frames.h"
#include "simbody/forces/Element.h"
#include "simbody/forces/PointPair.h"

namespace railcar::simbody {

class SuspensionSpringGroup : public Element {
 public:
  struct Geometry {
    SimTK::Vec3 center_on_bolster;   // group center, bolster frame (Simbody axes)
    SimTK::Vec3 center_on_truck;     // spring seat center, truck frame (Simbody axes)
    double bolster_longitudinal_offset_in;   // d2: springs at +-d2 on the bolster
    double truck_longitudinal_offset_in;     // d4: springs at +-d4 on the truck
  };
  /// names: {fwd spring, aft spring, bottoming}.
  SuspensionSpringGroup(const std::string& name, const SimTK::MobilizedBody& bolster,
                        const SimTK::MobilizedBody& truck, const Geometry& geo,
                        double spring_stiffness_lb_per_in, double travel_to_solid_in,
                        double bottoming_stiffness_lb_per_in, std::array<std::string, 3> names)
      : Element(name), k_(spring_stiffness_lb_per_in), tl_(travel_to_solid_in),
        kbom_(bottoming_stiffness_lb_per_in), names_(std::move(names)) {
    requireNonNegative("suspension.vertical_stiffness_lb_per_in", k_);
    requirePositive("suspension.travel_to_solid_in", tl_);
    requireNonNegative("suspension.bottoming_stiffness_lb_per_in", kbom_);
    requireNonNegative("spring longitudinal offset (in)", geo.bolster_longitudinal_offset_in);
    const SimTK::UnitVec3 up(0, 0, 1);
    for (int i = 0; i < 2; ++i) {
      const double sgn = i == 0 ? 1.0 : -1.0;
      springs_[i] = PointPair(truck, geo.center_on_truck + SimTK::Vec3(0, sgn * geo.truck_longitudinal_offset_in, 0),
                              bolster, geo.center_on_bolster + SimTK::Vec3(0, sgn * geo.bolster_longitudinal_offset_in, 0),
                              truck, up);
    }
    bottom_ = PointPair(truck, geo.center_on_truck, bolster, geo.center_on_bolster, truck, up);
  }
  void setFreeConfiguration(const SimTK::State& s) override {
    for (auto& p : springs_) p.setFreeConfiguration(s);
    bottom_.setFreeConfiguration(s);
  }
  void shareKinematics(BodyKinematics* k) override {
    for (auto& p : springs_) p.share(k);
    bottom_.share(k);
  }
  double travelToSolid_in() const { return tl_; }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    for (int i = 0; i < 2; ++i) {
      const PointPair::Kinematics k = springs_[i].kinematics(s);
      DeflectionReport& d = slot(out, i, names_[i]);
      d.g = k.g;
      d.gdot = k.gdot;
      d.spring_force = k_ * d.g;
      out.potential_energy_in_lb += 0.5 * k_ * d.g * d.g;
      if (forces) springs_[i].apply(k, d.spring_force, *forces);
    }
    const PointPair::Kinematics kb = bottom_.kinematics(s);
    DeflectionReport& b = slot(out, 2, names_[2]);
    b.g = tl_ + kb.g;
    b.gdot = kb.gdot;
    b.engaged = b.g < 0.0;
    if (b.engaged) {
      b.spring_force = kbom_ * b.g;
      out.potential_energy_in_lb += 0.5 * kbom_ * b.g * b.g;
      if (forces) bottom_.apply(kb, b.spring_force, *forces);
    }
  }

 private:
  double k_, tl_, kbom_;
  std::array<std::string, 3> names_;
  PointPair springs_[2];
  PointPair bottom_;
};

}  // namespace railcar::simbody
