#pragma once
// The 27-DOF box car of the paper built from bodies, mobilizers and force elements in
// Simbody 3.7 (docs/simbody.md): the same vehicle and scenario data as the closed-form
// engine, exact kinematics instead of the paper's linearized deflections.
//
// Bodies and mobilizers (Simbody ground: X right, Y forward, Z up, src/simbody/Frames.h):
//   car body   ground --Slider X--> --Slider Z--> --Pin yaw (Z)--> --Pin roll (Y)--> A
//              --Slider along A's longitudinal axis--> --Pin pitch (X)--> car body     6
//              (massless intermediates; the car's angles are the body-fixed Z-Y-X sequence
//              yaw, roll, pitch that the paper's kinetic energy implies)
//   bolster    A --Slider along A's vertical at the center plate--> massless
//              --Gimbal about the center pin--> bolster                             2 x 4
//              (the pin follows the car's plate laterally in A exactly; the car body slides
//              longitudinally and pitches on its plates, the bolster does not: Table 1)
//   truck      ground --Slider X--> massless --Slider Z--> massless --Gimbal--> truck 2 x 5
//   freight    Translation from ground (point mass)                               3
//   further freight elements of a load plan (scenario/FreightElements.h): one Translation
//              from ground each, coordinates after the flexible car body's          3 each
// The engine's state y = [q; qdot; dissipated energy; input work] uses the paper's
// coordinates q1..q27 (docs/model.md); setPaperState() and paperAccelerations() are the
// one place that converts between them and Simbody's q, u.
#include <array>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "model/StickSlipFriction.h"
#include "model/VehicleParameters.h"
#include "output/ChannelAssembly.h"
#include "scenario/Scenario.h"
#include "sim/Engine.h"
#include "simbody/CarBody.h"
#include "simbody/forces/BodyKinematics.h"
#include "simbody/forces/Element.h"

namespace railcar::simbody {

constexpr int kN = 27;

class Gravity;   // forces/Gravity.h
class StickSlipWedge;   // forces/StickSlipWedge.h

struct SimbodyOptions {
  DampingModel damping;      // overrides the vehicle file's damping.model
};

class SimbodyModel : public Engine {
 public:
  SimbodyModel(const VehicleParameters& vehicle, const Scenario& scenario,
               const SimbodyOptions& options);
  SimbodyModel(const SimbodyModel&) = delete;
  SimbodyModel& operator=(const SimbodyModel&) = delete;

  std::string name() const override { return "simbody"; }
  /// 27, plus the joint coordinates of a flexible car body (docs/flexible.md).
  int numCoordinates() const override { return n_; }
  /// y = [q; qdot; dissipated; input work; Z], Z: the stick-slip wedges' states (docs/damping.md)
  int stateSize() const override { return 2 * n_ + 2 + state_.getNZ(); }
  std::vector<std::string> coordinateNames() const override;
  RailInputs railInputs(double t) const override { return inputs_->track().at(t); }
  Eigen::VectorXd staticEquilibrium(const RailInputs& inputs) override;
  Eigen::VectorXd stateAtRest(const Eigen::VectorXd& q) const override;
  void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) override;
  const std::vector<std::string>& channelNames() const override { return channel_names_; }
  void channels(double t, const Eigen::VectorXd& y, std::vector<double>& values) override;
  long evaluationCount() const override { return evaluations_; }
  Eigen::VectorXd accelerationsAt(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const RailInputs& frozen) override;
  void setForceGroupEnabled(const std::string& group, bool enabled) override;
  /// The switching elements' deflections (model/SwitchingElements.h), from the last derivative()
  /// when (t, y) is its point (the integrator asks at its last stage), else realized anew.
  /// Then the stick-slip wedges' branch switches (StickSlipLaw::witnesses), in Z order.
  int numWitnesses() const override {
    return static_cast<int>(witness_deflections_.size() + StickSlipLaw::kNumWitnesses * stick_slip_wedges_.size());
  }
  int numStickSlipWitnesses() const override {
    return static_cast<int>(StickSlipLaw::kNumWitnesses * stick_slip_wedges_.size());
  }
  void witnesses(double t, const Eigen::VectorXd& y, Eigen::VectorXd& w) override;
  std::vector<double> inputKinkTimes(double t_end) const override { return inputs_->track().kinkTimes(t_end); }

  // ---- access for tests and tools
  int numMobilities() const { return matter_.getNumMobilities(); }
  int numBodies() const;   // massive bodies (6)
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  /// The working state (set by setPaperState()).
  const SimTK::State& state() const { return state_; }
  /// Sets the working state from the paper's coordinates and rates at time t (not realized).
  void setPaperState(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& qd);
  /// Sets the working state's Z (the stick-slip wedges' bristle deflections, docs/damping.md)
  /// from the tail of an engine state y (entries 2n+2...; missing entries: 0).
  void setZ(const Eigen::VectorXd& y);
  /// Paper coordinates and rates of the working state (Stage::Velocity).
  void paperState(Eigen::VectorXd& q, Eigen::VectorXd& qd) const;
  /// Paper accelerations of the working state (Stage::Acceleration), given its paper rates.
  void paperAccelerations(const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::VectorXd& qdd) const;
  /// Sets (t, q, qd), realizes to Acceleration. Returns the paper accelerations.
  Eigen::VectorXd accelerations(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  /// Inputs held at `inputs` (zero rates) until unfreezeInputs().
  void freezeInputs(const RailInputs& inputs) {
    inputs_->freeze(inputs);
    invalidateEvaluations();
  }
  void unfreezeInputs() {
    inputs_->unfreeze();
    invalidateEvaluations();
  }

  /// Energies of the working state (realized to Dynamics): E (Simbody's exact kinetic
  /// energy), V = springs + gravity relative to the free-length positions.
  double kineticEnergy() const;
  double potentialEnergy() const;
  double dissipatedPower() const;
  double inputPower() const;

  const std::vector<const Element*>& elements() const { return elements_; }
  /// The car body's segments (docs/flexible.md); one segment (car_) for the rigid body.
  const CarBodyLayout& carBodyLayout() const { return layout_; }
  const SimTK::MobilizedBody& carBodySegment(int k) const { return k == 0 ? car_ : segments_.segment(k); }
  /// The deflection report named `name` from the last force evaluation (throws if unknown).
  const DeflectionReport& deflection(const std::string& name) const;
  double freeLengthGap_in() const { return gap_in_; }
  /// Whether the elements read the bodies from the one kinematics pass per evaluation
  /// (forces/BodyKinematics.h; on by default) or each from Simbody (tests compare the two).
  void shareBodyKinematics(bool on);
  double verticalWedgeDamping_lb_s_per_in() const { return c_vertical_; }

 private:
  void build(const VehicleParameters& v, const Scenario& scenario, DampingModel damping);
  /// Realizes the working state to `stage`, with the elements' shared body-kinematics pass
  /// (forces/BodyKinematics.h) at Stage::Velocity.
  void realizeState(SimTK::Stage stage);
  template <class E, class... Args>
  E* add(Args&&... args);

  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::MobilizedBody::Slider car_x_, car_z_, car_slide_;
  SimTK::MobilizedBody::Pin car_yaw_, car_roll_;
  SimTK::MobilizedBody::Pin car_;       // the car body (on its pitch pin)
  SimTK::MobilizedBody::Slider bolster_slide_[2];
  SimTK::MobilizedBody::Gimbal bolster_[2];
  SimTK::MobilizedBody::Slider truck_x_[2], truck_z_[2];
  SimTK::MobilizedBody::Gimbal truck_[2];
  SimTK::MobilizedBody::Translation freight_;
  // freight elements 2.. of the scenario's list (the first is freight_): bodies and weights
  std::vector<SimTK::MobilizedBody::Translation> freight_more_;
  std::vector<double> freight_more_weight_lb_;
  std::vector<std::string> freight_more_names_;
  bool freight_channels_ = false;       // the scenario lists freight elements: their named channels
  int nj_ = 0;                          // joint coordinates of a flexible car body (after the 27)
  int freightBase(std::size_t j) const { return kN + nj_ + 3 * static_cast<int>(j); }   // element j + 2
  SimTK::State state_;
  BodyKinematics kinematics_;   // one read of the bodies per evaluation, shared by the elements
  std::shared_ptr<InputSource> inputs_;
  std::vector<const Element*> elements_;
  std::vector<SimTK::Force> element_forces_;   // the Force handle of each element, same order
  SimTK::Force gravity_;
  Gravity* gravity_impl_ = nullptr;   // owned by forces_
  std::unordered_map<std::string, std::pair<int, int>> deflection_index_;
  std::vector<std::pair<int, int>> witness_deflections_;   // (element, deflection) of each witness
  std::vector<const StickSlipWedge*> stick_slip_wedges_;   // in element (= Z) order
  double last_derivative_t_ = 0.0;                      // the point of the last derivative()
  Eigen::VectorXd last_derivative_y_;
  Eigen::VectorXd last_derivative_qdd_;                 // its paper accelerations
  bool last_derivative_valid_ = false;                  // the state holds its realization
  bool atLastDerivative(double t, const Eigen::VectorXd& y) const;
  // the channels of the last derivative's point, kept when a channels() call at another point
  // realized the state anew (channels())
  bool channel_cache_valid_ = false;
  double channel_cache_t_ = 0.0;
  Eigen::VectorXd channel_cache_y_;
  std::vector<double> channel_cache_values_;
  /// Forgets the realization and the kept channels (the forces of a state changed).
  void invalidateEvaluations();
  /// The channels at (t, y) from the working state, realized there to Acceleration.
  void channelsOfRealizedState(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& qdd,
                               std::vector<double>& out);
  /// A body station's acceleration in ground (the state realized to Acceleration).
  SimTK::Vec3 stationAccelerationInGround(const SimTK::MobilizedBody& b, const SimTK::Vec3& station) const;
  std::vector<std::pair<int, int>> mobod_qu_index_;   // first q and u index of each mobilized body
  /// (element, deflection) of each element the standard channels read (channelElementNames()).
  struct ChannelElementSource {
    std::pair<int, int> a{0, 0}, b{0, 0};
    bool pair = false;   // the sum of a lateral spring pair a + b
  };
  std::array<ChannelElementSource, channels::kChannelElements> channel_elements_{};

  // geometry (Simbody frames)
  double carbody_cg_z_in_ = 0.0, bolster_cg_z_in_ = 0.0;
  SimTK::Vec3 plate_on_carbody_[2];     // center plate on the car body, car frame
  SimTK::Vec3 plate_on_bolster_;        // center plate on the bolster, bolster frame
  SimTK::Vec3 t5000_points_[6];         // car frame: front/rear vertical, roof, floor
  double weights_lb_[6] = {};           // car, bolster f/r, truck f/r, freight
  double travel_to_solid_in_ = 0.0;
  double gap_in_ = 0.0;
  double c_vertical_ = 0.0;
  double gravity_in_per_s2_ = 0.0;

  // flexible car body (docs/flexible.md): segments 1..N-1 hang from car_ (segment 0)
  CarBodyLayout layout_;
  CarBodySegments segments_;
  int n_ = kN;                          // coordinates: 27 + joint coordinates
  void flexibleChannels(double t, const Eigen::VectorXd& y, std::vector<double>& out);

  std::vector<std::string> channel_names_;
  long evaluations_ = 0;
};

}  // namespace railcar::simbody
