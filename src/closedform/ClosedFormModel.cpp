#include "closedform/ClosedFormModel.h"

#include <cmath>

#include "core/AllFinite.h"
#include "core/Error.h"
#include "core/PaperCoordinates.h"
#include "model/EquilibriumHints.h"
#include "core/Units.h"
#include "model/WedgeDamping.h"
#include "output/ChannelAssembly.h"
#include "sim/ForceGroups.h"
#include "solver/StaticEquilibrium.h"
#include "output/Channels.h"
#include "scenario/FreightElements.h"

namespace railcar::closedform {

namespace {

using namespace paper;   // X1..Z6: the paper's coordinate indices (core/PaperCoordinates.h)

bool isClearance(const std::string& name) {
  return name.rfind("sb_", 0) == 0 || name.rfind("bottom_", 0) == 0 || name.rfind("gib_", 0) == 0;
}

std::array<double, generated::kNumInputs> packInputs(const RailInputs& in, bool rates) {
  std::array<double, generated::kNumInputs> u{};
  for (int i = 0; i < 8; ++i) {
    u[i] = rates ? in.v_dot[i] : in.v[i];
    u[8 + i] = rates ? in.r_dot[i] : in.r[i];
  }
  u[16] = rates ? in.coupler_dot_in_per_s : in.coupler_in;
  return u;
}

}  // namespace

std::string ClosedFormModel::name() const {
  return variant_ == ClosedFormVariant::Corrected ? "closedform-corrected" : "closedform";
}

ClosedFormModel::ClosedFormModel(const VehicleParameters& vehicle, const Scenario& scenario,
                                 const ClosedFormOptions& options)
    : ClosedFormModel(withSingleFreightElement(vehicle, scenario, "closedform"), scenario, options, 0) {}

// v: the vehicle with the scenario's one freight element, if it lists one (scenario/FreightElements.h)
ClosedFormModel::ClosedFormModel(const VehicleParameters& v, const Scenario& scenario,
                                 const ClosedFormOptions& options, int)
    : track_(scenario, v),
      variant_(options.variant),
      eq_(options.variant == ClosedFormVariant::Corrected ? &generated::kCorrectedEquations
                                                          : &generated::kPaperEquations),
      coulomb_velocity_in_per_s_(v.damping.coulomb_regularization_velocity_in_per_s),
      channel_names_(channels::standardNames()) {
  const double g = v.gravity_in_per_s2;
  auto& s = sym_;
  s.m1 = v.carbodyMass();
  s.m2 = s.m3 = v.bolsterMass();
  s.m4 = s.m5 = v.truckMass();
  s.m6 = v.freightMass();
  s.Ix1 = v.carbody.pitch_inertia_lb_in_s2;
  s.Iy1 = v.carbody.roll_inertia_lb_in_s2;
  s.Iz1 = v.carbody.yaw_inertia_lb_in_s2;
  s.Ix2 = s.Ix3 = v.bolster.pitch_inertia_lb_in_s2;
  s.Iy2 = s.Iy3 = v.bolster.roll_inertia_lb_in_s2;
  s.Iz2 = s.Iz3 = v.bolster.yaw_inertia_lb_in_s2;
  s.Ix4 = s.Ix5 = v.truck.pitch_inertia_lb_in_s2;
  s.Iy4 = s.Iy5 = v.truck.roll_inertia_lb_in_s2;
  s.Iz4 = s.Iz5 = v.truck.yaw_inertia_lb_in_s2;
  s.r1 = v.carbody.cg_above_centerplate_in;
  s.r2 = s.r3 = v.bolster.centerplate_above_cg_in;
  s.r4 = s.r5 = v.truck.spring_seat_above_cg_in;
  s.d1 = v.centerplateFromCg_in();
  s.d2 = s.d3 = v.bolster.spring_longitudinal_offset_in;
  s.d4 = s.d5 = v.truck.spring_longitudinal_offset_in;
  s.e = v.centerplate.radius_in;
  s.g1 = v.side_bearing.lateral_offset_in;
  s.h2 = s.h3 = v.bolster.spring_lateral_offset_in;
  s.H = v.truck.track_spring_lateral_offset_in;
  s.Dax = v.axleHalfSpacing_in();
  s.R = v.truck.cg_above_rail_in;
  // The energies measure every coordinate from the free length of the springs, so the
  // side-bearing GAP they need is the static clearance plus the static compression of the
  // center-plate springs under the car body and freight, (W1 + W6) / (4 K1)
  // (docs/model.md [choice 2]; the listing's GAP=.3273273 = 0.25 + 206000/(4*666000)).
  s.GAP = v.side_bearing.static_clearance_in +
          (v.carbody.weight_lb + v.freight.weight_lb) / (4.0 * v.centerplate.stiffness_lb_per_in);
  s.GIB = v.suspension.gib_clearance_in;
  s.TL = v.suspension.travel_to_solid_in;
  s.fx = scenario.freight.lateral_in;
  s.fy = scenario.freight.longitudinal_in;
  s.fz = scenario.freight.vertical_in;
  s.XM = v.output_points.roof_above_cg_in;
  s.XN = v.output_points.floor_below_cg_in;
  s.XL = v.output_points.end_from_cg_in;
  s.hc = v.carbody.cg_above_rail_in;   // the corrected variant's exact kinematics need heights

  weight_on_coordinate_lb_.fill(0.0);
  weight_on_coordinate_lb_[Z1] = s.m1 * g;   // V_G = sum m_i g z_i (App. A)
  weight_on_coordinate_lb_[Z2] = s.m2 * g;
  weight_on_coordinate_lb_[Z3] = s.m3 * g;
  weight_on_coordinate_lb_[Z4] = s.m4 * g;
  weight_on_coordinate_lb_[Z5] = s.m5 * g;
  weight_on_coordinate_lb_[Z6] = s.m6 * g;

  buildElements(v, options.damping, scenario.speed_mph);
  if (options.damping == DampingModel::FrictionWedge)   // docs/damping.md D7
    wedges_ = WedgeStates(v, [this](const std::string& n) { return elementIndex(n); });
  freight_channels_ = !scenario.freight_elements.empty();
  for (const std::string& c : freightElementChannelNames(scenario)) channel_names_.push_back(c);
  spring_on_.fill(true);
  damper_on_.fill(true);
  updateElementLaws();
  for (int c = 0; c < channels::kChannelElements; ++c)
    channel_elements_[c] = elementIndex(channels::channelElementNames()[c]);
  mass_blocks_ = MassBlocks(eq_->num_mass_blocks, eq_->mass_block_start, eq_->mass_block_coordinates);
  for (int k = 0; k < kNE; ++k)
    if (elements_[k].law == ElementLaw::Clearance) clearance_elements_.push_back(k);
}

void ClosedFormModel::witnesses(double t, const Eigen::VectorXd& y, Eigen::VectorXd& w) {
  // the deflections alone (no forces, no solve): g(q, u(t))
  w.resize(numWitnesses());
  const int nc = static_cast<int>(clearance_elements_.size());
  if (holdsEvaluationAt(t, y)) {   // the integrator's last stage, just evaluated
    for (int i = 0; i < nc; ++i) w[i] = last_.g[clearance_elements_[i]];
    if (wedges_.count() > 0) wedges_.witnesses(bristles(y), last_.g.data(), last_.gdot.data(), w.data() + nc);
    return;
  }
  const RailInputs inputs = track_.at(t);
  const auto u = packInputs(inputs, false);
  std::array<double, kNE> g;
  generated::Trigonometry T;
  generated::trigonometry(y.data(), T);
  eq_->deflections(y.data(), u.data(), T, sym_, g.data());
  for (int i = 0; i < nc; ++i) w[i] = g[clearance_elements_[i]];
  if (wedges_.count() == 0) return;
  const auto ud = packInputs(inputs, true);   // the stick-slip witnesses need the deflection rates too
  std::array<double, kNE> gdot, g_rate;
  eq_->deflectionRates(y.data(), y.data() + kN, ud.data(), T, sym_, gdot.data(), g_rate.data());
  wedges_.witnesses(bristles(y), g.data(), gdot.data(), w.data() + nc);
}

Eigen::VectorXd ClosedFormModel::accelerationsAt(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                 const RailInputs& frozen) {
  Evaluation ev;
  evaluate(0.0, q, qd, ev, &frozen);
  return ev.qdd;
}

void ClosedFormModel::setForceGroupEnabled(const std::string& name, bool enabled) {
  const ForceGroup group = parseForceGroup(name);   // throws for an unknown name
  last_valid_ = false;   // the last evaluation had the elements as they were
  // element name prefixes of each group (sim/ForceGroups.h); springs and dampers of one
  // element can belong to different groups (the wedges damp the suspension's deflections)
  struct Part {
    const char* prefix;
    bool spring;
    bool damper;
  };
  using Parts = std::array<Part, 2>;   // unused slots have an empty prefix
  Parts parts{};
#pragma GCC diagnostic push
#pragma GCC diagnostic error "-Wswitch"   // every group has its elements here
  switch (group) {
    case ForceGroup::Gravity:
      gravity_on_ = enabled;
      return;
    case ForceGroup::CenterPlates: parts = {{{"cp_", true, true}, {"", false, false}}}; break;
    case ForceGroup::SideBearings: parts = {{{"sb_", true, true}, {"", false, false}}}; break;
    case ForceGroup::SpringGroups: parts = {{{"susp_", true, false}, {"bottom_", true, true}}}; break;
    case ForceGroup::Wedges: parts = {{{"susp_", false, true}, {"lat_", false, true}}}; break;
    case ForceGroup::LateralSprings: parts = {{{"lat_", true, false}, {"", false, false}}}; break;
    case ForceGroup::Gibs: parts = {{{"gib_", true, true}, {"", false, false}}}; break;
    case ForceGroup::TrackVertical: parts = {{{"track_", true, true}, {"", false, false}}}; break;
    case ForceGroup::TrackLateral: parts = {{{"tracklat_", true, true}, {"", false, false}}}; break;
    case ForceGroup::YawPitchSprings: parts = {{{"yaw_", true, true}, {"pitch_", true, true}}}; break;
    case ForceGroup::FreightCushion: parts = {{{"freight_", true, true}, {"", false, false}}}; break;
    case ForceGroup::Coupler: parts = {{{"coupler", true, true}, {"", false, false}}}; break;
  }
#pragma GCC diagnostic pop
  int matched = 0;
  for (int k = 0; k < kNE; ++k)
    for (const Part& p : parts)
      if (p.prefix[0] != '\0' && elements_[k].name.rfind(p.prefix, 0) == 0) {
        if (p.spring) spring_on_[k] = enabled;
        if (p.damper) damper_on_[k] = enabled;
        ++matched;
      }
  if (matched == 0)
    throw Error(std::string("closedform: force group '") + forceGroupName(group) + "' matches no element");
  updateElementLaws();
}

void ClosedFormModel::updateElementLaws() {
  laws_.any_coulomb = false;
  for (int k = 0; k < kNE; ++k) {
    const Element& e = elements_[k];
    laws_.stiffness[k] = e.stiffness_lb_per_in;
    laws_.spring[k] = spring_on_[k] ? e.stiffness_lb_per_in : 0.0;
    laws_.clearance[k] = e.law == ElementLaw::Clearance ? 1.0 : 0.0;
    laws_.damping[k] = damper_on_[k] ? e.damping_lb_s_per_in : 0.0;
    laws_.coulomb[k] = damper_on_[k] ? e.coulomb_force_lb : 0.0;
    laws_.any_coulomb = laws_.any_coulomb || laws_.coulomb[k] != 0.0;
  }
}

void ClosedFormModel::buildElements(const VehicleParameters& v, DampingModel damping,
                                    double speed_mph) {
  // Equivalent viscous coefficient of one wedge (C-1), shared by the engines.
  const auto& d = v.damping;
  const bool coulomb = damping == DampingModel::Coulomb;
  const bool wedge = damping == DampingModel::FrictionWedge;   // the bristles of WedgeStates (D7)
  const double c_eq = coulomb || wedge ? 0.0 : wedgeEquivalentViscous_lb_s_per_in(v, speed_mph);
  vertical_c_ = c_eq;
  const double c_vert = c_eq;
  const double f_vert = coulomb ? d.wedge_friction_force_lb : 0.0;

  elements_.clear();
  for (int k = 0; k < kNE; ++k) {
    Element e;
    e.name = generated::kElementNames[k];
    e.paper_symbol = generated::kElementPaperSymbols[k];
    e.law = isClearance(e.name) ? ElementLaw::Clearance : ElementLaw::Spring;
    e.damping_lb_s_per_in = 0.0;
    e.coulomb_force_lb = 0.0;
    const std::string& n = e.name;
    auto starts = [&n](const char* p) { return n.rfind(p, 0) == 0; };
    if (starts("cp_")) {
      e.stiffness_lb_per_in = v.centerplate.stiffness_lb_per_in;
      // a compression-only plate is a clearance spring with zero gap: it separates
      if (v.centerplate.contact == ContactLaw::CompressionOnly) e.law = ElementLaw::Clearance;
    } else if (starts("sb_")) {
      e.stiffness_lb_per_in = v.side_bearing.stiffness_lb_per_in;
    } else if (starts("susp_")) {
      e.stiffness_lb_per_in = v.suspension.vertical_stiffness_lb_per_in;
      e.damping_lb_s_per_in = c_vert;        // C13..C20, one wedge per spring
      e.coulomb_force_lb = f_vert;
    } else if (starts("bottom_")) {
      e.stiffness_lb_per_in = v.suspension.bottoming_stiffness_lb_per_in;
    } else if (starts("lat_")) {
      // each lateral element is a pair of springs/dampers (one per side frame)
      e.stiffness_lb_per_in = 2.0 * v.suspension.lateral_stiffness_lb_per_in;
      e.damping_lb_s_per_in = 2.0 * d.lateral_to_vertical_ratio * c_vert;
      e.coulomb_force_lb = 2.0 * d.lateral_to_vertical_ratio * f_vert;
    } else if (starts("gib_")) {
      e.stiffness_lb_per_in = v.suspension.gib_stiffness_lb_per_in;
    } else if (starts("tracklat_")) {
      e.stiffness_lb_per_in = v.track.lateral_stiffness_lb_per_in;
    } else if (starts("track_")) {
      e.stiffness_lb_per_in = v.track.vertical_stiffness_lb_per_in;
      if (v.track.wheel_contact == ContactLaw::CompressionOnly) e.law = ElementLaw::Clearance;   // wheels lift
    } else if (starts("yaw_")) {
      e.stiffness_lb_per_in = v.suspension.yaw_stiffness_in_lb_per_rad;
    } else if (starts("pitch_")) {
      e.stiffness_lb_per_in = v.suspension.pitch_stiffness_in_lb_per_rad;
    } else if (starts("freight_")) {
      e.stiffness_lb_per_in = v.freight.cushion_stiffness_lb_per_in;
      e.damping_lb_s_per_in = v.freight.cushion_damping_lb_s_per_in;
    } else if (n == "coupler") {
      e.stiffness_lb_per_in = v.coupler.stiffness_lb_per_in;
      e.damping_lb_s_per_in = v.coupler.damping_lb_s_per_in;
    } else {
      throw Error("closedform: generated element '" + n + "' has no law (update buildElements)");
    }
    elements_.push_back(e);
  }
}

int ClosedFormModel::elementIndex(const std::string& name) const {
  for (int k = 0; k < kNE; ++k)
    if (elements_[k].name == name) return k;
  throw Error("closedform: unknown element '" + name + "'");
}

Eigen::Matrix<double, kN, kN> ClosedFormModel::massMatrix(
    const Eigen::Ref<const Eigen::VectorXd>& q) const {
  MassBlocks::Packed M;
  generated::Trigonometry T;
  generated::trigonometry(q.data(), T);
  eq_->massMatrix(q.data(), T, sym_, M.data());
  return mass_blocks_.unpack(M.data());
}

void ClosedFormModel::evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd, Evaluation& ev,
                               const RailInputs* frozen, const double* z, bool energies) const {
  ++evaluations_;
  ev.q = q.head<kN>();
  ev.qd = qd.head<kN>();
  const RailInputs inputs = frozen ? *frozen : track_.at(t);
  const auto u = packInputs(inputs, false);
  auto ud = packInputs(inputs, true);
  if (frozen) ud.fill(0.0);

  generated::Trigonometry& T = ev.trig;   // every sine and cosine of this evaluation, once
  generated::trigonometry(ev.q.data(), T);
  eq_->deflections(ev.q.data(), u.data(), T, sym_, ev.g.data());
  eq_->deflectionRates(ev.q.data(), ev.qd.data(), ud.data(), T, sym_, ev.gdot.data(), ev.g_input_rate.data());

  // The element laws over the arrays, branch-free (it vectorizes); the engaged flags are the
  // channels' (completeForChannels)
  Eigen::Matrix<double, kNE, 1> F;  // total force of each element along its deflection
  const ElementLaws& L = laws_;
  for (int k = 0; k < kNE; ++k) {
    const double gk = ev.g[k];
    const double engaged = (L.clearance[k] == 0.0) | (gk < 0.0) ? 1.0 : 0.0;   // (a product, not a branch)
    // (+ 0.0: a +0 force where a spring or damper is masked or open, as an untouched 0 was before)
    const double fs = engaged * (L.spring[k] * gk) + 0.0;
    const double fd = L.damping[k] * ev.gdot[k] + 0.0;
    ev.spring_force_lb[k] = fs;
    ev.damper_force_lb[k] = fd;
    F[k] = fs + fd;
  }
  if (L.any_coulomb)
    for (int k = 0; k < kNE; ++k)
      if (L.coulomb[k] != 0.0) {   // SGNFUN
        const double fc = L.coulomb[k] * std::tanh(ev.gdot[k] / coulomb_velocity_in_per_s_);
        ev.damper_force_lb[k] += fc;
        F[k] += fc;
      }
  using ElementVector = Eigen::Map<const Eigen::Matrix<double, kNE, 1>>;
  // d(E+V)/dt = sum (fs + fd) g_t - sum fd gdot  (docs/model.md "Energy balance")
  ev.dissipated_power_in_lb_per_s = ElementVector(ev.damper_force_lb.data()).dot(ElementVector(ev.gdot.data()));
  ev.bristle_energy_in_lb = 0.0;
  if (wedges_.count() > 0) {   // friction_wedge: the bristle forces on their elements (WedgeStates)
    static constexpr std::array<double, WedgeStates::kWedges> kUnloaded{};
    std::array<double, kNE> fw{};
    const WedgeStates::Totals w = wedges_.evaluate(z ? z : kUnloaded.data(), ev.g.data(), ev.gdot.data(),
                                                   damper_on_.data(), fw.data(), ev.zdot.data());
    for (int k = 0; k < kNE; ++k) {
      ev.damper_force_lb[k] += fw[k];
      F[k] += fw[k];
    }
    ev.bristle_energy_in_lb = w.stored_energy_in_lb;   // the bristles' (docs/damping.md D4)
    ev.dissipated_power_in_lb_per_s += w.dissipated_power_in_lb_per_s;   // (their F v - dV/dt)
  }
  ev.input_power_in_lb_per_s = F.dot(ElementVector(ev.g_input_rate.data()));

  Eigen::Matrix<double, kN, 1> Qf;   // -J^T F
  eq_->elementForces(ev.q.data(), T, sym_, F.data(), Qf.data());
  if (gravity_on_)
    for (int i = 0; i < kN; ++i) Qf[i] -= weight_on_coordinate_lb_[i];

  MassBlocks::Packed& M = ev.mass;   // block by block (closedform/MassBlocks.h)
  eq_->massMatrix(ev.q.data(), T, sym_, M.data());
  Eigen::Matrix<double, kN, 1> c;
  eq_->velocityTerms(ev.q.data(), ev.qd.data(), T, sym_, c.data());
  ev.qdd = mass_blocks_.solve(M.data(), Qf - c);

  ev.kinetic_energy_in_lb = ev.potential_energy_in_lb = 0.0;
  if (energies) completeForChannels(ev);
}

void ClosedFormModel::completeForChannels(Evaluation& ev) const {
  // (branch-free, summed by Eigen: vectorized)
  Eigen::Matrix<double, kNE, 1> spring_energy;
  for (int k = 0; k < kNE; ++k) {
    const double gk = ev.g[k];
    spring_energy[k] = ((laws_.clearance[k] == 0.0) | (gk < 0.0) ? 0.5 : 0.0) * (laws_.stiffness[k] * gk * gk);
  }
  for (int k = 0; k < kNE; ++k) ev.engaged[k] = laws_.clearance[k] == 0.0 || ev.g[k] < 0.0;
  ev.kinetic_energy_in_lb = 0.5 * mass_blocks_.quadraticForm(ev.mass.data(), ev.qd);
  // the engaged springs, the bristles, gravity
  ev.potential_energy_in_lb = spring_energy.sum() + ev.bristle_energy_in_lb +
                              Eigen::Map<const Eigen::Matrix<double, kN, 1>>(weight_on_coordinate_lb_.data()).dot(ev.q);
}

Eigen::Matrix<double, kN, 1> ClosedFormModel::generalizedForces(const Evaluation& ev) const {
  // Q = M qdd + c; recomputed from the evaluation's accelerations.
  Eigen::Matrix<double, kN, 1> c;
  eq_->velocityTerms(ev.q.data(), ev.qd.data(), ev.trig, sym_, c.data());
  return massMatrix(ev.q) * ev.qdd + c;
}

Eigen::VectorXd ClosedFormModel::stateAtRest(const Eigen::VectorXd& q) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(stateSize());
  y.head(kN) = q;
  return y;
}

const double* ClosedFormModel::bristles(const Eigen::VectorXd& y) const {
  if (wedges_.count() == 0) return nullptr;
  RAILCAR_CHECK(y.size() == stateSize(), "closedform",
                "the state has " + std::to_string(y.size()) + " entries, the engine's " + std::to_string(stateSize()) +
                    " (q, qd, 2 energies and the stick-slip wedges' bristle deflections)");
  return y.data() + 2 * kN + 2;
}

bool ClosedFormModel::holdsEvaluationAt(double t, const Eigen::VectorXd& y) const {
  // q, qd and the bristles decide the evaluation (the two energies do not)
  if (!last_valid_ || t != last_t_ || y.size() != last_y_.size()) return false;
  const int nz = wedges_.count();
  return y.head<2 * kN>() == last_y_.head<2 * kN>() && (nz == 0 || y.tail(nz) == last_y_.tail(nz));
}

void ClosedFormModel::derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
  if (!holdsEvaluationAt(t, y)) {
    last_valid_ = false;   // (until evaluate returns: it may throw)
    evaluate(t, y.head(kN), y.segment(kN, kN), last_, nullptr, bristles(y), false);   // (the energies: channels())
    last_t_ = t;
    last_y_ = y;
    last_valid_ = true;
  }
  const Evaluation& ev = last_;
  ydot.resize(stateSize());
  ydot.head(kN) = ev.qd;
  ydot.segment(kN, kN) = ev.qdd;
  ydot[2 * kN] = ev.dissipated_power_in_lb_per_s;
  ydot[2 * kN + 1] = ev.input_power_in_lb_per_s;
  for (int i = 0; i < wedges_.count(); ++i) ydot[2 * kN + 2 + i] = ev.zdot[i];
  if (!allFinite(ydot.data(), static_cast<std::size_t>(ydot.size())))
    throw Error("closedform: the state derivative is not finite at t = " + std::to_string(t) +
                " s (the run diverged)");
}

Eigen::VectorXd ClosedFormModel::staticEquilibrium(const RailInputs& inputs) {
  // Q(q) at rest with the inputs frozen: M qdd (c = 0 when qd = 0)
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kN);
  Evaluation ev;
  auto residual = [&](const Eigen::VectorXd& q) {
    evaluate(0.0, q, zero, ev, &inputs);
    return Eigen::VectorXd(massMatrix(q) * ev.qdd);
  };
  return solver::solveStaticEquilibrium(residual, kN, 1e-9 * weight_on_coordinate_lb_[Z1], "closedform", coordinateNames(), likelyParametersFor);
}

void ClosedFormModel::channels(double t, const Eigen::VectorXd& y, std::vector<double>& out) {
  // at a step's end the integrator has just evaluated the derivative there (first same as last)
  const bool reuse = holdsEvaluationAt(t, y);
  if (reuse)
    completeForChannels(last_);
  else
    evaluate(t, y.head(kN), y.segment(kN, kN), scratch_, nullptr, bristles(y));
  const Evaluation& ev = reuse ? last_ : scratch_;
  channels::ChannelInputs in;
  for (int i = 0; i < kN; ++i) in.q[i] = ev.q[i];
  for (int c = 0; c < channels::kChannelElements; ++c) {
    const int k = channel_elements_[c];
    in.elements[c] = channels::ElementState{ev.g[k], ev.spring_force_lb[k], ev.engaged[k]};
  }
  in.travel_to_solid_in = sym_.TL;
  // T5000 points: a = J qdd + (dJ/dt) qd, in the generated order (front/rear vertical,
  // front/rear roof lateral, front/rear floor lateral)
  std::array<double, generated::kNumPoints> pos;
  eq_->carbodyPoints(ev.q.data(), ev.qd.data(), ev.qdd.data(), ev.trig, sym_, pos.data(),
                     in.t5000_accel_in_per_s2.data());
  channels::assemblePaperStateChannels(in, ev.qdd.data(), ev.kinetic_energy_in_lb, ev.potential_energy_in_lb, y.data(),
                                       static_cast<std::size_t>(y.size()), freight_channels_, out);
}

}  // namespace railcar::closedform
