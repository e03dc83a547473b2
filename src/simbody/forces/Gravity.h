#pragma once
// Uniform gravity on every massive body, as Simbody's Force::UniformGravity (the same
// expression, so the same forces bit for bit), with the bodies' poses from the engine's one
// kinematics pass per evaluation (BodyKinematics.h) and the mass properties read once at
// construction instead of two Simbody cache look-ups per body per evaluation.
//
// Law: on each body B of mass m > 0 with mass center c (body frame), the force m g at c:
// bodyForces[B] += (R_GB c x m g, m g). Potential energy -sum m g . p_c (zero at the ground
// origin, as UniformGravity with zero height 0; the engine's own V_G is relative to the free
// length, SimbodyModel::potentialEnergy). Massless bodies get nothing (UniformGravity adds
// zero). Units: g in in/s^2, m in lb s^2/in, forces in lb.
// Valid: the mass properties do not change after construction (no Instance-stage changes
// of masses in this engine). Throws nothing.
#include <vector>

#include <Simbody.h>

#include "simbody/forces/BodyKinematics.h"

namespace railcar::simbody {

class Gravity : public SimTK::Force::Custom::Implementation {
 public:
  /// Reads the default mass properties of every body of `matter` (its topology realized).
  Gravity(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::Vec3& g) : matter_(matter), g_(g) {}

  /// Call after realizeTopology(): the bodies and their mass properties.
  void setBodies(BodyKinematics* shared) {
    shared_ = shared;
    bodies_.clear();
    for (SimTK::MobilizedBodyIndex i(1); i < matter_.getNumBodies(); ++i) {
      const SimTK::MassProperties& mp = matter_.getMobilizedBody(i).getBody().getDefaultRigidBodyMassProperties();
      if (mp.getMass() == 0.0) continue;
      bodies_.push_back({i, mp.getMass(), mp.getMassCenter()});
      if (shared_) shared_->use(i);
    }
  }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    const bool cached = shared_ && shared_->validFor(s);
    for (const BodyMass& b : bodies_) {
      const SimTK::Transform& X = cached ? shared_->X(b.index) : matter_.getMobilizedBody(b.index).getBodyTransform(s);
      const SimTK::Vec3 com_G = X.R() * b.com;
      const SimTK::Vec3 f = b.mass * g_;
      bodyForces[b.index] += SimTK::SpatialVec(com_G % f, f);
    }
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    double pe = 0.0;
    for (const BodyMass& b : bodies_)
      pe -= b.mass * (~g_ * matter_.getMobilizedBody(b.index).findStationLocationInGround(s, b.com));
    return pe;
  }

 private:
  struct BodyMass {
    SimTK::MobilizedBodyIndex index;
    double mass;
    SimTK::Vec3 com;
  };
  const SimTK::SimbodyMatterSubsystem& matter_;
  SimTK::Vec3 g_;
  std::vector<BodyMass> bodies_;
  BodyKinematics* shared_ = nullptr;
};

}  // namespace railcar::simbody
