#pragma once
// Track spring with rail input (paper K21..K28 with V1..V8, energies V21..V28; K21L..K28L
// with R9..R16, V21L..V28L): the stiffness of rail and roadbed at one wheel, vertical or
// lateral, whose rail end follows the scenario's rail profile (src/scenario/TrackInput).
//
// Law: g = d . (p_wheel - p_rail,free) - g_free - w(t), with p_wheel the wheel-rail contact
// point on the truck, (+-H, +-B1/2, -R) from the truck CG (paper frame; at the rail top at
// the free length), d fixed in ground (vertical: +z; lateral: paper +x), and w the rail's
// displacement along d: vertical w = V_i (positive raises the rail); lateral, left rail
// w = -R_i, right rail w = +R_i (positive R moves the rail head toward the centerline,
// docs/model.md "Rail inputs"). F = k g, two-sided as the paper's energies (the wheel-load
// channels clip at 0), or compression-only (F = k g while g < 0, else 0: the wheel lifts),
// [choice 18]; V = 1/2 k g^2 while it acts, input power F dg/dt|inputs = -F dw/dt.
// Units: in, lb, lb/in. Valid: k >= 0, finite, input index 0..7; throws railcar::Error.
// Relation to the paper: g = z4 -+ H sin psi4 +- D sin phi4 - V_i, x4 -+ D sin alpha4 - R sin psi4
// +- R_i to first order.
#include <memory>

#include "simbody/Frames.h"
#include "simbody/forces/Element.h"
#include "simbody/forces/PointPair.h"

namespace railcar::simbody {

class TrackSpring : public Element {
 public:
  enum class Direction { Vertical, Lateral };
  enum class Rail { Left, Right };
  TrackSpring(const std::string& name, const SimTK::MobilizedBody& truck,
              const SimTK::Vec3& contact_on_truck, const SimTK::Vec3& contact_free_in_ground,
              Direction direction, Rail rail, int input_index, double stiffness_lb_per_in,
              std::shared_ptr<const InputSource> inputs, bool compression_only = false)
      : Element(name), dir_(direction), rail_(rail), index_(input_index), k_(stiffness_lb_per_in),
        compression_only_(compression_only), inputs_(std::move(inputs)) {
    requireNonNegative(direction == Direction::Vertical ? "track.vertical_stiffness_lb_per_in"
                                                        : "track.lateral_stiffness_lb_per_in",
                       k_);
    require(input_index >= 0 && input_index < 8, "rail input index", input_index, "0..7");
    require(inputs_ != nullptr, "rail input source", 0, "given");
    const SimTK::UnitVec3 d = direction == Direction::Vertical ? SimTK::UnitVec3(0, 0, 1)
                                                               : paperLateral();
    const auto& ground = truck.getMatterSubsystem().getGround();
    pair_ = PointPair(ground, contact_free_in_ground, truck, contact_on_truck, ground, d);
  }
  void setFreeConfiguration(const SimTK::State& s) override { pair_.setFreeConfiguration(s); }
  void shareKinematics(BodyKinematics* k) override { pair_.share(k); }

  /// Rail displacement along d and its rate at time t.
  void railDisplacement(double t, double& w, double& wdot) const {
    const RailInputs& in = inputs_->at(t);
    if (dir_ == Direction::Vertical) {
      w = in.v[index_];
      wdot = in.v_dot[index_];
    } else {
      const double sgn = rail_ == Rail::Left ? -1.0 : 1.0;
      w = sgn * in.r[index_];
      wdot = sgn * in.r_dot[index_];
    }
  }

 protected:
  void evaluate(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>* forces,
                ElementReport& out) const override {
    double w = 0.0, wdot = 0.0;
    railDisplacement(s.getTime(), w, wdot);
    const PointPair::Kinematics k = pair_.kinematics(s);
    DeflectionReport& d = slot(out, 0, name());
    d.g = k.g - w;
    d.g_input_rate = -wdot;
    if (s.getSystemStage() >= SimTK::Stage::Velocity) d.gdot = k.gdot - wdot;
    d.engaged = !compression_only_ || d.g < 0.0;
    if (!d.engaged) return;
    d.spring_force = k_ * d.g;
    out.potential_energy_in_lb = 0.5 * k_ * d.g * d.g;
    out.input_power_in_lb_per_s = d.spring_force * d.g_input_rate;
    if (forces) pair_.apply(k, d.spring_force, *forces);
  }

 private:
  Direction dir_;
  Rail rail_;
  int index_;
  double k_;
  bool compression_only_;
  std::shared_ptr<const InputSource> inputs_;
  PointPair pair_;
};

}  // namespace railcar::simbody
