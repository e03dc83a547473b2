#pragma once
// Base of every railcar force element in the Simbody engine (src/simbody/forces/).
//
// Each element is a SimTK::Force::Custom::Implementation that acts on one or more scalar
// deflections g (inches or radians; g > 0 is extension, the closed-form model's convention,
// docs/model.md). Besides applying its forces it reports, for the energy bookkeeping of the
// engine (docs/simbody.md "Energy"):
//   potential energy   V = sum 1/2 k g^2 (clearances only while closed), in*lb
//   dissipated power   sum F_damper gdot >= 0, in*lb/s
//   input power        sum (F_spring + F_damper) dg/dt|inputs (rail, coupler), in*lb/s
// so that  d(E + V_springs + V_gravity)/dt = input power - dissipated power.
//
// calcForce() stores its results in `last()`; the engine reads them right after realizing
// the same state to Stage::Dynamics (one System per thread, never shared).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Simbody.h>

#include "core/Error.h"
#include "scenario/Scenario.h"
#include "scenario/TrackInput.h"
#include "simbody/forces/BodyKinematics.h"

namespace railcar::simbody {

/// One scalar deflection of an element and its forces (lb, or in*lb for angular springs).
struct DeflectionReport {
  std::string name;            // e.g. "cp_front_left" (the closed-form element names)
  double g = 0.0;              // deflection (in or rad), > 0 extension; for clearances the gap
  double gdot = 0.0;           // its rate
  double g_input_rate = 0.0;   // explicit rate due to the inputs
  double spring_force = 0.0;   // k g (0 while a clearance is open)
  double damper_force = 0.0;   // c gdot or F0 tanh(gdot / v_eps)
  bool engaged = true;         // clearance closed (always true for plain springs)
};

struct ElementReport {
  std::vector<DeflectionReport> deflections;
  double potential_energy_in_lb = 0.0;
  double dissipated_power_in_lb_per_s = 0.0;
  double input_power_in_lb_per_s = 0.0;
};

/// Rail and coupler inputs at the state's time, or frozen (for the static equilibrium,
/// with zero rates). Shared by the elements of one engine; caches the last time.
class InputSource {
 public:
  explicit InputSource(TrackInput track) : track_(std::move(track)) {}
  const RailInputs& at(double t) const {
    if (frozen_) return frozen_inputs_;
    if (!valid_ || t != t_) {
      cached_ = track_.at(t);
      t_ = t;
      valid_ = true;
    }
    return cached_;
  }
  /// Holds the inputs at `in`; with `keep_rates` false (the static equilibrium) their rates
  /// are zero, with true (tests) `in`'s rates are kept.
  void freeze(const RailInputs& in, bool keep_rates = false) {
    frozen_inputs_ = in;
    if (!keep_rates) {
      frozen_inputs_.v_dot.fill(0.0);
      frozen_inputs_.r_dot.fill(0.0);
      frozen_inputs_.coupler_dot_in_per_s = 0.0;
    }
    frozen_ = true;
  }
  void unfreeze() { frozen_ = false; }
  const TrackInput& track() const { return track_; }

 private:
  TrackInput track_;
  bool frozen_ = false;
  RailInputs frozen_inputs_;
  mutable bool valid_ = false;
  mutable double t_ = 0.0;
  mutable RailInputs cached_;
};

class Element : public SimTK::Force::Custom::Implementation {
 public:
  explicit Element(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }

  /// Called once with the free-length configuration (all q = 0, Stage::Position), where
  /// every deflection is measured from.
  virtual void setFreeConfiguration(const SimTK::State&) {}

  /// Reads the bodies' poses and velocities from the engine's one pass per evaluation
  /// (BodyKinematics.h) whenever it holds the evaluated state; null: from Simbody.
  virtual void shareKinematics(BodyKinematics*) {}

  /// Results of the last calcForce().
  const ElementReport& last() const { return last_; }

  /// Everything at `state` (realized to Stage::Velocity) without applying forces.
  ElementReport report(const SimTK::State& state) const {
    ElementReport r;
    evaluate(state, nullptr, r);
    return r;
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    // reuse last_'s deflection slots: no allocation per evaluation
    last_.potential_energy_in_lb = 0.0;
    last_.dissipated_power_in_lb_per_s = 0.0;
    last_.input_power_in_lb_per_s = 0.0;
    evaluate(state, &bodyForces, last_);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    ElementReport r;
    evaluate(state, nullptr, r);
    return r.potential_energy_in_lb;
  }

 protected:
  /// Computes the deflections and forces at `state`; applies them to `bodyForces`
  /// unless it is null. Must fill `out` completely.
  virtual void evaluate(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>* bodyForces,
                        ElementReport& out) const = 0;

  /// The i-th deflection of `out`, named `name`, with its values reset (the energies and
  /// powers of `out` are reset by the caller).
  static DeflectionReport& slot(ElementReport& out, std::size_t i, const std::string& name) {
    if (out.deflections.size() <= i) out.deflections.resize(i + 1);
    DeflectionReport& d = out.deflections[i];
    if (d.name != name) d.name = name;
    d.g = d.gdot = d.g_input_rate = d.spring_force = d.damper_force = 0.0;
    d.engaged = true;
    return d;
  }

  /// Parameter validation: throws railcar::Error "simbody element NAME: PARAM = v: must be ...".
  void require(bool ok, const std::string& parameter, double value,
               const std::string& expected) const {
    if (!ok)
      throw Error("simbody element " + name_ + ": " + parameter + " = " + std::to_string(value) +
                  ": must be " + expected);
  }
  void requireNonNegative(const std::string& parameter, double value) const {
    require(std::isfinite(value) && value >= 0.0, parameter, value, "finite and >= 0");
  }
  void requirePositive(const std::string& parameter, double value) const {
    require(std::isfinite(value) && value > 0.0, parameter, value, "finite and > 0");
  }

 private:
  std::string name_;
  mutable ElementReport last_;
};

}  // namespace railcar::simbody
