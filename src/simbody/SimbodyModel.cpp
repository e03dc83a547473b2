#include "simbody/SimbodyModel.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"
#include "core/PaperCoordinates.h"
#include "model/EquilibriumHints.h"
#include "core/Units.h"
#include "model/WedgeDamping.h"
#include "model/SwitchingElements.h"
#include "output/ChannelAssembly.h"
#include "output/Channels.h"
#include "scenario/FreightElements.h"
#include "sim/ForceGroups.h"
#include "simbody/Frames.h"
#include "solver/StaticEquilibrium.h"
#include "simbody/forces/BolsterTruckAngularSpring.h"
#include "simbody/forces/CenterPlate.h"
#include "simbody/forces/Coupler.h"
#include "simbody/forces/FreightCushion.h"
#include "simbody/forces/FrictionWedge.h"
#include "simbody/forces/Gravity.h"
#include "simbody/forces/StickSlipWedge.h"
#include "simbody/forces/GibClearance.h"
#include "simbody/forces/LateralSuspensionSpring.h"
#include "simbody/forces/SideBearing.h"
#include "simbody/forces/SuspensionSpringGroup.h"
#include "simbody/forces/TrackSpring.h"
#include "simbody/forces/SegmentJointSpring.h"

namespace railcar::simbody {

using namespace SimTK;

namespace {

using namespace paper;   // X1..Z6: the paper's coordinate indices (core/PaperCoordinates.h)
constexpr int bolsterBase(int i) { return Z2 + 4 * i; }   // z, psi, phi, alpha
constexpr int truckBase(int i) { return X4 + 5 * i; }     // x, z, psi, phi, alpha

const char* const kEnd[2] = {"front", "rear"};

Vec3 anglesAt(const Eigen::Ref<const Eigen::VectorXd>& v, int psi_index) {
  return anglesFromPaper(v[psi_index], v[psi_index + 1], v[psi_index + 2]);
}
void storeAngles(const Vec3& theta, Eigen::VectorXd& v, int psi_index) {
  const Vec3 p = anglesToPaper(theta);
  v[psi_index] = p[0];
  v[psi_index + 1] = p[1];
  v[psi_index + 2] = p[2];
}
Rotation rotationOf(const Vec3& theta) { return rotationFromXYZ(theta); }
Vec3 angVelOf(const Vec3& theta, const Vec3& thetadot) {   // w in parent from XYZ rates
  return Rotation::calcNInvForBodyXYZInParentFrame(theta) * thetadot;
}
Vec3 xyzDotOf(const Vec3& theta, const Vec3& w) {           // XYZ rates from w in parent
  return Rotation::calcNForBodyXYZInParentFrame(theta) * w;
}

}  // namespace

template <class E, class... Args>
E* SimbodyModel::add(Args&&... args) {
  auto* impl = new E(std::forward<Args>(args)...);
  element_forces_.push_back(Force::Custom(forces_, impl));   // the force subsystem takes ownership
  elements_.push_back(impl);
  return impl;
}

SimbodyModel::SimbodyModel(const VehicleParameters& v, const Scenario& scenario,
                           const SimbodyOptions& options)
    : matter_(system_), forces_(system_),
      inputs_(std::make_shared<InputSource>(TrackInput(scenario, v))),
      channel_names_(channels::standardNames()) {
  build(v, scenario, options.damping);
  if (layout_.numSegments() > 1) {   // the flexible car body's own channels (docs/flexible.md)
    for (const std::string& c : layout_.jointCoordinateNames()) channel_names_.push_back(c);
    channel_names_.push_back("carbody_twist_deg");
    for (int k = 0; k < layout_.numSegments(); ++k) {
      const std::string seg = "carbody_seg" + std::to_string(k) + "_";
      for (const char* c : {"lateral_in", "vertical_in", "roll_deg", "pitch_deg", "yaw_deg", "vertical_accel_g",
                            "roof_lateral_accel_g", "floor_lateral_accel_g"})
        channel_names_.push_back(seg + c);
    }
  }
  // the named channels of the scenario's freight elements (scenario/FreightElements.h)
  freight_channels_ = !scenario.freight_elements.empty();
  for (const std::string& c : freightElementChannelNames(scenario)) channel_names_.push_back(c);
}

int SimbodyModel::numBodies() const {
  int n = 0;
  for (MobilizedBodyIndex i(1); i < matter_.getNumBodies(); ++i)
    if (matter_.getMobilizedBody(i).getBody().getDefaultRigidBodyMassProperties().getMass() > 0) ++n;
  return n;
}

void SimbodyModel::build(const VehicleParameters& v, const Scenario& scenario, DampingModel damping) {
  gravity_in_per_s2_ = v.gravity_in_per_s2;
  RAILCAR_CHECK(v.gravity_in_per_s2 > 0.0, "simbody", "gravity_in_per_s2 must be > 0");
  // as Force::UniformGravity, with the shared body kinematics (forces/Gravity.h)
  gravity_impl_ = new Gravity(matter_, Vec3(0, 0, -v.gravity_in_per_s2));
  gravity_ = Force::Custom(forces_, gravity_impl_);   // the force subsystem takes ownership

  // ---- geometry: heights above the rail top at the free length (docs/simbody.md)
  const double r1 = v.carbody.cg_above_centerplate_in, r2 = v.bolster.centerplate_above_cg_in;
  const double r4 = v.truck.spring_seat_above_cg_in, R = v.truck.cg_above_rail_in;
  const double d1 = v.centerplateFromCg_in();
  carbody_cg_z_in_ = v.carbody.cg_above_rail_in;               // 98.5
  bolster_cg_z_in_ = carbody_cg_z_in_ - r1 - r2;                // 21.5
  RAILCAR_CHECK(bolster_cg_z_in_ > R, "simbody",
                "the bolster CG (car-body CG height - r1 - r2) must lie above the truck CG");
  travel_to_solid_in_ = v.suspension.travel_to_solid_in;
  // Free-length side-bearing gap: static clearance + static center-plate compression
  // (docs/model.md [choice 2], the same reading as the closed-form engine).
  // (the freight weight: every freight element's, scenario/FreightElements.h; the paper's one by default)
  const std::vector<FreightElement> freight_elements = freightElements(v, scenario);
  double freight_weight_lb = 0.0;
  for (const FreightElement& f : freight_elements) freight_weight_lb += f.weight_lb;
  gap_in_ = v.side_bearing.static_clearance_in +
            (v.carbody.weight_lb + freight_weight_lb) / (4.0 * v.centerplate.stiffness_lb_per_in);

  // ---- bodies: inertias about the Simbody axes X (lateral: pitch), Y (roll), Z (yaw)
  layout_ = railcar::simbody::carBodyLayout(v);   // docs/flexible.md; one segment when rigid
  const bool flexible = layout_.numSegments() > 1;
  nj_ = layout_.numJointCoordinates();
  n_ = kN + nj_ + 3 * static_cast<int>(freight_elements.size() - 1);
  const Body::Rigid carbody(flexible ? layout_.segments[0].massProperties() : MassProperties(v.carbodyMass(), Vec3(0),
      Inertia(v.carbody.pitch_inertia_lb_in_s2, v.carbody.roll_inertia_lb_in_s2, v.carbody.yaw_inertia_lb_in_s2)));
  const Body::Rigid bolster(MassProperties(v.bolsterMass(), Vec3(0),
      Inertia(v.bolster.pitch_inertia_lb_in_s2, v.bolster.roll_inertia_lb_in_s2, v.bolster.yaw_inertia_lb_in_s2)));
  const Body::Rigid truck(MassProperties(v.truckMass(), Vec3(0),
      Inertia(v.truck.pitch_inertia_lb_in_s2, v.truck.roll_inertia_lb_in_s2, v.truck.yaw_inertia_lb_in_s2)));
  const FreightElement& f0 = freight_elements.front();   // the paper's element, q25..q27
  const Body::Rigid freight(MassProperties(f0.weight_lb / v.gravity_in_per_s2, Vec3(0), Inertia(0)));
  weights_lb_[0] = v.carbody.weight_lb;
  weights_lb_[1] = weights_lb_[2] = v.bolster.weight_lb;
  weights_lb_[3] = weights_lb_[4] = v.truck.weight_lb;
  weights_lb_[5] = f0.weight_lb;

  const Rotation x_to_z(-Pi / 2, YAxis);   // a Slider's x axis turned onto Z
  MobilizedBody& ground = matter_.updGround();
  const Rotation z_to_y(-Pi / 2, XAxis), x_to_y(Pi / 2, ZAxis), z_to_x(Pi / 2, YAxis);
  car_x_ = MobilizedBody::Slider(ground, Transform(Vec3(0, 0, carbody_cg_z_in_)), Body::Massless(), Transform());
  car_z_ = MobilizedBody::Slider(car_x_, Transform(x_to_z), Body::Massless(), Transform(x_to_z));
  car_yaw_ = MobilizedBody::Pin(car_z_, Transform(), Body::Massless(), Transform());
  car_roll_ = MobilizedBody::Pin(car_yaw_, Transform(z_to_y), Body::Massless(), Transform(z_to_y));
  car_slide_ = MobilizedBody::Slider(car_roll_, Transform(x_to_y), Body::Massless(), Transform(x_to_y));
  car_ = MobilizedBody::Pin(car_slide_, Transform(z_to_x), carbody, Transform(z_to_x));
  if (flexible) segments_.build(matter_, car_, layout_);
  // the segment carrying each car-body point (car_ for the rigid body)
  auto carAt = [&](const Vec3& p) -> const MobilizedBody& { return carBodySegment(layout_.segmentAt(p[1])); };
  plate_on_bolster_ = Vec3(0, 0, r2);
  for (int i = 0; i < 2; ++i) {
    const double y = i == 0 ? d1 : -d1;
    plate_on_carbody_[i] = Vec3(0, y, -r1);
    bolster_slide_[i] = MobilizedBody::Slider(car_roll_, Transform(x_to_z, plate_on_carbody_[i]),
                                              Body::Massless(), Transform(x_to_z));
    bolster_[i] = MobilizedBody::Gimbal(bolster_slide_[i], Transform(), bolster, Transform(plate_on_bolster_));
    truck_x_[i] = MobilizedBody::Slider(ground, Transform(Vec3(0, y, R)), Body::Massless(), Transform());
    truck_z_[i] = MobilizedBody::Slider(truck_x_[i], Transform(x_to_z), Body::Massless(), Transform(x_to_z));
    truck_[i] = MobilizedBody::Gimbal(truck_z_[i], Transform(), truck, Transform());
  }
  const Vec3 freight_on_carbody = fromPaper(f0.location.lateral_in, f0.location.longitudinal_in,
                                            f0.location.vertical_in);
  freight_ = MobilizedBody::Translation(ground, Transform(Vec3(0, 0, carbody_cg_z_in_) + freight_on_carbody),
                                        freight, Transform());
  std::vector<Vec3> freight_more_on_carbody;
  for (std::size_t j = 1; j < freight_elements.size(); ++j) {
    const FreightElement& f = freight_elements[j];
    const Vec3 at = fromPaper(f.location.lateral_in, f.location.longitudinal_in, f.location.vertical_in);
    freight_more_on_carbody.push_back(at);
    freight_more_.push_back(MobilizedBody::Translation(
        ground, Transform(Vec3(0, 0, carbody_cg_z_in_) + at),
        Body::Rigid(MassProperties(f.weight_lb / v.gravity_in_per_s2, Vec3(0), Inertia(0))), Transform()));
    freight_more_weight_lb_.push_back(f.weight_lb);
    freight_more_names_.push_back(f.name);
  }

  const double XL = v.output_points.end_from_cg_in, XM = v.output_points.roof_above_cg_in,
               XN = v.output_points.floor_below_cg_in;
  t5000_points_[0] = Vec3(0, XL, 0);
  t5000_points_[1] = Vec3(0, -XL, 0);
  t5000_points_[2] = Vec3(0, XL, XM);
  t5000_points_[3] = Vec3(0, -XL, XM);
  t5000_points_[4] = Vec3(0, XL, -XN);
  t5000_points_[5] = Vec3(0, -XL, -XN);

  // ---- damping of the friction wedges (C-1; the one shared coefficient formula)
  const bool coulomb = damping == DampingModel::Coulomb;
  const auto& dp = v.damping;
  c_vertical_ = damping != DampingModel::Viscous ? 0.0 : wedgeEquivalentViscous_lb_s_per_in(v, scenario.speed_mph);
  const double f_vertical = coulomb ? dp.wedge_friction_force_lb : 0.0;
  const auto law = coulomb ? FrictionWedge::Law::Coulomb : FrictionWedge::Law::Viscous;
  const double veps = dp.coulomb_regularization_velocity_in_per_s;
  // friction_wedge: stick-slip wedges (docs/damping.md), limits from the wedge geometry
  const bool stick_slip = damping == DampingModel::FrictionWedge;
  const StickSlipLaw bristle{dp.stick_slip_stiffness_lb_per_in, dp.stick_slip_damping_lb_s_per_in,
                             dp.stick_slip_breakaway_fraction};
  StickSlipWedge::Limits vertical_limits, lateral_limits;
  if (stick_slip) {   // the stroke limits shared with the closed form (model/WedgeDamping.h)
    const WedgeElementLimits L = wedgeElementLimits(v);
    vertical_limits = {L.vertical.up_lb, L.vertical.down_lb, L.vertical_per_in.up_lb, L.vertical_per_in.down_lb};
    lateral_limits.up_lb = lateral_limits.down_lb = L.lateral_lb;
  }

  // ---- force elements (names as the closed-form engine's, docs/model.md)
  const char* const kSide[2] = {"left", "right"};
  const double kSideSign[2] = {1.0, -1.0};    // paper x of the left (+) and right (-) side
  const auto up = UnitVec3(0, 0, 1);
  for (int i = 0; i < 2; ++i) {
    const std::string end = kEnd[i];
    add<CenterPlate>("cp_" + end, carAt(plate_on_carbody_[i]), plate_on_carbody_[i], bolster_[i], plate_on_bolster_,
                     v.centerplate.radius_in, v.centerplate.stiffness_lb_per_in,
                     v.centerplate.contact == ContactLaw::CompressionOnly, "cp_" + end + "_left",
                     "cp_" + end + "_right");
    for (int s = 0; s < 2; ++s) {
      const Vec3 lat = fromPaper(kSideSign[s] * v.side_bearing.lateral_offset_in, 0, 0);
      add<SideBearing>("sb_" + end + "_" + kSide[s], carAt(plate_on_carbody_[i]), plate_on_carbody_[i] + lat, bolster_[i],
                       plate_on_bolster_ + lat, gap_in_, v.side_bearing.stiffness_lb_per_in);
    }
    for (int s = 0; s < 2; ++s) {
      const std::string tag = end + "_" + kSide[s];
      const Vec3 lat = fromPaper(kSideSign[s] * v.bolster.spring_lateral_offset_in, 0, 0);
      SuspensionSpringGroup::Geometry geo{lat, lat + Vec3(0, 0, r4),
                                          v.bolster.spring_longitudinal_offset_in,
                                          v.truck.spring_longitudinal_offset_in};
      add<SuspensionSpringGroup>("springs_" + tag, bolster_[i], truck_[i], geo,
                                 v.suspension.vertical_stiffness_lb_per_in, v.suspension.travel_to_solid_in,
                                 v.suspension.bottoming_stiffness_lb_per_in,
                                 std::array<std::string, 3>{"susp_" + tag + "_fwd", "susp_" + tag + "_aft",
                                                            "bottom_" + tag});
      for (int f = 0; f < 2; ++f) {
        const char* fa = f == 0 ? "fwd" : "aft";
        const double sy = f == 0 ? 1.0 : -1.0;
        const Vec3 on_bolster = lat + Vec3(0, sy * v.bolster.spring_longitudinal_offset_in, 0);
        const Vec3 on_truck = lat + Vec3(0, sy * v.truck.spring_longitudinal_offset_in, r4);
        // vertical wedge with its spring (truck-fixed vertical axis)
        const PointPair vertical(truck_[i], on_truck, bolster_[i], on_bolster, truck_[i], up);
        if (stick_slip)
          add<StickSlipWedge>("wedge_" + tag + "_" + fa, vertical, forces_, bristle, vertical_limits);
        else
          add<FrictionWedge>("wedge_" + tag + "_" + fa, vertical, law, c_vertical_, f_vertical, veps);
        // lateral spring and lateral wedge (track's lateral axis)
        const PointPair lateral(truck_[i], on_truck, bolster_[i], on_bolster, ground, paperLateral());
        add<LateralSuspensionSpring>("lat_" + tag + "_" + fa, lateral, v.suspension.lateral_stiffness_lb_per_in);
        if (stick_slip)
          add<StickSlipWedge>("wedge_lat_" + tag + "_" + fa, lateral, forces_, bristle, lateral_limits);
        else
          add<FrictionWedge>("wedge_lat_" + tag + "_" + fa, lateral, law, dp.lateral_to_vertical_ratio * c_vertical_,
                             dp.lateral_to_vertical_ratio * f_vertical, veps);
      }
      add<GibClearance>("gib_" + tag, bolster_[i], plate_on_bolster_, truck_[i], Vec3(0),
                        s == 0 ? GibClearance::Side::Left : GibClearance::Side::Right,
                        v.suspension.gib_clearance_in, v.suspension.gib_stiffness_lb_per_in);
    }
    add<BolsterTruckAngularSpring>("yaw_" + end, bolster_[i], truck_[i], BolsterTruckAngularSpring::Axis::Yaw,
                                   v.suspension.yaw_stiffness_in_lb_per_rad);
    add<BolsterTruckAngularSpring>("pitch_" + end, bolster_[i], truck_[i], BolsterTruckAngularSpring::Axis::Pitch,
                                   v.suspension.pitch_stiffness_in_lb_per_rad);
    // wheels: V1..V8 / R9..R16 in the order front lead L, R, front trail L, R, rear ...
    for (int w = 0; w < 4; ++w) {
      const bool lead = w < 2;
      const int s = w % 2;
      const int input = 4 * i + w;
      const std::string tag = end + (lead ? "_lead_" : "_trail_") + kSide[s];
      const Vec3 contact = fromPaper(kSideSign[s] * v.truck.track_spring_lateral_offset_in,
                                     (lead ? 1.0 : -1.0) * v.axleHalfSpacing_in(), -R);
      const Vec3 contact_free = Vec3(0, i == 0 ? d1 : -d1, R) + contact;
      const auto rail = s == 0 ? TrackSpring::Rail::Left : TrackSpring::Rail::Right;
      add<TrackSpring>("track_" + tag, truck_[i], contact, contact_free, TrackSpring::Direction::Vertical,
                       rail, input, v.track.vertical_stiffness_lb_per_in, inputs_,
                       v.track.wheel_contact == ContactLaw::CompressionOnly);
      add<TrackSpring>("tracklat_" + tag, truck_[i], contact, contact_free, TrackSpring::Direction::Lateral,
                       rail, input, v.track.lateral_stiffness_lb_per_in, inputs_);
    }
  }
  // KF, CF per axis in the cushion's order (paper lateral, longitudinal, vertical): the paper's
  // one value for all three by default
  auto perAxis = [](const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); };
  add<FreightCushion>("freight", carAt(freight_on_carbody), freight_on_carbody, freight_, perAxis(f0.stiffness_lb_per_in),
                      perAxis(f0.damping_lb_s_per_in));
  for (std::size_t j = 1; j < freight_elements.size(); ++j)
    add<FreightCushion>("freight_" + freight_elements[j].name, carAt(freight_more_on_carbody[j - 1]),
                        freight_more_on_carbody[j - 1], freight_more_[j - 1],
                        perAxis(freight_elements[j].stiffness_lb_per_in), perAxis(freight_elements[j].damping_lb_s_per_in));
  // the coupler acts on the front segment (car_) at the body's CG station, which a flexible body's
  // front segment carries rigidly (docs/flexible.md "Coordinates and channels"); KC = CC = 0 shipped
  add<Coupler>("coupler", car_, Vec3(0, 0, carbody_cg_z_in_), v.coupler.stiffness_lb_per_in,
               v.coupler.damping_lb_s_per_in, inputs_);
  for (SegmentJointSpring* e : segments_.createSprings(layout_)) {   // flexible car body only
    element_forces_.push_back(Force::Custom(forces_, e));
    elements_.push_back(e);
  }

  // ---- the free-length configuration: every q = 0
  system_.realizeTopology();
  state_ = system_.getDefaultState();
  state_.updQ() = 0;
  state_.updU() = 0;
  system_.realize(state_, Stage::Position);
  mobod_qu_index_.clear();   // each mobilizer's first q and u in the state (setPaperState)
  for (MobilizedBodyIndex i(0); i < matter_.getNumBodies(); ++i) {
    const MobilizedBody& mb = matter_.getMobilizedBody(i);
    mobod_qu_index_.emplace_back(int(mb.getFirstQIndex(state_)), int(mb.getFirstUIndex(state_)));
  }
  for (const Element* e : elements_) const_cast<Element*>(e)->setFreeConfiguration(state_);
  shareBodyKinematics(true);
  system_.realize(state_, Stage::Velocity);
  for (int k = 0; k < int(elements_.size()); ++k) {
    const ElementReport r = elements_[k]->report(state_);
    for (int j = 0; j < int(r.deflections.size()); ++j)
      if (!deflection_index_.emplace(r.deflections[j].name, std::make_pair(k, j)).second)
        throw Error("simbody: duplicate element name " + r.deflections[j].name);
  }
  for (const auto& [name, at] : deflection_index_)   // the witnesses, in element order
    if (switchesAtZeroDeflection(name, v)) witness_deflections_.push_back(at);
  std::sort(witness_deflections_.begin(), witness_deflections_.end());
  for (const Element* e : elements_)   // allocated their Z in this order (realizeTopology)
    if (const auto* w = dynamic_cast<const StickSlipWedge*>(e)) stick_slip_wedges_.push_back(w);
  // where the channels find each element's state (output/ChannelAssembly.h), once
  for (int c = 0; c < channels::kChannelElements; ++c) {
    const std::string name = channels::channelElementNames()[c];
    auto at = [&](const std::string& n) {
      const auto it = deflection_index_.find(n);
      if (it == deflection_index_.end()) throw Error("simbody: unknown element '" + n + "'");
      return it->second;
    };
    ChannelElementSource& src = channel_elements_[c];
    // the closed-form model lumps each lateral spring pair (one per side frame) into one
    // element "lat_END_fwd|aft"; here the two springs are separate elements: sum them
    if (name.rfind("lat_", 0) == 0 && name.find("_left_") == std::string::npos) {
      const auto cut = name.rfind('_');
      const std::string stem = name.substr(0, cut), pos = name.substr(cut);
      src.a = at(stem + "_left" + pos);
      src.b = at(stem + "_right" + pos);
      src.pair = true;
    } else {
      src.a = at(name);
    }
  }
}

// ------------------------------------------------------------------ coordinates

void SimbodyModel::shareBodyKinematics(bool on) {
  for (const Element* e : elements_) const_cast<Element*>(e)->shareKinematics(on ? &kinematics_ : nullptr);
  gravity_impl_->setBodies(on ? &kinematics_ : nullptr);
  kinematics_.invalidate();
  invalidateEvaluations();
}

void SimbodyModel::realizeState(Stage stage) {
  if (stage >= Stage::Velocity && !kinematics_.validFor(state_)) {
    system_.realize(state_, Stage::Velocity);
    kinematics_.fill(state_, matter_);   // the one body-kinematics pass the elements share
  }
  system_.realize(state_, stage);
}

void SimbodyModel::setPaperState(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd) {
  State& s = state_;
  kinematics_.invalidate();   // the shared body kinematics are those of the old state
  last_derivative_valid_ = false;
  s.setTime(t);
  // one write of all q and u (the per-mobilizer setters would invalidate the state each time)
  Vector& Qv = s.updQ();
  Vector& Uv = s.updU();
  auto set = [&](const MobilizedBody& mb, int k, double qv, double uv) {
    const std::pair<int, int>& first = mobod_qu_index_[mb.getMobilizedBodyIndex()];
    Qv[first.first + k] = qv;
    Uv[first.second + k] = uv;
  };
  // car body: yaw and roll pins carry the frame A (at (X, 0, Z) from the free CG), the car
  // slides by sl along A's longitudinal axis e_y and pitches: CG = A + sl e_y
  const Vec3 thC = anglesAt(q, PSI1), thdC = anglesAt(qd, PSI1);
  const Rotation R_A(BodyRotationSequence, thC[2], ZAxis, thC[1], YAxis);
  const Vec3 w_A = thdC[2] * Vec3(0, 0, 1) + thdC[1] * Vec3(-std::sin(thC[2]), std::cos(thC[2]), 0);
  const Vec3 e_y = R_A * Vec3(0, 1, 0);
  const Vec3 cg = fromPaper(q[X1], q[Y1], q[Z1]), v_cg = fromPaper(qd[X1], qd[Y1], qd[Z1]);
  const double sl = cg[1] / e_y[1];
  const Vec3 we = w_A % e_y;
  const double sl_dot = (v_cg[1] - sl * we[1]) / e_y[1];
  const Vec3 p_A(cg[0] - sl * e_y[0], 0.0, cg[2] - sl * e_y[2]);       // from the free CG
  const Vec3 v_A(v_cg[0] - sl * we[0] - sl_dot * e_y[0], 0.0, v_cg[2] - sl * we[2] - sl_dot * e_y[2]);
  set(car_x_, 0, p_A[0], v_A[0]);
  set(car_z_, 0, p_A[2], v_A[2]);
  set(car_yaw_, 0, thC[2], thdC[2]);
  set(car_roll_, 0, thC[1], thdC[1]);
  set(car_slide_, 0, sl, sl_dot);
  set(car_, 0, thC[0], thdC[0]);
  // trucks: absolute lateral, vertical and XYZ angles
  for (int i = 0; i < 2; ++i) {
    const int b = truckBase(i);
    set(truck_x_[i], 0, -q[b], -qd[b]);
    set(truck_z_[i], 0, q[b + 1], qd[b + 1]);
    const Vec3 th = anglesAt(q, b + 2), thd = anglesAt(qd, b + 2);
    for (int k = 0; k < 3; ++k) set(truck_[i], k, th[k], thd[k]);
  }
  const Vec3 pF = fromPaper(q[X6], q[Y6], q[Z6]), vF = fromPaper(qd[X6], qd[Y6], qd[Z6]);
  for (int k = 0; k < 3; ++k) set(freight_, k, pF[k], vF[k]);
  for (std::size_t j = 0; j < freight_more_.size(); ++j) {   // further freight elements
    const int b = freightBase(j);
    const Vec3 p = fromPaper(q[b], q[b + 1], q[b + 2]), v = fromPaper(qd[b], qd[b + 1], qd[b + 2]);
    for (int k = 0; k < 3; ++k) set(freight_more_[j], k, p[k], v[k]);
  }
  // bolsters: the paper's absolute z and angles -> slide along A's vertical at the plate
  // and Gimbal angles relative to A (closed form, exact)
  const Rotation& R_C = R_A;
  const Vec3& w_C = w_A;
  const Vec3 cg_C = Vec3(0, 0, carbody_cg_z_in_) + p_A;
  const Vec3& vC = v_A;
  const Vec3 e = R_C * Vec3(0, 0, 1);
  for (int i = 0; i < 2; ++i) {
    const int b = bolsterBase(i);
    const Vec3 thB = anglesAt(q, b + 1), thdB = anglesAt(qd, b + 1);
    const Rotation R_B = rotationOf(thB);
    const Vec3 th_rel = (~R_C * R_B).convertRotationToBodyFixedXYZ();
    const Vec3 w_B = angVelOf(thB, thdB);
    const Vec3 thd_rel = xyzDotOf(th_rel, ~R_C * (w_B - w_C));
    const Vec3 arm = R_C * plate_on_carbody_[i];
    const Vec3 P1 = cg_C + arm;
    const Vec3 c = R_B * plate_on_bolster_;   // bolster CG -> plate, ground
    const double slide = (bolster_cg_z_in_ + q[b] - P1[2] + c[2]) / e[2];
    const Vec3 v_known = vC + w_C % arm + w_C % (slide * e) - w_B % c;
    const double slide_dot = (qd[b] - v_known[2]) / e[2];
    set(bolster_slide_[i], 0, slide, slide_dot);
    for (int k = 0; k < 3; ++k) set(bolster_[i], k, th_rel[k], thd_rel[k]);
  }
  // flexible car body: the joint angles follow the 27 (docs/flexible.md)
  for (int c = 0; c < nj_; ++c) segments_.set(s, c, q[kN + c], qd[kN + c]);
}

void SimbodyModel::paperState(Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
  const State& s = state_;
  q.setZero(n_);
  qd.setZero(n_);
  for (int c = 0; c < nj_; ++c) {
    q[kN + c] = segments_.q(s, c);
    qd[kN + c] = segments_.u(s, c);
  }
  for (std::size_t j = 0; j < freight_more_.size(); ++j) {
    const int b = freightBase(j);
    for (int k = 0; k < 3; ++k) {
      q[b + k] = freight_more_[j].getOneQ(s, k);
      qd[b + k] = freight_more_[j].getOneU(s, k);
    }
    const Vec3 p = toPaper(Vec3(q[b], q[b + 1], q[b + 2])), v = toPaper(Vec3(qd[b], qd[b + 1], qd[b + 2]));
    for (int k = 0; k < 3; ++k) {
      q[b + k] = p[k];
      qd[b + k] = v[k];
    }
  }
  const Vec3 thC(car_.getOneQ(s, 0), car_roll_.getOneQ(s, 0), car_yaw_.getOneQ(s, 0));
  const Vec3 thdC(car_.getOneU(s, 0), car_roll_.getOneU(s, 0), car_yaw_.getOneU(s, 0));
  const Vec3 pC = toPaper(car_.getBodyOriginLocation(s) - Vec3(0, 0, carbody_cg_z_in_));
  const Vec3 vC = toPaper(car_.getBodyOriginVelocity(s));
  for (int k = 0; k < 3; ++k) {
    q[X1 + k] = pC[k];
    qd[X1 + k] = vC[k];
  }
  storeAngles(thC, q, PSI1);
  storeAngles(thdC, qd, PSI1);
  for (int i = 0; i < 2; ++i) {
    const int b = bolsterBase(i);
    q[b] = bolster_[i].getBodyOriginLocation(s)[2] - bolster_cg_z_in_;
    qd[b] = bolster_[i].getBodyOriginVelocity(s)[2];
    const Vec3 th = bolster_[i].getBodyRotation(s).convertRotationToBodyFixedXYZ();
    storeAngles(th, q, b + 1);
    storeAngles(xyzDotOf(th, bolster_[i].getBodyAngularVelocity(s)), qd, b + 1);
    const int t = truckBase(i);
    q[t] = -truck_x_[i].getOneQ(s, 0);
    qd[t] = -truck_x_[i].getOneU(s, 0);
    q[t + 1] = truck_z_[i].getOneQ(s, 0);
    qd[t + 1] = truck_z_[i].getOneU(s, 0);
    storeAngles(Vec3(truck_[i].getOneQ(s, 0), truck_[i].getOneQ(s, 1), truck_[i].getOneQ(s, 2)), q, t + 2);
    storeAngles(Vec3(truck_[i].getOneU(s, 0), truck_[i].getOneU(s, 1), truck_[i].getOneU(s, 2)), qd, t + 2);
  }
  const Vec3 pF = toPaper(Vec3(freight_.getOneQ(s, 0), freight_.getOneQ(s, 1), freight_.getOneQ(s, 2)));
  const Vec3 vF = toPaper(Vec3(freight_.getOneU(s, 0), freight_.getOneU(s, 1), freight_.getOneU(s, 2)));
  for (int k = 0; k < 3; ++k) {
    q[X6 + k] = pF[k];
    qd[X6 + k] = vF[k];
  }
}

void SimbodyModel::paperAccelerations(const Eigen::Ref<const Eigen::VectorXd>& qd,
                                      Eigen::VectorXd& qdd) const {
  const State& s = state_;
  qdd.setZero(n_);
  // one read of the whole udot (each getOneUDot is a cache look-up of its own)
  const Vector& udot = s.getUDot();
  auto ud = [&](const MobilizedBody& mb, int k) { return udot[mobod_qu_index_[mb.getMobilizedBodyIndex()].second + k]; };
  auto ud3 = [&](const MobilizedBody& mb) { return Vec3(ud(mb, 0), ud(mb, 1), ud(mb, 2)); };
  for (int c = 0; c < nj_; ++c) qdd[kN + c] = segments_.udot(s, c);
  for (std::size_t j = 0; j < freight_more_.size(); ++j) {
    const Vec3 a = toPaper(ud3(freight_more_[j]));
    for (int k = 0; k < 3; ++k) qdd[freightBase(j) + k] = a[k];
  }
  const Vec3 aC = toPaper(car_.getBodyOriginAcceleration(s));
  for (int k = 0; k < 3; ++k) qdd[X1 + k] = aC[k];
  storeAngles(Vec3(ud(car_, 0), ud(car_roll_, 0), ud(car_yaw_, 0)), qdd, PSI1);
  const bool cached = kinematics_.validFor(s);
  for (int i = 0; i < 2; ++i) {
    const int b = bolsterBase(i);
    const SpatialVec& A = bolster_[i].getBodyAcceleration(s);
    qdd[b] = A[1][2];
    const Rotation& R = cached ? kinematics_.X(bolster_[i].getMobilizedBodyIndex()).R() : bolster_[i].getBodyRotation(s);
    const Vec3 th = R.convertRotationToBodyFixedXYZ();
    const Vec2 cosxy(std::cos(th[0]), std::cos(th[1])), sinxy(std::sin(th[0]), std::sin(th[1]));
    const Vec3 thd = anglesAt(qd, b + 1);
    storeAngles(Rotation::convertAngAccInParentToBodyXYZDotDot(cosxy, sinxy, 1.0 / cosxy[1], thd, A[0]), qdd, b + 1);
    const int t = truckBase(i);
    qdd[t] = -ud(truck_x_[i], 0);
    qdd[t + 1] = ud(truck_z_[i], 0);
    storeAngles(ud3(truck_[i]), qdd, t + 2);
  }
  const Vec3 aF = toPaper(ud3(freight_));
  for (int k = 0; k < 3; ++k) qdd[X6 + k] = aF[k];
}

Eigen::VectorXd SimbodyModel::accelerations(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  ++evaluations_;
  last_derivative_valid_ = false;   // derivative() marks its own point
  setPaperState(t, q, qd);
  realizeState(Stage::Acceleration);
  Eigen::VectorXd qdd;
  paperAccelerations(qd, qdd);
  return qdd;
}

// ------------------------------------------------------------------ energies

double SimbodyModel::kineticEnergy() const { return system_.calcKineticEnergy(state_); }

double SimbodyModel::potentialEnergy() const {
  double V = 0.0;
  for (const Element* e : elements_) V += e->last().potential_energy_in_lb;
  // gravity, relative to the free-length positions (V_G = sum W_i dz_i, App. A)
  if (layout_.numSegments() == 1) {
    V += weights_lb_[0] * (car_.getBodyOriginLocation(state_)[2] - carbody_cg_z_in_);
  } else {   // each segment's weight at its CG (all at the body's CG height at rest)
    for (int k = 0; k < layout_.numSegments(); ++k)
      V += layout_.segments[k].mass_lb_s2_per_in * gravity_in_per_s2_ *
           (carBodySegment(k).findStationLocationInGround(state_, Vec3(0, layout_.segments[k].cg_y_in, 0))[2] -
            carbody_cg_z_in_);
  }
  for (int i = 0; i < 2; ++i) {
    V += weights_lb_[1 + i] * (bolster_[i].getBodyOriginLocation(state_)[2] - bolster_cg_z_in_);
    V += weights_lb_[3 + i] * truck_z_[i].getOneQ(state_, 0);
  }
  V += weights_lb_[5] * freight_.getOneQ(state_, 2);
  for (std::size_t j = 0; j < freight_more_.size(); ++j) V += freight_more_weight_lb_[j] * freight_more_[j].getOneQ(state_, 2);
  return V;
}

double SimbodyModel::dissipatedPower() const {
  double P = 0.0;
  for (const Element* e : elements_) P += e->last().dissipated_power_in_lb_per_s;
  return P;
}

double SimbodyModel::inputPower() const {
  double P = 0.0;
  for (const Element* e : elements_) P += e->last().input_power_in_lb_per_s;
  return P;
}

const DeflectionReport& SimbodyModel::deflection(const std::string& name) const {
  const auto it = deflection_index_.find(name);
  if (it == deflection_index_.end()) throw Error("simbody: unknown element '" + name + "'");
  return elements_[it->second.first]->last().deflections[it->second.second];
}

// ------------------------------------------------------------------ Engine interface

Eigen::VectorXd SimbodyModel::stateAtRest(const Eigen::VectorXd& q) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(stateSize());
  y.head(n_) = q.head(n_);
  return y;
}

// The stick-slip wedges' Z from y's tail (absent: 0, the unloaded bristles; docs/damping.md).
void SimbodyModel::setZ(const Eigen::VectorXd& y) {
  last_derivative_valid_ = false;   // the state no longer holds the last derivative's point
  const int nz = state_.getNZ();
  for (int i = 0; i < nz; ++i) state_.updZ()[i] = y.size() > 2 * n_ + 2 + i ? y[2 * n_ + 2 + i] : 0.0;
}

namespace {
bool samePoint(double t, const Eigen::VectorXd& y, double t0, const Eigen::VectorXd& y0) {
  return t == t0 && y.size() == y0.size() && (y.array() == y0.array()).all();
}
}  // namespace

bool SimbodyModel::atLastDerivative(double t, const Eigen::VectorXd& y) const {
  return last_derivative_valid_ && samePoint(t, y, last_derivative_t_, last_derivative_y_);
}

void SimbodyModel::invalidateEvaluations() {
  last_derivative_valid_ = false;
  channel_cache_valid_ = false;
}

void SimbodyModel::witnesses(double t, const Eigen::VectorXd& y, Eigen::VectorXd& w) {
  if (!atLastDerivative(t, y)) {   // the forces at (t, y): the elements' deflections (to Dynamics, no accelerations)
    setZ(y);
    setPaperState(t, y.head(n_), y.segment(n_, n_));
    realizeState(Stage::Dynamics);
    last_derivative_valid_ = false;   // the elements' reports are no longer the last derivative's
  }
  w.resize(numWitnesses());
  const int nd = static_cast<int>(witness_deflections_.size());
  for (int i = 0; i < nd; ++i) {
    const auto& [k, j] = witness_deflections_[i];
    w[i] = elements_[k]->last().deflections[j].g;
  }
  for (std::size_t b = 0; b < stick_slip_wedges_.size(); ++b)
    stick_slip_wedges_[b]->witnesses(state_, w.data() + nd + StickSlipLaw::kNumWitnesses * b);
}

void SimbodyModel::derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
  const Eigen::VectorXd q = y.head(n_), qd = y.segment(n_, n_);
  setZ(y);
  const Eigen::VectorXd qdd = accelerations(t, q, qd);
  last_derivative_t_ = t;   // the elements' reports are at (t, y) now (witnesses(), channels())
  last_derivative_y_ = y;
  last_derivative_qdd_ = qdd;
  last_derivative_valid_ = true;
  ydot.resize(stateSize());
  ydot.head(n_) = qd;
  ydot.segment(n_, n_) = qdd;
  ydot[2 * n_] = dissipatedPower();
  ydot[2 * n_ + 1] = inputPower();
  for (int i = 0; i < state_.getNZ(); ++i) ydot[2 * n_ + 2 + i] = state_.getZDot()[i];
  if (!ydot.allFinite())
    throw Error("simbody: the state derivative is not finite at t = " + std::to_string(t) +
                " s (the run diverged)");
}

Eigen::VectorXd SimbodyModel::staticEquilibrium(const RailInputs& inputs) {
  // Q(q) at rest with the inputs frozen: Simbody's M udot (C = 0 at rest), on the paper's q
  struct Unfreeze {
    SimbodyModel* m;
    ~Unfreeze() { m->unfreezeInputs(); }
  } unfreeze{this};
  freezeInputs(inputs);
  if (state_.getNZ() > 0) state_.updZ() = 0;   // unloaded stick-slip wedges (docs/damping.md)
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n_);
  auto residual = [&](const Eigen::VectorXd& q) {
    accelerations(0.0, q, zero);
    Vector Mudot;
    matter_.multiplyByM(state_, state_.getUDot(), Mudot);
    Eigen::VectorXd r(n_);
    for (int i = 0; i < n_; ++i) r[i] = Mudot[i];
    return r;
  };
  return solver::solveStaticEquilibrium(residual, n_, 1e-9 * weights_lb_[0], "simbody", coordinateNames(), likelyParametersFor);
}

Eigen::VectorXd SimbodyModel::accelerationsAt(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                              const RailInputs& frozen) {
  struct Unfreeze {
    SimbodyModel* m;
    ~Unfreeze() { m->unfreezeInputs(); }
  } unfreeze{this};
  freezeInputs(frozen);
  return accelerations(0.0, q, qd);
}

void SimbodyModel::setForceGroupEnabled(const std::string& name, bool enabled) {
  const ForceGroup group = parseForceGroup(name);   // throws for an unknown name
  invalidateEvaluations();                           // the forces of the same state differ now
  auto set = [&](const Force& f) {
    if (enabled) f.enable(state_);
    else f.disable(state_);
  };
  // element name prefixes of each group (sim/ForceGroups.h)
  std::vector<std::string> prefixes;
#pragma GCC diagnostic push
#pragma GCC diagnostic error "-Wswitch"   // every group has its elements here
  switch (group) {
    case ForceGroup::Gravity:
      set(gravity_);
      return;
    case ForceGroup::CenterPlates: prefixes = {"cp_"}; break;
    case ForceGroup::SideBearings: prefixes = {"sb_"}; break;
    case ForceGroup::SpringGroups: prefixes = {"springs_"}; break;
    case ForceGroup::Wedges: prefixes = {"wedge_"}; break;
    case ForceGroup::LateralSprings: prefixes = {"lat_"}; break;
    case ForceGroup::Gibs: prefixes = {"gib_"}; break;
    case ForceGroup::TrackVertical: prefixes = {"track_"}; break;
    case ForceGroup::TrackLateral: prefixes = {"tracklat_"}; break;
    case ForceGroup::YawPitchSprings: prefixes = {"yaw_", "pitch_"}; break;
    case ForceGroup::FreightCushion: prefixes = {"freight"}; break;
    case ForceGroup::Coupler: prefixes = {"coupler"}; break;
  }
#pragma GCC diagnostic pop
  int matched = 0;
  for (std::size_t i = 0; i < elements_.size(); ++i)
    for (const auto& p : prefixes)
      if (elements_[i]->name().rfind(p, 0) == 0) {
        set(element_forces_[i]);
        ++matched;
      }
  if (matched == 0)
    throw Error(std::string("simbody: force group '") + forceGroupName(group) + "' matches no element");
  system_.realize(state_, Stage::Instance);   // enabling forces invalidates Instance
}

// The channels reuse the realization of the last derivative() (docs/performance.md "Simbody
// engine"): an integrator's step ends where its last stage was evaluated, and the run samples
// the step's midpoint before its end. So when channels are asked at another point while the
// state still holds the last derivative's realization, that point's channels are kept first,
// and a later call at that point returns them without realizing again. The values are those
// a new realization would give, bit for bit (the same state, the same code).
void SimbodyModel::channels(double t, const Eigen::VectorXd& y, std::vector<double>& out) {
  if (channel_cache_valid_ && samePoint(t, y, channel_cache_t_, channel_cache_y_)) {
    out = channel_cache_values_;
    return;
  }
  if (atLastDerivative(t, y)) {   // realized here already
    channelsOfRealizedState(t, y, last_derivative_qdd_, out);
    return;
  }
  if (last_derivative_valid_) {   // keep the last derivative's channels before realizing anew
    channelsOfRealizedState(last_derivative_t_, last_derivative_y_, last_derivative_qdd_, channel_cache_values_);
    channel_cache_t_ = last_derivative_t_;
    channel_cache_y_ = last_derivative_y_;
    channel_cache_valid_ = true;
  }
  setZ(y);
  const Eigen::VectorXd qdd = accelerations(t, y.head(n_), y.segment(n_, n_));
  channelsOfRealizedState(t, y, qdd, out);
}

Vec3 SimbodyModel::stationAccelerationInGround(const MobilizedBody& b, const Vec3& station) const {
  const MobilizedBodyIndex i = b.getMobilizedBodyIndex();
  if (!kinematics_.validFor(state_) || !kinematics_.uses(i)) return b.findStationAccelerationInGround(state_, station);
  // MobilizedBody::findStationAccelerationInGround's expression, with the pose and velocity
  // of the shared kinematics pass (one look-up instead of four)
  const SpatialVec& A = b.getBodyAcceleration(state_);
  const Vec3& w = kinematics_.V(i)[0];
  const Vec3 r = kinematics_.X(i).R() * station;
  return A[1] + A[0] % r + w % (w % r);
}

void SimbodyModel::channelsOfRealizedState(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& qdd,
                                           std::vector<double>& out) {
  const auto q = y.head(n_);
  channels::ChannelInputs in;
  for (int i = 0; i < kN; ++i) in.q[i] = q[i];
  for (int c = 0; c < channels::kChannelElements; ++c) {
    const ChannelElementSource& src = channel_elements_[c];
    const DeflectionReport& a = elements_[src.a.first]->last().deflections[src.a.second];
    if (src.pair) {   // a lateral spring pair (see channelElementSources)
      const DeflectionReport& b = elements_[src.b.first]->last().deflections[src.b.second];
      in.elements[c] = channels::ElementState{0.5 * (a.g + b.g), a.spring_force + b.spring_force, true};
    } else {
      in.elements[c] = channels::ElementState{a.g, a.spring_force, a.engaged};
    }
  }
  in.travel_to_solid_in = travel_to_solid_in_;
  // T5000 points: vertical (z) at the ends, lateral (paper x) at roof and floor, exact
  for (int k = 0; k < 6; ++k) {
    const MobilizedBody& body = carBodySegment(layout_.segmentAt(t5000_points_[k][1]));   // its segment
    const Vec3 a = toPaper(stationAccelerationInGround(body, t5000_points_[k]));
    in.t5000_accel_in_per_s2[k] = k < 2 ? a[2] : a[0];
  }
  Vec3 a_cg = toPaper(car_.getBodyOriginAcceleration(state_));
  if (layout_.numSegments() > 1) {   // the whole body's CG: mass-weighted mean of the segments' CGs
    a_cg = Vec3(0);
    for (int k = 0; k < layout_.numSegments(); ++k)
      a_cg += layout_.segments[k].mass_lb_s2_per_in / (weights_lb_[0] / gravity_in_per_s2_) *
              toPaper(carBodySegment(k).findStationAccelerationInGround(state_, Vec3(0, layout_.segments[k].cg_y_in, 0)));
  }
  in.cg_lateral_accel_in_per_s2 = a_cg[0];
  in.cg_vertical_accel_in_per_s2 = a_cg[2];
  in.freight_accel_in_per_s2 = {qdd[X6], qdd[Y6], qdd[Z6]};
  in.kinetic_energy_in_lb = kineticEnergy();
  in.potential_energy_in_lb = potentialEnergy();
  in.dissipated_energy_in_lb = y.size() > 2 * n_ ? y[2 * n_] : 0.0;
  in.input_work_in_lb = y.size() > 2 * n_ + 1 ? y[2 * n_ + 1] : 0.0;
  channels::assembleChannels(in, out);
  if (layout_.numSegments() > 1) flexibleChannels(t, y, out);
  if (freight_channels_) {   // freight_<name>_<axis>_accel_g of each element, in the scenario's order
    for (int k = 0; k < 3; ++k) out.push_back(qdd[X6 + k] / units::kGravity_in_per_s2);
    for (std::size_t j = 0; j < freight_more_.size(); ++j)
      for (int k = 0; k < 3; ++k) out.push_back(qdd[freightBase(j) + k] / units::kGravity_in_per_s2);
  }
}

std::vector<std::string> SimbodyModel::coordinateNames() const {
  std::vector<std::string> names = channels::coordinateNames();
  for (const std::string& c : layout_.jointCoordinateNames()) names.push_back(c);
  for (const std::string& f : freight_more_names_)
    for (const char* axis : freightAxisNames()) names.push_back("freight_" + f + "_" + axis + "_in");
  return names;
}

void SimbodyModel::flexibleChannels(double, const Eigen::VectorXd& y, std::vector<double>& out) {
  // after channels(): the state is realized to Acceleration (docs/flexible.md "Channels")
  const double deg = 180.0 / Pi, g = units::kGravity_in_per_s2;   // g as the standard channels
  double twist = 0.0;
  for (int c = 0; c < nj_; ++c) {
    out.push_back(y[kN + c] * deg);
    if (segments_.isTorsion(c)) twist += y[kN + c];
  }
  out.push_back(twist * deg);
  for (int k = 0; k < layout_.numSegments(); ++k) {
    const MobilizedBody& b = carBodySegment(k);
    const double yk = layout_.segments[k].cg_y_in;
    const Vec3 p = toPaper(b.findStationLocationInGround(state_, Vec3(0, yk, 0)) - Vec3(0, yk, carbody_cg_z_in_));
    // the segment's angles as the car body's: body-fixed Z-Y-X (yaw, roll, pitch), paper signs
    const Vec3 zyx = b.getBodyRotation(state_).convertThreeAxesRotationToThreeAngles(BodyRotationSequence, ZAxis,
                                                                                     YAxis, XAxis);
    const Vec3 paper = anglesToPaper(Vec3(zyx[2], zyx[1], zyx[0]));   // (psi, phi, alpha)
    out.push_back(p[0]);
    out.push_back(p[2]);
    out.push_back(paper[0] * deg);
    out.push_back(paper[1] * deg);
    out.push_back(paper[2] * deg);
    out.push_back(toPaper(b.findStationAccelerationInGround(state_, Vec3(0, yk, 0)))[2] / g);
    out.push_back(toPaper(b.findStationAccelerationInGround(state_, t5000_points_[2] + Vec3(0, yk - t5000_points_[2][1], 0)))[0] / g);
    out.push_back(toPaper(b.findStationAccelerationInGround(state_, t5000_points_[4] + Vec3(0, yk - t5000_points_[4][1], 0)))[0] / g);
  }
}

}  // namespace railcar::simbody

#include "simbody/SimbodyEngine.h"

namespace railcar::simbody {

std::unique_ptr<Engine> makeSimbodyEngine(const VehicleParameters& vehicle, const Scenario& scenario,
                                          DampingModel damping) {
  return std::make_unique<SimbodyModel>(vehicle, scenario, SimbodyOptions{damping});
}

}  // namespace railcar::simbody
