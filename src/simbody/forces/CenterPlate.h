#pragma once
// Center plate (paper K1, K2 / K7, K8; energies V1, V2, V7, V8): the car body's center
// plate rests in the bolster's bowl; the paper models the contact as two vertical springs
// at lateral +-e (left, right) on the plate.
//
// Law: per spring, g = n . (p_car - p_bolster) - g_free along the track's vertical n (fixed in
// ground: no couple; see below), with
// p_car = (+-e, +-d1, -r1) from the car-body CG and p_bolster = (+-e, 0, +r2) from the
// bolster CG (paper frame), coincident at the free length. F = k g, two-sided as the
// paper's energies (the plate can carry tension; the channels clip the net reaction at 0),
// or compression-only (F = k g while g < 0, else 0: the plate separates), docs/model.md
// [choice 18]. V = 1/2 k g^2 while the spring acts. Units: in, lb, lb/in.
// Valid: k >= 0, e > 0, finite. Throws railcar::Error naming the element and parameter.
// Relation to the paper: g = SAA -+ e SAB +- SAI to first order (exact kinematics here).
// Why vertical and not the bowl's normal: the paper's car body slides longitudinally on its
// plates without resistance (y1 free, the bolster has no longitudinal coordinate). With the
// force along the bolster's normal, the plate's weight (51,500 lb per spring) acting at the
// slid contact point pitches the bolster, whose tilted normal then pushes the car further:
// a negative longitudinal stiffness of about 3,700 lb/in and a divergence of y1 at 2.3 1/s
// (measured) that the paper's model does not have. Vertical springs keep y1 neutral.
#include "simbody/Frames.h"
#include "simbody/forces/Element.h"
#include "simbody/forces/PointPair.h"

namespace railcar::simbody {

class CenterPlate : public Element {
 public:
  /// `plate_on_carbody` and `plate_on_bolster`: the plate center in each body's frame
  /// (Simbody axes); `left_name`/`right_name`: names of the two springs.
  CenterPlate(const std::string& name, const SimTK::MobilizedBody& carbody,
              const SimTK::Vec3& plate_on_carbody, const SimTK::MobilizedBody& bolster,
              const SimTK::Vec3& plate_on_bolster, double radius_in, double stiffness_lb_per_in,
              bool compression_only, std::string left_name, std::string right_name)
      : Element(name), k_(stiffness_lb_per_in), compression_only_(compression_only),
        names_{std::move(left_name), std::move(right_name)} {
    requirePositive("centerplate.radius_in", radius_in);
    requireNonNegative("centerplate.stiffness_lb_per_in", stiffness_lb_per_in);
    const SimTK::UnitVec3 up(0, 0, 1);
    for (int side = 0; side < 2; ++side) {
      const SimTK::Vec3 lat = fromPaper(side == 0 ? radius_in : -radius_in, 0, 0);
      springs_[side] = PointPair(bolster, plate_on_bolster + lat, carbody, plate_on_carbody + lat,
                                 bolster.getMatterSubsystem().getGround(), up);
    }
  }
  void setFreeConfiguration(const SimTK::State& s) override {
    for (auto& p : springs_) p.setFreeConfiguration(s);
  }
  void shareKinematics(BodyKinematics* k) override {
    for (auto& p : springs_) p.share(k);
  }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    for (int side = 0; side < 2; ++side) {
      const PointPair::Kinematics k = springs_[side].kinematics(s);
      DeflectionReport& d = slot(out, side, names_[side]);
      d.g = k.g;
      d.gdot = k.gdot;
      d.engaged = !compression_only_ || d.g < 0.0;
      if (!d.engaged) continue;
      d.spring_force = k_ * d.g;
      out.potential_energy_in_lb += 0.5 * k_ * d.g * d.g;
      if (forces) springs_[side].apply(k, d.spring_force, *forces);
    }
  }

 private:
  double k_;
  bool compression_only_;
  std::string names_[2];
  PointPair springs_[2];
};

}  // namespace railcar::simbody
