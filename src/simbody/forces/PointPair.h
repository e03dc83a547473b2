#pragma once
// The kinematics shared by the force elements: the separation of two body points along
// a unit direction fixed in one body (or in ground), and the exact, energy-conserving
// application of a force along it (docs/simbody.md "Force elements").
//
//   g    = d . (pB - pA) - g_free          (in; pA on body A, pB on body B, ground frame)
//   gdot = d . (vB - vA) + (w_D x d) . (pB - pA)
// where d is fixed in body D (A, B or ground) and g_free is the value at the free-length
// configuration (all q = 0), so g = 0 there. A force F along g (F > 0: tension, pulling B
// toward A) is applied as -F d at pB, +F d at pA and, when d turns with D, the couple
// -F (d x (pB - pA)) on D; then the power of the applied forces is exactly -F gdot.
// With share(), the bodies' poses and velocities come from the engine's one kinematics pass
// per evaluation (BodyKinematics.h) instead of Simbody's cache: the same values.
#include <Simbody.h>

#include "simbody/forces/BodyKinematics.h"

namespace railcar::simbody {

class PointPair {
 public:
  /// Everything one evaluation needs (ground frame).
  struct Kinematics {
    SimTK::Vec3 d;          // direction
    SimTK::Vec3 r;          // pB - pA
    SimTK::Vec3 armA, armB; // body origin -> point, for A and B
    double g = 0.0;         // separation from the free length
    double gdot = 0.0;      // its rate (0 if the state is realized only to Position)
  };

  PointPair() = default;
  /// `d_in_D` is expressed in D's body frame (ground: in Simbody's ground frame).
  PointPair(const SimTK::MobilizedBody& A, const SimTK::Vec3& pA_in_A,
            const SimTK::MobilizedBody& B, const SimTK::Vec3& pB_in_B,
            const SimTK::MobilizedBody& D, const SimTK::UnitVec3& d_in_D)
      : A_(A), B_(B), D_(D), pA_(pA_in_A), pB_(pB_in_B), d_(d_in_D),
        iA_(A.getMobilizedBodyIndex()), iB_(B.getMobilizedBodyIndex()), iD_(D.getMobilizedBodyIndex()) {
    d_on_ = iD_ == SimTK::GroundIndex ? On::Ground
            : iD_ == iA_              ? On::A
            : iD_ == iB_              ? On::B
                                      : On::Other;
  }

  /// Reads the bodies from `k` whenever it holds the evaluated state (BodyKinematics.h).
  void share(BodyKinematics* k) {
    shared_ = k;
    if (!k) return;
    k->use(iA_);
    k->use(iB_);
    k->use(iD_);
  }

  /// Sets g_free from `state` (realized to Position), which must be the free-length
  /// configuration.
  void setFreeConfiguration(const SimTK::State& state) {
    g_free_ = 0.0;
    g_free_ = kinematics(state).g;
  }
  double freeSeparation() const { return g_free_; }

  Kinematics kinematics(const SimTK::State& s) const {
    Kinematics k;
    const bool cached = shared_ && shared_->validFor(s);   // then realized to Velocity
    const SimTK::Transform& XA = cached ? shared_->X(iA_) : A_.getBodyTransform(s);
    const SimTK::Transform& XB = cached ? shared_->X(iB_) : B_.getBodyTransform(s);
    k.armA = XA.R() * pA_;
    k.armB = XB.R() * pB_;
    k.r = (XB.p() + k.armB) - (XA.p() + k.armA);
    switch (d_on_) {
      case On::Ground: k.d = SimTK::Vec3(d_); break;
      case On::A: k.d = XA.R() * SimTK::Vec3(d_); break;
      case On::B: k.d = XB.R() * SimTK::Vec3(d_); break;
      case On::Other: k.d = (cached ? shared_->X(iD_).R() : D_.getBodyRotation(s)) * SimTK::Vec3(d_); break;
    }
    k.g = ~k.d * k.r - g_free_;
    if (cached || s.getSystemStage() >= SimTK::Stage::Velocity) {
      const SimTK::SpatialVec& VA = cached ? shared_->V(iA_) : A_.getBodyVelocity(s);
      const SimTK::SpatialVec& VB = cached ? shared_->V(iB_) : B_.getBodyVelocity(s);
      const SimTK::Vec3 dv = (VB[1] + VB[0] % k.armB) - (VA[1] + VA[0] % k.armA);
      k.gdot = ~k.d * dv;
      if (d_on_ != On::Ground) {
        const SimTK::Vec3& wD = d_on_ == On::A   ? VA[0]
                                : d_on_ == On::B ? VB[0]
                                : cached         ? shared_->V(iD_)[0]
                                                 : D_.getBodyAngularVelocity(s);
        k.gdot += ~(wD % k.d) * k.r;
      }
    }
    return k;
  }

  /// Applies a force F along g (see the header comment) for the kinematics `k` of `s`.
  void apply(const Kinematics& k, double F, SimTK::Vector_<SimTK::SpatialVec>& forces) const {
    const SimTK::Vec3 fB = -F * k.d;
    forces[iB_] += SimTK::SpatialVec(k.armB % fB, fB);
    forces[iA_] += SimTK::SpatialVec(k.armA % (-fB), -fB);
    if (d_on_ != On::Ground)
      forces[iD_][0] += -F * (k.d % k.r);
  }

  // Convenience forms (tests, tools).
  double separation(const SimTK::State& s) const { return kinematics(s).g; }
  double rate(const SimTK::State& s) const { return kinematics(s).gdot; }
  void apply(const SimTK::State& s, double F, SimTK::Vector_<SimTK::SpatialVec>& forces) const {
    apply(kinematics(s), F, forces);
  }

 private:
  enum class On { Ground, A, B, Other };
  SimTK::MobilizedBody A_, B_, D_;
  SimTK::Vec3 pA_, pB_;
  SimTK::UnitVec3 d_;
  SimTK::MobilizedBodyIndex iA_, iB_, iD_;
  On d_on_ = On::Ground;
  double g_free_ = 0.0;
  BodyKinematics* shared_ = nullptr;
};

}  // namespace railcar::simbody
