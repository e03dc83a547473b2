#pragma once
// The interface every dynamics engine implements (closed-form model now; the
// Simbody model later), so that runs, channels and summaries are engine-agnostic.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "output/Channels.h"
#include "scenario/Scenario.h"

namespace railcar {

class Engine {
 public:
  virtual ~Engine() = default;
  virtual std::string name() const = 0;

  /// Number of generalized coordinates n (27 for the paper's model).
  virtual int numCoordinates() const = 0;

  /// Names of the n coordinates, units in the names: the paper's q1..q27, then the engine's
  /// own (a flexible car body's joint angles, docs/flexible.md).
  virtual std::vector<std::string> coordinateNames() const { return channels::coordinateNames(); }

  /// Size of the integrated state y = [q; qdot; extra], where the extra entries
  /// accumulate energy bookkeeping (dissipated energy, work of the inputs).
  virtual int stateSize() const = 0;

  /// Rail and coupler inputs the engine applies at time t.
  virtual RailInputs railInputs(double t) const = 0;

  /// Static equilibrium coordinates q (qdot = 0) with the inputs frozen at
  /// `inputs` (RailInputs{} = level track). Throws railcar::Error if it does
  /// not converge.
  virtual Eigen::VectorXd staticEquilibrium(const RailInputs& inputs) = 0;

  /// Full initial state y for coordinates q at rest (qdot = 0, extras = 0).
  virtual Eigen::VectorXd stateAtRest(const Eigen::VectorXd& q) const = 0;

  /// ydot = f(t, y). Throws railcar::Error on a non-finite result.
  virtual void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) = 0;

  /// Names of the output channels, units in every name (docs/model.md "Output channels").
  virtual const std::vector<std::string>& channelNames() const = 0;

  /// Values of the output channels at (t, y), in the order of channelNames().
  virtual void channels(double t, const Eigen::VectorXd& y, std::vector<double>& values) = 0;

  /// Number of calls to derivative() so far (cost measure for benchmarks).
  virtual long evaluationCount() const = 0;

  // ---- the acceleration audit (src/analysis/Audit.h, `railcar audit`)

  /// Generalized accelerations qdd (paper coordinates) at (q, qd) with the inputs held at
  /// `frozen` (zero rates).
  virtual Eigen::VectorXd accelerationsAt(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                          const RailInputs& frozen) = 0;

  /// Switches one force group of forceGroups() on or off (all are on after construction).
  /// Throws railcar::Error for an unknown group.
  virtual void setForceGroupEnabled(const std::string& group, bool enabled) = 0;

  // ---- event location (issue 16, docs/numerics.md "Event location")

  /// Number of witness functions: one per element whose force switches (a clearance that closes
  /// and opens, a compression-only contact that separates); 0 if the engine has none.
  virtual int numWitnesses() const { return 0; }

  /// The witnesses at (t, y): each switching element's deflection g (in), whose sign change is
  /// the switch (closed while g < 0), in a fixed order of numWitnesses() entries.
  virtual void witnesses(double /*t*/, const Eigen::VectorXd& /*y*/, Eigen::VectorXd& w) { w.resize(0); }

  /// How many of the witnesses, the last ones, are the stick-slip wedges' branch switches
  /// (StickSlipLaw::witnesses, model/StickSlipFriction.h): located only on request
  /// (IntegratorOptions::locate_stick_slip), the others whenever events are located.
  virtual int numStickSlipWitnesses() const { return 0; }

  /// Times in (0, t_end) where the engine's rail inputs have a kink (TrackInput::kinkTimes),
  /// sorted: the integrator's breakpoints when it locates events.
  virtual std::vector<double> inputKinkTimes(double /*t_end*/) const { return {}; }

};

}  // namespace railcar
