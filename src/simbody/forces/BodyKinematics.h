#pragma once
// One body-kinematics pass per evaluation, shared by all force elements (issue 16,
// docs/performance.md "Simbody engine").
//
// Every Simbody cache access (getBodyTransform, getBodyVelocity) runs a dynamic_cast in
// Debian's Simbody (built without NDEBUG); the ~60 elements made about 240 such look-ups per
// evaluation. The engine instead reads each body an element uses once, after realizing the
// state to Stage::Velocity, and the elements read the copies here. The copies are exactly
// the values Simbody returns, so the forces are bit-identical.
//
// Validity: fill() records the State it read; an element uses the copies only for that same
// State object, and the engine calls invalidate() before it changes the state (time, q, u).
// An element evaluated on any other State (tests, tools) reads Simbody itself.
#include <vector>

#include <Simbody.h>

namespace railcar::simbody {

class BodyKinematics {
 public:
  /// Marks a body as read by fill().
  void use(SimTK::MobilizedBodyIndex i) {
    if (used_.size() <= std::size_t(i)) used_.resize(std::size_t(i) + 1, false);
    used_[i] = true;
  }
  /// Reads the pose and velocity of every used body of `s` (realized to Stage::Velocity).
  void fill(const SimTK::State& s, const SimTK::SimbodyMatterSubsystem& matter) {
    if (X_.size() != used_.size()) {
      X_.resize(used_.size());
      V_.resize(used_.size());
    }
    for (std::size_t i = 0; i < used_.size(); ++i) {
      if (!used_[i]) continue;
      const SimTK::MobilizedBody& b = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(int(i)));
      X_[i] = b.getBodyTransform(s);
      V_[i] = b.getBodyVelocity(s);
    }
    state_ = &s;
  }
  void invalidate() { state_ = nullptr; }
  bool uses(SimTK::MobilizedBodyIndex i) const { return std::size_t(i) < used_.size() && used_[i]; }
  /// Whether the copies are those of `s` (and of every used body).
  bool validFor(const SimTK::State& s) const { return state_ == &s; }

  const SimTK::Transform& X(SimTK::MobilizedBodyIndex i) const { return X_[i]; }
  const SimTK::SpatialVec& V(SimTK::MobilizedBodyIndex i) const { return V_[i]; }

 private:
  std::vector<bool> used_;
  std::vector<SimTK::Transform> X_;
  std::vector<SimTK::SpatialVec> V_;
  const SimTK::State* state_ = nullptr;
};

}  // namespace railcar::simbody
