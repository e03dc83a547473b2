#pragma once
// The paper's closed-form 27-DOF model: Lagrange's equations of the energies
// of App. A (derived by tools/derive_closedform.py), solved for the
// accelerations with Eigen at every evaluation.
//
// Element laws, all acting on a generated deflection g_e(q, u) (docs/model.md):
//   linear spring     F = k g                       V = 1/2 k g^2
//   clearance spring  F = k g   while g < 0, else 0 V = 1/2 k g^2 [g < 0]  (switches delta1..12;
//                     also compression-only center plates and wheels, a zero gap)
//   viscous damper    F = c gdot                    (C-1 equivalent viscous)
//   Coulomb damper    F = F0 tanh(gdot / v_eps)     (SGNFUN, regularized: docs/model.md)
//   friction wedge    the stick-slip bristle law with one state z per wedge (closedform/WedgeStates.h)
// and the generalized force of each element is Q = -F dg/dq.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "closedform/MassBlocks.h"
#include "closedform/WedgeStates.h"
#include "closedform/generated/PaperEquations.h"
#include "model/VehicleParameters.h"
#include "output/ChannelAssembly.h"
#include "scenario/Scenario.h"
#include "scenario/TrackInput.h"
#include "sim/Engine.h"
#include "sim/EngineSettings.h"

namespace railcar::closedform {

constexpr int kN = generated::kNumCoordinates;   // 27
constexpr int kNE = generated::kNumElements;

enum class ElementLaw { Spring, Clearance };

/// One potential/dissipative element of the paper's energies.
struct Element {
  std::string name;          // e.g. "sb_front_left"
  std::string paper_symbol;  // e.g. "K5 delta1"
  ElementLaw law;
  double stiffness_lb_per_in;    // k (lb/rad... for angular springs: in*lb/rad)
  double damping_lb_s_per_in;    // c, viscous (0: none)
  double coulomb_force_lb;       // F0, Coulomb (0: none)
};

/// Everything computed at one (t, y): forces, accelerations, energies.
struct Evaluation {
  Eigen::Matrix<double, kN, 1> q, qd, qdd;
  std::array<double, kNE> g{}, gdot{}, g_input_rate{};
  std::array<double, kNE> spring_force_lb{};   // k delta g (0 for open clearances)
  std::array<double, kNE> damper_force_lb{};   // c gdot, F0 tanh(gdot/v) or the wedges' bristle forces
  std::array<bool, kNE> engaged{};             // clearance closed (always true for springs); with the energies
  double kinetic_energy_in_lb = 0.0;
  double potential_energy_in_lb = 0.0;         // springs + bristles + gravity
  double bristle_energy_in_lb = 0.0;           // the stick-slip wedges' stored energy (part of the above)
  double dissipated_power_in_lb_per_s = 0.0;   // sum F_damper gdot >= 0
  double input_power_in_lb_per_s = 0.0;        // work rate of the rail and coupler inputs
  generated::Trigonometry trig;                // sines and cosines of the angles of q
  MassBlocks::Packed mass;                     // M(q), block by block (closedform/MassBlocks.h)
  std::array<double, WedgeStates::kWedges> zdot{};   // the stick-slip wedges' bristle rates (in/s)
};

struct ClosedFormOptions {
  DampingModel damping;       // overrides the vehicle file's damping.model
  ClosedFormVariant variant = ClosedFormVariant::Paper;
};

class ClosedFormModel : public Engine {
 public:
  ClosedFormModel(const VehicleParameters& vehicle, const Scenario& scenario,
                  const ClosedFormOptions& options);

  /// "closedform" (paper variant) or "closedform-corrected".
  std::string name() const override;
  ClosedFormVariant variant() const { return variant_; }
  int numCoordinates() const override { return kN; }
  /// y = [q; qd; dissipated; input work; z], z: the stick-slip wedges' bristle deflections
  /// (friction_wedge only; the Simbody engine's layout, closedform/WedgeStates.h)
  int stateSize() const override { return 2 * kN + 2 + wedges_.count(); }
  RailInputs railInputs(double t) const override { return track_.at(t); }
  Eigen::VectorXd staticEquilibrium(const RailInputs& inputs) override;
  Eigen::VectorXd stateAtRest(const Eigen::VectorXd& q) const override;
  void derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) override;
  const std::vector<std::string>& channelNames() const override { return channel_names_; }
  void channels(double t, const Eigen::VectorXd& y, std::vector<double>& values) override;
  long evaluationCount() const override { return evaluations_; }
  Eigen::VectorXd accelerationsAt(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const RailInputs& frozen) override;
  void setForceGroupEnabled(const std::string& group, bool enabled) override;
  /// The clearance elements' deflections (ElementLaw::Clearance, in element order), then the
  /// stick-slip wedges' branch switches (StickSlipLaw::witnesses, in state order).
  int numWitnesses() const override {
    return static_cast<int>(clearance_elements_.size()) + wedges_.numWitnesses();
  }
  int numStickSlipWitnesses() const override { return wedges_.numWitnesses(); }
  void witnesses(double t, const Eigen::VectorXd& y, Eigen::VectorXd& w) override;
  std::vector<double> inputKinkTimes(double t_end) const override { return track_.kinkTimes(t_end); }

  /// Full evaluation at (t, q, qd) with the scenario's inputs at t, or, when
  /// `frozen` is given, with those inputs held still (zero rates); z: the wedges' bristle
  /// deflections (wedges().count() of them; nullptr: all 0, unloaded); without the kinetic and
  /// potential energies (left 0) and the engaged flags (left as they were) when `energies` is
  /// false (derivative(): only the channels need them).
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& qd, Evaluation& ev,
                const RailInputs* frozen = nullptr, const double* z = nullptr,
                bool energies = true) const;

  /// Generalized forces Q(q, qd, t) (springs, dampers, gravity), without inertia.
  Eigen::Matrix<double, kN, 1> generalizedForces(const Evaluation& ev) const;

  Eigen::Matrix<double, kN, kN> massMatrix(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// The block structure the accelerations are solved with (closedform/MassBlocks.h).
  const MassBlocks& massBlocks() const { return mass_blocks_; }

  const std::vector<Element>& elements() const { return elements_; }
  const WedgeStates& wedges() const { return wedges_; }
  int elementIndex(const std::string& name) const;   // throws for an unknown name
  const generated::PaperSymbols& symbols() const { return sym_; }
  const TrackInput& trackInput() const { return track_; }
  double freeLengthGap_in() const { return sym_.GAP; }
  double verticalDampingCoefficient_lb_s_per_in() const { return vertical_c_; }

 private:
  /// The constructor proper, on the vehicle with the scenario's one freight element.
  ClosedFormModel(const VehicleParameters& vehicle_with_freight, const Scenario& scenario,
                  const ClosedFormOptions& options, int);
  bool freight_channels_ = false;   // the scenario lists its one freight element: its named channels
  void buildElements(const VehicleParameters& v, DampingModel damping, double speed_mph);

  TrackInput track_;
  ClosedFormVariant variant_;
  const generated::Equations* eq_;
  generated::PaperSymbols sym_{};
  std::vector<Element> elements_;
  std::array<double, kN> weight_on_coordinate_lb_{};   // m_i g on the z coordinates
  double coulomb_velocity_in_per_s_;
  WedgeStates wedges_;   // friction_wedge: the stick-slip wedges (none otherwise)
  /// The bristle deflections in y (nullptr without wedges); with wedges, throws for a y of the wrong size.
  const double* bristles(const Eigen::VectorXd& y) const;
  // audit masks: which parts of each element act (all, normally)
  std::array<bool, kNE> spring_on_{}, damper_on_{};
  /// The element laws as arrays, the audit's masks applied (rebuilt by setForceGroupEnabled):
  /// what evaluate()'s element loop reads, instead of the Element records with their names.
  /// (All doubles, flags as 1/0, so that the loop vectorizes.)
  struct ElementLaws {
    std::array<double, kNE> stiffness{};    // k (the potential energy counts it even when masked)
    std::array<double, kNE> spring{};       // k where the spring's force acts (spring_on_), else 0
    std::array<double, kNE> clearance{};    // 1: ElementLaw::Clearance, engaged while g < 0; 0: a spring
    std::array<double, kNE> damping{};      // c where the damper acts, else 0
    std::array<double, kNE> coulomb{};      // F0 where the damper acts, else 0
    bool any_coulomb = false;
  };
  ElementLaws laws_;
  void updateElementLaws();
  bool gravity_on_ = true;
  double vertical_c_ = 0.0;
  std::vector<std::string> channel_names_;
  std::array<int, channels::kChannelElements> channel_elements_{};
  std::vector<int> clearance_elements_;   // the witnesses' elements   // element of each channel element
  /// The block structure of M (block diagonal by body in the paper variant; the corrected
  /// variant couples the car body and the bolsters), as the generator found it.
  MassBlocks mass_blocks_;
  mutable long evaluations_ = 0;
  /// The last derivative() evaluation, at (last_t_, last_y_): the integrator asks for the
  /// channels and the witnesses where it has just evaluated the derivative (a step's end, first
  /// same as last), and gets them from it without a second evaluation.
  bool holdsEvaluationAt(double t, const Eigen::VectorXd& y) const;
  /// What only the channels need of an evaluation: the engaged flags, the kinetic and
  /// potential energies.
  void completeForChannels(Evaluation& ev) const;
  Evaluation last_;
  Evaluation scratch_;   // channels() elsewhere (e.g. mid-step), leaving last_ as it is
  double last_t_ = 0.0;
  Eigen::VectorXd last_y_;   // the whole state (q, qd, energies, bristles)
  bool last_valid_ = false;
};

}  // namespace railcar::closedform
