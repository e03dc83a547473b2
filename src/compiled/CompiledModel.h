#pragma once
// The exact compiled engine (`--engine compiled`, issue 16 section 3, docs/compiled.md): the
// Simbody model's physics (src/simbody/) at the closed form's cost. Same bodies, same
// mobilizer chain, same element points, lines of action and laws, same mass properties and
// gravity as SimbodyModel, but no multibody library at run time:
//
//   kinematics  generated (tools/derive_compiled.py -> generated/BodyKinematics.cpp): each
//               body's exact CG position, rotation, velocity Jacobians Jv, Jw over the paper's
//               coordinates and velocity-product terms Jv' qd, Jw' qd;
//   elements    the point-pair and angular-spring kinematics of src/simbody/forces/ on those
//               poses (g = d . (pB - pA) - g_free, d fixed in ground or in a body; the relative
//               X-Y-Z angles of the yaw and pitch springs) and their laws (spring, clearance,
//               compression-only contact, viscous or Coulomb wedge, cushion, rail input);
//               forces applied at the points exactly as Simbody's (couples included);
//   dynamics    Newton-Euler projected on the paper's coordinates:
//               M = sum Jv^T m Jv + Jw^T I Jw,
//               M qdd = sum Jv^T (f - m Jv' qd) + Jw^T (tau - I Jw' qd - w x I w),
//               solved by blocks (car body with bolsters 14x14, each truck's angles 3x3, the
//               rest single masses).
// The equations are Simbody's in other coordinates (the paper's, the engine's state), so the
// accelerations agree with SimbodyModel's paper accelerations to round-off
// (tests/compiled/CompiledModel_test.cpp, `railcar audit --engine compiled`).
//
// Scope: the rigid car body and the paper's one freight element (per-axis cushion allowed);
// damping viscous or Coulomb (the stick-slip friction_wedge needs bristle states, which the
// Simbody and closed-form engines have). Other cases throw railcar::Error naming the field.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "compiled/generated/BodyKinematics.h"
#include "model/VehicleParameters.h"
#include "output/ChannelAssembly.h"
#include "scenario/Scenario.h"
#include "scenario/TrackInput.h"
#include "sim/Engine.h"

namespace railcar::compiled {

constexpr int kN = generated::kNumCoordinates;   // 27
constexpr int kNB = generated::kNumBodies;       // 6
constexpr int kGround = -1;                      // "body" index of the ground
constexpr int kMaxRows = 96;                     // deflections (80 for the paper's car)

/// Two body points and a direction (src/simbody/forces/PointPair.h): g = d . (pB - pA) - g_free,
/// d = R_D d_local fixed in body D (or ground).
struct PointPair {
  int a = kGround, b = kGround, d = kGround;   // bodies (generated::kBodyNames order) or kGround
  Eigen::Vector3d pa = Eigen::Vector3d::Zero(), pb = Eigen::Vector3d::Zero();   // body frames (ground: ground point)
  Eigen::Vector3d dir = Eigen::Vector3d::UnitZ();   // in D's frame
  double g_free = 0.0;
};

/// One scalar deflection and its law (the DeflectionReport of one Simbody element's deflection).
struct Deflection {
  std::string name;            // e.g. "cp_front_left" (the engines' element names)
  int element = 0;             // index into elementNames() (force groups switch elements)
  int damper_element = -1;     // the element of the damper part if another (a wedge on its spring)
  bool angular = false;        // yaw/pitch spring: relative X-Y-Z angle of pair.b (bolster) in pair.a (truck)
  int angle_axis = 0;          // 0: pitch (theta_X), 2: yaw (-theta_Z)
  PointPair pair;
  double offset = 0.0;         // added to the separation: side-bearing gap, TL, GIB
  double k = 0.0;              // spring F = k g (lb/in, in lb/rad)
  bool switching = false;      // acts only while g < 0 (clearances, compression-only contacts)
  double c = 0.0;              // viscous F = c gdot
  double f0 = 0.0;             // Coulomb F = f0 tanh(gdot / v_eps)
  int input = -1;              // rail input: vertical v[i] (0..7), lateral r[i] (8..15), coupler 16
  double input_sign = 1.0;     // w = sign * input (lateral: left rail -1, right +1)
  int point_a = -1, point_b = -1;   // pair.a's and pair.b's point in the engine's point table
  int direction = -1;                // d's entry in the table of body-fixed directions (-1: fixed in ground)
  bool spring_on = true, damper_on = true;   // its elements' force groups (setForceGroupEnabled)
};

/// Everything computed at one (t, q, qd).
struct Evaluation {
  Eigen::Matrix<double, kN, 1> q, qd, qdd;
  std::array<double, kMaxRows> g{}, gdot{}, spring_force{};
  std::array<bool, kMaxRows> engaged{};
  double kinetic_energy_in_lb = 0.0;
  std::array<double, kNB> cg_z{};   // the bodies' CG heights (the potential energy, potentialEnergy())
  double dissipated_power_in_lb_per_s = 0.0, input_power_in_lb_per_s = 0.0;
  // the car body's acceleration state (channels): CG acceleration and angular acceleration, ground
  Eigen::Vector3d car_w = Eigen::Vector3d::Zero(), car_alpha = Eigen::Vector3d::Zero(),
                  car_a = Eigen::Vector3d::Zero();
  Eigen::Matrix3d car_R = Eigen::Matrix3d::Identity();
};

class CompiledModel : public Engine {
 public:
  CompiledModel(const VehicleParameters& vehicle, const Scenario& scenario, DampingModel damping);

  std::string name() const override { return "compiled"; }
  int numCoordinates() const override { return kN; }
  int stateSize() const override { return 2 * kN + 2; }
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
  /// The switching elements' deflections (model/SwitchingElements.h), in deflection order.
  int numWitnesses() const override { return static_cast<int>(witness_rows_.size()); }
  void witnesses(double t, const Eigen::VectorXd& y, Eigen::VectorXd& w) override;
  std::vector<double> inputKinkTimes(double t_end) const override { return track_.kinkTimes(t_end); }

  /// Full evaluation at (t, q, qd) with the scenario's inputs at t, or with `frozen` held still.
  void evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
                Evaluation& ev, const RailInputs* frozen = nullptr) const;
  /// M(q) in the paper's coordinates (tests: against Simbody's).
  Eigen::Matrix<double, kN, kN> massMatrix(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// Gravity's and the engaged springs' potential energy at an evaluation (the channels' only).
  double potentialEnergy(const Evaluation& ev) const;

  const std::vector<Deflection>& deflections() const { return rows_; }
  const std::vector<std::string>& elementNames() const { return element_names_; }
  int deflectionIndex(const std::string& name) const;   // throws for an unknown name

 private:
  struct Body {
    double mass = 0.0;
    Eigen::Vector3d inertia = Eigen::Vector3d::Zero();   // principal, about the body's X, Y, Z
    double weight_lb = 0.0, cg_z_free_in = 0.0;          // gravity's potential from the free CG height
  };
  /// Poses and velocities of the bodies (ground frame) at (q, qd).
  struct Poses {
    generated::BodyKinematics kin[kNB];
    Eigen::Matrix3d R[kNB];
    Eigen::Vector3d p[kNB], v[kNB], w[kNB];
  };
  void poses(const Eigen::Matrix<double, kN, 1>& q, const Eigen::Matrix<double, kN, 1>& qd, Poses& P) const;
  /// g and gdot of row r (without its offset and input) at the poses; arms and direction for the forces.
  struct PairKinematics {
    Eigen::Vector3d d = Eigen::Vector3d::Zero(), r = Eigen::Vector3d::Zero(), armA = Eigen::Vector3d::Zero(),
                    armB = Eigen::Vector3d::Zero();
    double g = 0.0, gdot = 0.0;
  };
  PairKinematics pairKinematics(const PointPair& pp, const Poses& P) const;
  /// One body point (or ground point) that one or more deflections measure at (the track's
  /// vertical and lateral springs share theirs, so do each spring and its lateral spring):
  /// its position and velocity are computed once per evaluation. (Summing the forces per point
  /// before the arm's cross product saved nothing and changed the sums' order.)
  struct BodyPoint {
    int body = kGround;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();   // in the body's frame (ground: the ground point)
  };
  static constexpr int kMaxPoints = 2 * kMaxRows;
  /// The points at the poses, by component (structure of arrays): position x, velocity v (if
  /// `Velocities`), arm R p from the body's CG (ground points: x the point, v and arm zero).
  struct PointKinematics {
    double x[3][kMaxPoints], v[3][kMaxPoints], arm[3][kMaxPoints];
    Eigen::Vector3d dir[kMaxRows], w_x_dir[kMaxRows];   // body-fixed directions R_D d and w_D x (R_D d)
  };
  template <bool Velocities>
  void pointKinematics(const Poses& P, PointKinematics& K) const;
  void buildPointTable();
  /// The points, grouped by body (points_begin_[b] .. points_begin_[b + 1], the ground's last, at
  /// kNB), their coordinates in the body's frame by component.
  std::vector<BodyPoint> points_;
  int points_begin_[kNB + 2] = {};
  double point_local_[3][kMaxPoints] = {};
  std::vector<BodyPoint> directions_;   // the distinct body-fixed directions (body, d in its frame)

  /// The rows as evaluate() loops over them, by kind (built from rows_ by buildPlan(), again when
  /// a force group switches). Bodies are 0..kNB-1 or kSink (the ground: its forces are dropped).
  static constexpr int kSink = kNB;
  static constexpr int kNoInput = 17;   // the input table's zero entry (0..7 v, 8..15 r, 16 coupler)
  struct RowLaw {
    double k = 0.0, c = 0.0, f0 = 0.0;
    bool switching = false, spring_on = true, damper_on = true;
  };
  /// A point pair along a ground axis, d = sign e_axis (center plates, side bearings, lateral
  /// springs, gibs, track springs, coupler): g and gdot are one component of pB - pA, vB - vA.
  struct AxisRow {
    int row = 0, axis = 0, k1 = 1, k2 = 2;   // k1, k2: the other components, (axis + 1, axis + 2) mod 3
    double sign = 1.0;
    int a = kSink, b = kSink, pa = 0, pb = 0;
    int input = kNoInput;
    double input_sign = 1.0, offset = 0.0, g_free = 0.0;
    RowLaw law;
  };
  /// A point pair along a body-fixed direction (spring groups, bottoming, freight cushion).
  struct DirectionRow {
    int row = 0, a = kSink, b = kSink, d = 0, pa = 0, pb = 0, dir = 0;
    double offset = 0.0, g_free = 0.0;
    RowLaw law;
  };
  std::vector<AxisRow> axis_rows_;
  std::vector<DirectionRow> direction_rows_;
  std::vector<int> angular_rows_;
  struct WitnessSlot {
    bool axis = true;
    int index = 0;   // into axis_rows_ or direction_rows_
  };
  std::vector<WitnessSlot> witness_slots_;
  void buildPlan();
  /// The rows' classes (input 4, switching 2, damped 1): axis_rows_ and direction_rows_ are sorted
  /// by class, class c from *_class_begin_[c] to [c + 1], evaluate() loops over each without the
  /// others' branches.
  static constexpr int kClasses = 8;
  int axis_class_begin_[kClasses + 1] = {};
  int direction_class_begin_[kClasses + 1] = {};
  /// The rail inputs by input index (kNoInput: 0), their rates zero if `frozen`.
  static void inputTable(const RailInputs& in, bool frozen, double (&w)[kNoInput + 1], double (&wdot)[kNoInput + 1]);
  void build(const VehicleParameters& v, const Scenario& scenario, DampingModel damping);
  int addElement(const std::string& name);
  Deflection& addRow(int element, const std::string& name, const PointPair& pair);

  TrackInput track_;
  generated::Geometry geometry_;
  Body bodies_[kNB];
  double gravity_in_per_s2_ = 0.0;
  double veps_ = 1.0;                  // Coulomb regularization velocity
  double travel_to_solid_in_ = 0.0;
  std::vector<std::string> element_names_;
  std::vector<char> element_on_;       // force groups (the audit)
  bool gravity_on_ = true;
  std::vector<Deflection> rows_;
  std::vector<int> witness_rows_;
  std::array<Eigen::Vector3d, 6> t5000_points_;   // car frame
  struct ChannelSource {
    int a = 0, b = -1;   // rows; b >= 0: a lateral spring pair (a + b)
  };
  std::array<ChannelSource, channels::kChannelElements> channel_rows_{};
  std::vector<std::string> channel_names_;
  bool freight_channels_ = false;
  mutable long evaluations_ = 0;
  /// The last derivative()'s evaluation and point: channels() at a step's end reuses it.
  Evaluation last_;
  double last_t_ = 0.0;
  Eigen::VectorXd last_y_;
  bool last_valid_ = false;
  bool isLastDerivativePoint(double t, const Eigen::VectorXd& y) const;
  Evaluation sample_;   // channels()' own evaluation where it cannot reuse last_ (kept: no zeroing per call)
};

}  // namespace railcar::compiled
