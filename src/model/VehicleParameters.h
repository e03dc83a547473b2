#pragma once
// Physical parameters of the vehicle, one struct per subsystem, units in every
// field name. Values come only from a vehicle file (models/boxcar70.yaml); the
// sources of the default numbers are cited there and in docs/model.md.
//
// Frame (docs/model.md, "Coordinates and sign conventions"): x lateral,
// positive toward the car's left rail (the side the paper's CAL calls left);
// y longitudinal, positive forward (direction of travel, front truck at +y);
// z vertical, positive up. Rotations: roll psi about y, pitch phi about x,
// yaw alpha about z, with the paper's sign conventions.
#include <string>

namespace railcar {

/// The car-body model (docs/flexible.md): the paper's rigid body, two halves joined at
/// mid-length by torsional (and optionally vertical-bending) springs, or N rigid segments.
enum class CarBodyModel { Rigid, TorsionalTwoMass, Beam };

/// Flexibility of the car body (docs/flexible.md); read and validated whatever the model,
/// used by torsional-two-mass and beam only (Simbody engine only).
struct CarBodyFlexibilityParameters {
  double mass_length_in;                     // L: the mass is uniform over this length, centred on the CG
  double torsional_rigidity_lb_in2;          // GJ of the body section
  bool vertical_bending;                     // true: vertical-bending joints too (else rigid in bending)
  double vertical_bending_rigidity_lb_in2;   // EI about the lateral axis
  double damping_ratio;                      // of the first free-body torsion / bending mode
  int segments;                              // N of the beam model (torsional-two-mass: 2)
};

struct CarBodyParameters {
  double weight_lb;                   // W1, loaded car body (App. C-4)
  double roll_inertia_lb_in_s2;       // I_y1, about the longitudinal axis (C-4)
  double pitch_inertia_lb_in_s2;      // I_x1, about the lateral axis (C-4)
  double yaw_inertia_lb_in_s2;        // I_z1, about the vertical axis (C-4)
  double cg_above_centerplate_in;     // r1 = R1 (C-4; listing R1=72.5)
  double cg_above_rail_in;            // C-4; places the Simbody bodies and the corrected variant's hc
  CarBodyModel model = CarBodyModel::Rigid;    // carbody.model
  CarBodyFlexibilityParameters flexibility{};  // carbody.flexibility
  /// Number of rigid segments of the model (1, 2 or flexibility.segments).
  int numSegments() const {
    return model == CarBodyModel::Rigid ? 1 : model == CarBodyModel::TorsionalTwoMass ? 2 : flexibility.segments;
  }
};

/// "rigid", "torsional-two-mass", "beam" (the vehicle file's keywords).
inline const char* carBodyModelName(CarBodyModel m) {
  return m == CarBodyModel::Rigid ? "rigid" : m == CarBodyModel::TorsionalTwoMass ? "torsional-two-mass" : "beam";
}

struct BolsterParameters {
  double weight_lb;                         // W2 = W3 (C-4)
  double roll_inertia_lb_in_s2;             // I_y2 (C-4)
  double pitch_inertia_lb_in_s2;            // I_x2 (C-4)
  double yaw_inertia_lb_in_s2;              // I_z2 (C-4)
  double centerplate_above_cg_in;           // r2 = r3 (C-4 R2; listing R2=R3=4.5)
  double spring_longitudinal_offset_in;     // d2 = d3 (C-4; listing D2=D3=6)
  double spring_lateral_offset_in;          // h2 = h3 (C-4; listing H2=H3=39)
};

struct TruckParameters {  // side frames + wheel sets of one truck, one rigid mass
  double weight_lb;                         // W4 = W5 (C-4)
  double roll_inertia_lb_in_s2;             // I_y4 (C-4)
  double pitch_inertia_lb_in_s2;            // I_x4 (C-4)
  double yaw_inertia_lb_in_s2;              // I_z4 (C-4)
  double spring_seat_above_cg_in;           // r4 = r5 (listing R4=9.5, R5=R4)
  double spring_longitudinal_offset_in;     // d4 = d5 (C-4; listing D4=D5=6)
  double axle_spacing_in;                   // B1 (C-4); the track springs sit at +-B1/2
  double cg_above_rail_in;                  // R (docs/model.md: derived)
  double track_spring_lateral_offset_in;    // H, arm of the vertical track springs (listing H4=H5=39)
};

/// A contact spring that can carry tension (the paper's energies) or only compression
/// (a plate that separates, a wheel that lifts): docs/model.md [choice 18].
enum class ContactLaw { TwoSided, CompressionOnly };

struct CenterPlateParameters {
  double radius_in;                 // e (C-4: 7 in; listing E=6.5; docs/model.md)
  double stiffness_lb_per_in;       // K1, K2, K7, K8: each of the 2 springs per plate
  ContactLaw contact;               // two-sided (paper) or compression-only
};

struct SideBearingParameters {
  double lateral_offset_in;         // g1 (C-4; listing G1=25)
  double static_clearance_in;       // static GAP (C-4, section 2.3: 1/4 in)
  double stiffness_lb_per_in;       // K5, K6, K11, K12
};

struct SuspensionParameters {
  double vertical_stiffness_lb_per_in;      // K13..K20, per spring, 4 per truck (C-3)
  double lateral_stiffness_lb_per_in;       // K13L..K20L, per spring (C-4)
  double travel_to_solid_in;                // TL, from free length (listing TL=3.6875)
  double bottoming_stiffness_lb_per_in;     // KBOM, one per spring group (C-4)
  double gib_clearance_in;                  // GIB (C-4; listing GIB=0.375)
  double gib_stiffness_lb_per_in;           // KGIB (listing KGIB=666000.*2)
  double yaw_stiffness_in_lb_per_rad;       // KT24 = KT35 (C-4; listing KT24=K13L*39**2)
  double pitch_stiffness_in_lb_per_rad;     // KP24 = KP35 (C-4)
};

/// viscous: C-1 equivalent viscous; coulomb: symmetric F0 tanh(v/v_eps) (SGNFUN);
/// friction_wedge: the wedge element of docs/damping.md (up/down-stroke limits from the
/// wedge geometry; stick-slip in Simbody, regularized in the closed form).
enum class DampingModel { Viscous, Coulomb, FrictionWedge };

/// constant_damped: control springs, friction independent of bolster travel;
/// variable_damped: wedges on load springs, friction proportional to spring compression.
enum class TruckType { ConstantDamped, VariableDamped };

/// "viscous", "coulomb", "friction_wedge" (the vehicle file's damping.model keywords).
inline const char* dampingName(DampingModel m) {
  return m == DampingModel::Coulomb ? "coulomb" : m == DampingModel::FrictionWedge ? "friction_wedge" : "viscous";
}
/// "constant_damped", "variable_damped" (damping.truck_type).
inline const char* truckTypeName(TruckType t) {
  return t == TruckType::VariableDamped ? "variable_damped" : "constant_damped";
}

struct DampingParameters {
  DampingModel model;                        // equivalent viscous (C-1) or Coulomb (SGNFUN)
  TruckType truck_type;                      // docs/damping.md
  /// F per damper (C-1: 1655/0.65 = 2546 lb); computed from the C-1 free body by the
  /// loader when the file says c1_free_body.
  double wedge_friction_force_lb;
  double wedge_angle_deg;                    // theta, C-1 (35 deg)
  double slope_friction_coefficient;         // mu1, shoe on bolster slope, C-1 (0.5)
  double column_friction_coefficient;        // mu2, shoe on column wear plate, C-1 (0.37)
  double wedge_spring_force_lb;              // P on one shoe, C-1 (3220 lb)
  double wedge_spring_deflection_in;         // spring deflection at which P acts (C-1 2.29 in)
  double upstroke_energy_fraction;           // section 2.7, C-1 (0.65)
  double stick_slip_stiffness_lb_per_in;     // bristle stiffness k_b (docs/damping.md)
  double stick_slip_damping_lb_s_per_in;     // bristle damping c_b (docs/damping.md)
  double stick_slip_breakaway_fraction;      // beta: elastic below beta * limit (docs/damping.md)
  double equivalent_amplitude_in;            // A in C-1 (3.0 in)
  /// f in C = 4F/(pi*omega*A): <= 0 means "the rail-joint passing frequency V/RL"
  /// of the scenario (C-1: "f approximately equal to the frequency of excitation").
  double equivalent_frequency_hz;
  double lateral_to_vertical_ratio;          // lateral dampers / vertical dampers (docs/model.md)
  double coulomb_regularization_velocity_in_per_s;  // v_eps in F*tanh(v/v_eps)
};

struct TrackParameters {
  double vertical_stiffness_lb_per_in;       // K21..K28 per wheel (C-4)
  double lateral_stiffness_lb_per_in;        // K21L..K28L per wheel (C-4; listing K21*2./3.)
  double rail_length_in;                     // RL (C-4 39 ft; listing RL=468)
  double truck_center_distance_in;           // D (C-4 39.5 ft; listing D=474); d1 = D/2
  ContactLaw wheel_contact;                  // vertical track springs: two-sided (paper) or compression-only
};

struct FreightParameters {
  double weight_lb;                          // FM1*g (C-4: 150 lb)
  double cushion_stiffness_lb_per_in;        // KF (C-4)
  double cushion_damping_lb_s_per_in;        // CF (C-4)
};

struct CouplerParameters {
  double stiffness_lb_per_in;                // KC (listing KC=0.)
  double damping_lb_s_per_in;                // CC (listing CC=0.)
};

/// Body points where subroutine T5000 reports accelerations (listing 000708-000710).
struct OutputPointParameters {
  double roof_above_cg_in;                   // XM = 61
  double floor_below_cg_in;                  // XN = 70
  double end_from_cg_in;                     // XL = 331.2
};

struct VehicleParameters {
  std::string name;
  std::string source_file;                   // file it was loaded from (for messages)
  double gravity_in_per_s2;
  CarBodyParameters carbody;
  BolsterParameters bolster;
  TruckParameters truck;
  CenterPlateParameters centerplate;
  SideBearingParameters side_bearing;
  SuspensionParameters suspension;
  DampingParameters damping;
  TrackParameters track;
  FreightParameters freight;
  CouplerParameters coupler;
  OutputPointParameters output_points;

  // Derived quantities (functions, so they can never disagree with the data).
  double carbodyMass() const { return carbody.weight_lb / gravity_in_per_s2; }
  double bolsterMass() const { return bolster.weight_lb / gravity_in_per_s2; }
  double truckMass() const { return truck.weight_lb / gravity_in_per_s2; }
  double freightMass() const { return freight.weight_lb / gravity_in_per_s2; }
  double centerplateFromCg_in() const { return 0.5 * track.truck_center_distance_in; }   // d1
  double axleHalfSpacing_in() const { return 0.5 * truck.axle_spacing_in; }              // track D
};

}  // namespace railcar
