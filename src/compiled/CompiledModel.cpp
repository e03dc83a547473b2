#include "compiled/CompiledModel.h"
#include "compiled/BlockProjection.h"

#include "core/InputSpelling.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <Eigen/Geometry>

#include "core/Error.h"
#include "core/Units.h"
#include "core/PaperCoordinates.h"
#include "model/EquilibriumHints.h"
#include "model/SwitchingElements.h"
#include "model/WedgeDamping.h"
#include "output/Channels.h"
#include "scenario/FreightElements.h"
#include "sim/ForceGroups.h"
#include "solver/StaticEquilibrium.h"

namespace railcar::compiled {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Vec = Eigen::Matrix<double, kN, 1>;

enum BodyIndex : int { Car = 0, BolsterFront, BolsterRear, TruckFront, TruckRear, Freight };
using namespace paper;   // X1..Z6: the paper's coordinate indices (core/PaperCoordinates.h)
constexpr int kInputCoupler = 16;

/// Paper vector (x left, y forward, z up) -> Simbody's ground frame (src/simbody/Frames.h).
Vector3d fromPaper(double x, double y, double z) { return Vector3d(-x, y, z); }
const Vector3d kUp(0, 0, 1);
const Vector3d kPaperLateral(-1, 0, 0);

}  // namespace

CompiledModel::CompiledModel(const VehicleParameters& v, const Scenario& scenario, DampingModel damping)
    : track_(scenario, v), channel_names_(channels::standardNames()) {
  if (v.carbody.model != CarBodyModel::Rigid)
    throw InputError(v.source_file, "carbody.model",
                     std::string("the compiled engine models the rigid car body only, got ") +
                         carBodyModelName(v.carbody.model) + " (use " + spellInput("engine", "simbody") + ", or " +
                         spellInput("carbody", "rigid") + ")");
  if (damping == DampingModel::FrictionWedge)
    throw InputError(v.source_file, "damping.model",
                     "the compiled engine takes viscous or coulomb damping; the stick-slip friction_wedge "
                     "needs its bristle states, which the simbody and closedform engines have (" +
                         spellInput("engine", "simbody") + ")");
  build(v, scenario, damping);
  freight_channels_ = !scenario.freight_elements.empty();
  for (const std::string& c : freightElementChannelNames(scenario)) channel_names_.push_back(c);
}

int CompiledModel::addElement(const std::string& name) {
  element_names_.push_back(name);
  element_on_.push_back(1);
  return static_cast<int>(element_names_.size()) - 1;
}

Deflection& CompiledModel::addRow(int element, const std::string& name, const PointPair& pair) {
  RAILCAR_CHECK(static_cast<int>(rows_.size()) < kMaxRows, "compiled", "too many deflections");
  Deflection d;
  d.name = name;
  d.element = element;
  d.pair = pair;
  rows_.push_back(d);
  return rows_.back();
}

void CompiledModel::build(const VehicleParameters& v, const Scenario& scenario, DampingModel damping) {
  gravity_in_per_s2_ = v.gravity_in_per_s2;
  RAILCAR_CHECK(v.gravity_in_per_s2 > 0.0, "compiled", "gravity_in_per_s2 must be > 0");
  veps_ = v.damping.coulomb_regularization_velocity_in_per_s;
  const std::vector<FreightElement> freight = freightElements(v, scenario);
  if (freight.size() != 1)
    throw Error("compiled: the scenario lists " + std::to_string(freight.size()) +
                " freight elements; the compiled engine takes the paper's one (use " + spellInput("engine", "simbody") + ")");
  const FreightElement& f0 = freight.front();

  // ---- geometry (SimbodyModel::build, docs/simbody.md "Bodies and mobilizers")
  const double r1 = v.carbody.cg_above_centerplate_in, r2 = v.bolster.centerplate_above_cg_in;
  const double r4 = v.truck.spring_seat_above_cg_in, R = v.truck.cg_above_rail_in;
  const double d1 = v.centerplateFromCg_in();
  const double hc = v.carbody.cg_above_rail_in;
  const double bolster_cg_z = hc - r1 - r2;
  RAILCAR_CHECK(bolster_cg_z > R, "compiled",
                "the bolster CG (car-body CG height - r1 - r2) must lie above the truck CG");
  geometry_ = {hc, r1, r2, r2, d1, R, f0.location.lateral_in, f0.location.longitudinal_in, f0.location.vertical_in};
  travel_to_solid_in_ = v.suspension.travel_to_solid_in;
  double freight_weight_lb = f0.weight_lb;
  const double gap = v.side_bearing.static_clearance_in +
                     (v.carbody.weight_lb + freight_weight_lb) / (4.0 * v.centerplate.stiffness_lb_per_in);

  // ---- bodies: inertias about the Simbody axes X (lateral: pitch), Y (roll), Z (yaw)
  bodies_[Car] = {v.carbodyMass(),
                  Vector3d(v.carbody.pitch_inertia_lb_in_s2, v.carbody.roll_inertia_lb_in_s2, v.carbody.yaw_inertia_lb_in_s2),
                  v.carbody.weight_lb, hc};
  for (int i = 0; i < 2; ++i) {
    bodies_[BolsterFront + i] = {v.bolsterMass(),
                                 Vector3d(v.bolster.pitch_inertia_lb_in_s2, v.bolster.roll_inertia_lb_in_s2,
                                          v.bolster.yaw_inertia_lb_in_s2),
                                 v.bolster.weight_lb, bolster_cg_z};
    bodies_[TruckFront + i] = {v.truckMass(),
                               Vector3d(v.truck.pitch_inertia_lb_in_s2, v.truck.roll_inertia_lb_in_s2,
                                        v.truck.yaw_inertia_lb_in_s2),
                               v.truck.weight_lb, R};
  }
  const Vector3d freight_on_carbody = fromPaper(f0.location.lateral_in, f0.location.longitudinal_in, f0.location.vertical_in);
  bodies_[Freight] = {f0.weight_lb / v.gravity_in_per_s2, Vector3d::Zero(), f0.weight_lb, hc + freight_on_carbody[2]};

  const double XL = v.output_points.end_from_cg_in, XM = v.output_points.roof_above_cg_in,
               XN = v.output_points.floor_below_cg_in;
  t5000_points_ = {Vector3d(0, XL, 0), Vector3d(0, -XL, 0), Vector3d(0, XL, XM),
                   Vector3d(0, -XL, XM), Vector3d(0, XL, -XN), Vector3d(0, -XL, -XN)};

  // ---- wedge damping (C-1, the one shared coefficient formula)
  const bool coulomb = damping == DampingModel::Coulomb;
  const auto& dp = v.damping;
  const double c_vertical = coulomb ? 0.0 : wedgeEquivalentViscous_lb_s_per_in(v, scenario.speed_mph);
  const double f_vertical = coulomb ? dp.wedge_friction_force_lb : 0.0;

  // ---- elements, in SimbodyModel::build's order and with its names, points and directions
  auto pair = [](int a, const Vector3d& pa, int b, const Vector3d& pb, int d, const Vector3d& dir) {
    PointPair p;
    p.a = a;
    p.b = b;
    p.d = d;
    p.pa = pa;
    p.pb = pb;
    p.dir = dir;
    return p;
  };
  const char* const kEnd[2] = {"front", "rear"};
  const char* const kSide[2] = {"left", "right"};
  const double kSideSign[2] = {1.0, -1.0};
  const Vector3d plate_on_bolster(0, 0, r2);
  for (int i = 0; i < 2; ++i) {
    const std::string end = kEnd[i];
    const int bol = BolsterFront + i, tr = TruckFront + i;
    const Vector3d plate_on_carbody(0, i == 0 ? d1 : -d1, -r1);
    {   // center plate: two vertical springs at +-e
      const int el = addElement("cp_" + end);
      for (int s = 0; s < 2; ++s) {
        const Vector3d lat = fromPaper(s == 0 ? v.centerplate.radius_in : -v.centerplate.radius_in, 0, 0);
        Deflection& d = addRow(el, "cp_" + end + "_" + kSide[s],
                               pair(bol, plate_on_bolster + lat, Car, plate_on_carbody + lat, kGround, kUp));
        d.k = v.centerplate.stiffness_lb_per_in;
        d.switching = v.centerplate.contact == ContactLaw::CompressionOnly;
      }
    }
    for (int s = 0; s < 2; ++s) {   // side bearings: clearance GAP
      const Vector3d lat = fromPaper(kSideSign[s] * v.side_bearing.lateral_offset_in, 0, 0);
      const std::string nm = "sb_" + end + "_" + kSide[s];
      Deflection& d = addRow(addElement(nm), nm,
                             pair(bol, plate_on_bolster + lat, Car, plate_on_carbody + lat, kGround, kUp));
      d.offset = gap;
      d.k = v.side_bearing.stiffness_lb_per_in;
      d.switching = true;
    }
    for (int s = 0; s < 2; ++s) {
      const std::string tag = end + "_" + kSide[s];
      const Vector3d lat = fromPaper(kSideSign[s] * v.bolster.spring_lateral_offset_in, 0, 0);
      const Vector3d seat = lat + Vector3d(0, 0, r4);
      const double d2 = v.bolster.spring_longitudinal_offset_in, d4 = v.truck.spring_longitudinal_offset_in;
      {   // spring group: two springs along the truck's vertical, bottoming at TL
        const int el = addElement("springs_" + tag);
        for (int f = 0; f < 2; ++f) {
          const double sy = f == 0 ? 1.0 : -1.0;
          Deflection& d = addRow(el, "susp_" + tag + (f == 0 ? "_fwd" : "_aft"),
                                 pair(tr, seat + Vector3d(0, sy * d4, 0), bol, lat + Vector3d(0, sy * d2, 0), tr, kUp));
          d.k = v.suspension.vertical_stiffness_lb_per_in;
        }
        Deflection& b = addRow(el, "bottom_" + tag, pair(tr, seat, bol, lat, tr, kUp));
        b.offset = v.suspension.travel_to_solid_in;
        b.k = v.suspension.bottoming_stiffness_lb_per_in;
        b.switching = true;
      }
      for (int f = 0; f < 2; ++f) {
        const char* fa = f == 0 ? "fwd" : "aft";
        const double sy = f == 0 ? 1.0 : -1.0;
        const Vector3d on_bolster = lat + Vector3d(0, sy * d2, 0);
        const Vector3d on_truck = lat + Vector3d(0, sy * d4, r4);
        // the wedges act on their spring's deflection (the same points and direction in
        // SimbodyModel::build): one row carries both, the damper switched with its own element
        Deflection& w = rows_[deflectionIndex("susp_" + tag + "_" + fa)];
        w.damper_element = addElement("wedge_" + tag + "_" + fa);
        w.c = c_vertical;
        w.f0 = f_vertical;
        const std::string ls = "lat_" + tag + "_" + fa;
        Deflection& l = addRow(addElement(ls), ls, pair(tr, on_truck, bol, on_bolster, kGround, kPaperLateral));
        l.k = v.suspension.lateral_stiffness_lb_per_in;
        l.damper_element = addElement("wedge_lat_" + tag + "_" + fa);
        l.c = dp.lateral_to_vertical_ratio * c_vertical;
        l.f0 = dp.lateral_to_vertical_ratio * f_vertical;
      }
      {   // gib: bolster pin against the truck CG along the track's lateral axis
        const std::string nm = "gib_" + tag;
        const PointPair p = s == 0 ? pair(bol, plate_on_bolster, tr, Vector3d::Zero(), kGround, kPaperLateral)
                                   : pair(tr, Vector3d::Zero(), bol, plate_on_bolster, kGround, kPaperLateral);
        Deflection& d = addRow(addElement(nm), nm, p);
        d.offset = v.suspension.gib_clearance_in;
        d.k = v.suspension.gib_stiffness_lb_per_in;
        d.switching = true;
      }
    }
    for (int a = 0; a < 2; ++a) {   // yaw, pitch springs: relative X-Y-Z angles of the bolster in the truck
      const std::string nm = (a == 0 ? "yaw_" : "pitch_") + end;
      Deflection& d = addRow(addElement(nm), nm, pair(tr, Vector3d::Zero(), bol, Vector3d::Zero(), tr, kUp));
      d.angular = true;
      d.angle_axis = a == 0 ? 2 : 0;
      d.k = a == 0 ? v.suspension.yaw_stiffness_in_lb_per_rad : v.suspension.pitch_stiffness_in_lb_per_rad;
    }
    for (int w = 0; w < 4; ++w) {   // wheels: V1..V8 / R9..R16, front lead L, R, front trail L, R, rear ...
      const bool lead = w < 2;
      const int s = w % 2;
      const int input = 4 * i + w;
      const std::string tag = end + (lead ? "_lead_" : "_trail_") + kSide[s];
      const Vector3d contact = fromPaper(kSideSign[s] * v.truck.track_spring_lateral_offset_in,
                                         (lead ? 1.0 : -1.0) * v.axleHalfSpacing_in(), -R);
      const Vector3d contact_free = Vector3d(0, i == 0 ? d1 : -d1, R) + contact;
      Deflection& dv = addRow(addElement("track_" + tag), "track_" + tag,
                              pair(kGround, contact_free, tr, contact, kGround, kUp));
      dv.k = v.track.vertical_stiffness_lb_per_in;
      dv.switching = v.track.wheel_contact == ContactLaw::CompressionOnly;
      dv.input = input;
      Deflection& dl = addRow(addElement("tracklat_" + tag), "tracklat_" + tag,
                              pair(kGround, contact_free, tr, contact, kGround, kPaperLateral));
      dl.k = v.track.lateral_stiffness_lb_per_in;
      dl.input = 8 + input;
      dl.input_sign = s == 0 ? -1.0 : 1.0;
    }
  }
  {   // freight cushion: along the car body's axes (paper lateral, longitudinal, vertical)
    const int el = addElement("freight");
    const Vector3d axes[3] = {kPaperLateral, Vector3d::UnitY(), Vector3d::UnitZ()};
    const char* const axis[3] = {"lateral", "longitudinal", "vertical"};
    for (int k = 0; k < 3; ++k) {
      Deflection& d = addRow(el, std::string("freight_") + axis[k],
                             pair(Car, freight_on_carbody, Freight, Vector3d::Zero(), Car, axes[k]));
      d.k = f0.stiffness_lb_per_in[k];
      d.c = f0.damping_lb_s_per_in[k];
    }
  }
  {   // coupler: car CG against a point moving with ys(t), along the track
    Deflection& d = addRow(addElement("coupler"), "coupler",
                           pair(kGround, Vector3d(0, 0, hc), Car, Vector3d::Zero(), kGround, Vector3d::UnitY()));
    d.k = v.coupler.stiffness_lb_per_in;
    d.c = v.coupler.damping_lb_s_per_in;
    d.input = kInputCoupler;
  }

  // ---- the free-length configuration (every q = 0): where each separation is measured from
  Poses P;
  const Vec zero = Vec::Zero();
  poses(zero, zero, P);
  for (Deflection& d : rows_)
    if (!d.angular) {
      d.pair.g_free = pairKinematics(d.pair, P).g;
      if (d.pair.d != kGround) {
        auto same = [&d](const BodyPoint& e) { return e.body == d.pair.d && e.p == d.pair.dir; };
        auto it = std::find_if(directions_.begin(), directions_.end(), same);
        d.direction = static_cast<int>(it - directions_.begin());
        if (it == directions_.end()) directions_.push_back({d.pair.d, d.pair.dir});
      }
    }
  buildPointTable();
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r)
    if (switchesAtZeroDeflection(rows_[r].name, v)) {
      // witnesses() measures point pairs with vertical inputs only
      RAILCAR_CHECK(!rows_[r].angular && rows_[r].input < 8, "compiled", "a switching deflection is angular or lateral");
      witness_rows_.push_back(r);
    }
  for (int c = 0; c < channels::kChannelElements; ++c) {
    const std::string name = channels::channelElementNames()[c];
    ChannelSource& src = channel_rows_[c];
    // the closed form lumps each lateral spring pair into "lat_END_fwd|aft": sum the two springs
    if (name.rfind("lat_", 0) == 0 && name.find("_left_") == std::string::npos) {
      const auto cut = name.rfind('_');
      src.a = deflectionIndex(name.substr(0, cut) + "_left" + name.substr(cut));
      src.b = deflectionIndex(name.substr(0, cut) + "_right" + name.substr(cut));
    } else {
      src.a = deflectionIndex(name);
    }
  }
  buildPlan();
}

void CompiledModel::buildPointTable() {
  // the distinct points of the point-pair rows, grouped by body (the ground's last), so that
  // pointKinematics runs over each body's points with its pose at hand
  points_.clear();
  for (int body = 0; body <= kNB; ++body) {
    points_begin_[body] = static_cast<int>(points_.size());
    const int key = body == kNB ? kGround : body;
    for (Deflection& d : rows_) {
      if (d.angular) continue;
      for (int end = 0; end < 2; ++end) {
        const int b = end == 0 ? d.pair.a : d.pair.b;
        const Vector3d& p = end == 0 ? d.pair.pa : d.pair.pb;
        if (b != key) continue;
        int i = points_begin_[body];
        while (i < static_cast<int>(points_.size()) && points_[i].p != p) ++i;
        if (i == static_cast<int>(points_.size())) {
          RAILCAR_CHECK(i < kMaxPoints, "compiled", "too many element points");
          points_.push_back({b, p});
          for (int c = 0; c < 3; ++c) point_local_[c][i] = p[c];
        }
        (end == 0 ? d.point_a : d.point_b) = i;
      }
    }
  }
  points_begin_[kNB + 1] = static_cast<int>(points_.size());
}

void CompiledModel::buildPlan() {
  // evaluate()'s rows by kind, with their laws and force groups (rows_ keeps the names and order)
  axis_rows_.clear();
  direction_rows_.clear();
  angular_rows_.clear();
  std::vector<WitnessSlot> slot_of_row(rows_.size());
  auto body = [](int b) { return b == kGround ? kSink : b; };
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
    const Deflection& d = rows_[r];
    const RowLaw law{d.k, d.c, d.f0, d.switching, d.spring_on, d.damper_on};
    if (d.angular) {
      angular_rows_.push_back(r);
      continue;
    }
    if (d.pair.d == kGround) {
      AxisRow e;
      int nonzero = 0;
      for (int c = 0; c < 3; ++c)
        if (d.pair.dir[c] != 0.0) {
          e.axis = c;
          ++nonzero;
        }
      RAILCAR_CHECK(nonzero == 1 && std::fabs(d.pair.dir[e.axis]) == 1.0, "compiled",
                    "a ground-fixed direction is not a coordinate axis: " + d.name);
      e.row = r;
      e.k1 = (e.axis + 1) % 3;
      e.k2 = (e.axis + 2) % 3;
      e.sign = d.pair.dir[e.axis];
      e.a = body(d.pair.a);
      e.b = body(d.pair.b);
      e.pa = d.point_a;
      e.pb = d.point_b;
      e.input = d.input >= 0 ? d.input : kNoInput;
      e.input_sign = d.input_sign;
      e.offset = d.offset;
      e.g_free = d.pair.g_free;
      e.law = law;
      axis_rows_.push_back(e);
    } else {
      RAILCAR_CHECK(d.input < 0, "compiled", "a rail input on a body-fixed direction: " + d.name);
      DirectionRow e;
      e.row = r;
      e.a = body(d.pair.a);
      e.b = body(d.pair.b);
      e.d = d.pair.d;
      e.pa = d.point_a;
      e.pb = d.point_b;
      e.dir = d.direction;
      e.offset = d.offset;
      e.g_free = d.pair.g_free;
      e.law = law;
      direction_rows_.push_back(e);
    }
  }
  // sort by class (stable: row order within a class), then the witnesses' slots
  auto sortByClass = [](auto& rows, int (&begin)[kClasses + 1], auto classOf) {
    std::stable_sort(rows.begin(), rows.end(), [&](const auto& x, const auto& y) { return classOf(x) < classOf(y); });
    int i = 0;
    for (int c = 0; c <= kClasses; ++c) {
      while (i < static_cast<int>(rows.size()) && classOf(rows[i]) < c) ++i;
      begin[c] = i;
    }
  };
  auto lawClass = [](const RowLaw& l) { return (l.switching ? 2 : 0) + (l.c != 0.0 || l.f0 != 0.0 ? 1 : 0); };
  sortByClass(axis_rows_, axis_class_begin_,
              [&](const AxisRow& e) { return (e.input != kNoInput ? 4 : 0) + lawClass(e.law); });
  sortByClass(direction_rows_, direction_class_begin_, [&](const DirectionRow& e) { return lawClass(e.law); });
  for (int i = 0; i < static_cast<int>(axis_rows_.size()); ++i) slot_of_row[axis_rows_[i].row] = {true, i};
  for (int i = 0; i < static_cast<int>(direction_rows_.size()); ++i) slot_of_row[direction_rows_[i].row] = {false, i};
  witness_slots_.clear();
  for (int r : witness_rows_) witness_slots_.push_back(slot_of_row[r]);
}

int CompiledModel::deflectionIndex(const std::string& name) const {
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r)
    if (rows_[r].name == name) return r;
  throw Error("compiled: unknown element '" + name + "'");
}

// ------------------------------------------------------------------ kinematics

namespace {
/// Body B's CG velocity and angular velocity, v = Jv qd, w = Jw qd.
template <int B>
void bodyVelocity(const generated::BodyKinematics& k, const double* qd, Vector3d& v, Vector3d& w) {
  double vv[3] = {0.0, 0.0, 0.0}, ww[3] = {0.0, 0.0, 0.0};
  blocks::jacobianTimes<B, false>(k.Jv, qd, vv);
  blocks::jacobianTimes<B, true>(k.Jw, qd, ww);
  v = Vector3d(vv[0], vv[1], vv[2]);
  w = Vector3d(ww[0], ww[1], ww[2]);
}
template <std::size_t... B>
void bodyVelocities(const generated::BodyKinematics* k, const double* qd, Vector3d* v, Vector3d* w,
                    std::index_sequence<B...>) {
  (bodyVelocity<static_cast<int>(B)>(k[B], qd, v[B], w[B]), ...);
}
}  // namespace

void CompiledModel::poses(const Vec& q, const Vec& qd, Poses& P) const {
  generated::bodyKinematics(q.data(), qd.data(), geometry_, P.kin);
  for (int b = 0; b < kNB; ++b) {
    const generated::BodyKinematics& k = P.kin[b];
    P.p[b] = Vector3d(k.p[0], k.p[1], k.p[2]);
    P.R[b] = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(k.R);
  }
  bodyVelocities(P.kin, qd.data(), P.v, P.w, std::make_index_sequence<kNB>{});
}

CompiledModel::PairKinematics CompiledModel::pairKinematics(const PointPair& pp, const Poses& P) const {
  // src/simbody/forces/PointPair.h: g = d . (pB - pA) - g_free, gdot = d . (vB - vA) + (w_D x d) . r
  PairKinematics k;
  Vector3d xA = pp.pa, xB = pp.pb, vA = Vector3d::Zero(), vB = Vector3d::Zero();
  k.armA.setZero();
  k.armB.setZero();
  if (pp.a != kGround) {
    k.armA = P.R[pp.a] * pp.pa;
    xA = P.p[pp.a] + k.armA;
    vA = P.v[pp.a] + P.w[pp.a].cross(k.armA);
  }
  if (pp.b != kGround) {
    k.armB = P.R[pp.b] * pp.pb;
    xB = P.p[pp.b] + k.armB;
    vB = P.v[pp.b] + P.w[pp.b].cross(k.armB);
  }
  k.r = xB - xA;
  k.d = pp.d == kGround ? pp.dir : Vector3d(P.R[pp.d] * pp.dir);
  k.g = k.d.dot(k.r) - pp.g_free;
  k.gdot = k.d.dot(vB - vA);
  if (pp.d != kGround) k.gdot += P.w[pp.d].cross(k.d).dot(k.r);
  return k;
}

template <bool Velocities>
void CompiledModel::pointKinematics(const Poses& P, PointKinematics& K) const {
  // as pairKinematics: arm = R_B p, x = p_B + arm, v = v_B + w_B x arm, body by body; ground points
  // stand still
  for (int b = 0; b < kNB; ++b) {
    const double* R = P.kin[b].R;   // row-major
    const double* p = P.kin[b].p;
    const double v0 = P.v[b][0], v1 = P.v[b][1], v2 = P.v[b][2];
    const double w0 = P.w[b][0], w1 = P.w[b][1], w2 = P.w[b][2];
    // (restrict: the point table and K do not overlap, so that the loop over points vectorizes)
    const double* __restrict L0 = point_local_[0];
    const double* __restrict L1 = point_local_[1];
    const double* __restrict L2 = point_local_[2];
    double* __restrict A0 = K.arm[0];
    double* __restrict A1 = K.arm[1];
    double* __restrict A2 = K.arm[2];
    double* __restrict X0 = K.x[0];
    double* __restrict X1 = K.x[1];
    double* __restrict X2 = K.x[2];
    double* __restrict V0 = K.v[0];
    double* __restrict V1 = K.v[1];
    double* __restrict V2 = K.v[2];
    const double R0 = R[0], R1 = R[1], R2 = R[2], R3 = R[3], R4 = R[4], R5 = R[5], R6 = R[6], R7 = R[7], R8 = R[8];
    const double p0 = p[0], p1 = p[1], p2 = p[2];
    for (int i = points_begin_[b]; i < points_begin_[b + 1]; ++i) {
      const double l0 = L0[i], l1 = L1[i], l2 = L2[i];
      const double a0 = R0 * l0 + R1 * l1 + R2 * l2;
      const double a1 = R3 * l0 + R4 * l1 + R5 * l2;
      const double a2 = R6 * l0 + R7 * l1 + R8 * l2;
      A0[i] = a0;
      A1[i] = a1;
      A2[i] = a2;
      X0[i] = p0 + a0;
      X1[i] = p1 + a1;
      X2[i] = p2 + a2;
      if constexpr (Velocities) {
        V0[i] = v0 + (w1 * a2 - w2 * a1);
        V1[i] = v1 + (w2 * a0 - w0 * a2);
        V2[i] = v2 + (w0 * a1 - w1 * a0);
      }
    }
  }
  for (int i = points_begin_[kNB]; i < points_begin_[kNB + 1]; ++i)
    for (int c = 0; c < 3; ++c) {
      K.x[c][i] = point_local_[c][i];
      K.v[c][i] = 0.0;
      K.arm[c][i] = 0.0;
    }
  for (int i = 0; i < static_cast<int>(directions_.size()); ++i) {
    const BodyPoint& e = directions_[i];
    K.dir[i] = P.R[e.body] * e.p;
    if constexpr (Velocities) K.w_x_dir[i] = P.w[e.body].cross(K.dir[i]);
  }
}

void CompiledModel::inputTable(const RailInputs& in, bool frozen, double (&w)[kNoInput + 1],
                               double (&wdot)[kNoInput + 1]) {
  for (int i = 0; i < 8; ++i) {
    w[i] = in.v[i];
    wdot[i] = in.v_dot[i];
    w[8 + i] = in.r[i];
    wdot[8 + i] = in.r_dot[i];
  }
  w[kInputCoupler] = in.coupler_in;
  wdot[kInputCoupler] = in.coupler_dot_in_per_s;
  w[kNoInput] = wdot[kNoInput] = 0.0;
  if (frozen)
    for (double& x : wdot) x = 0.0;
}

namespace {
/// g = d . (pB - pA) - g_free + offset of a ground-axis row (d = sign e_axis), without its input.
template <typename Row, typename Points>
inline double axisDeflection(const Row& e, const Points& K) {
  return e.offset + (e.sign * (K.x[e.axis][e.pb] - K.x[e.axis][e.pa]) - e.g_free);
}

/// The same of a body-fixed-direction row, and its separation r = pB - pA.
template <typename Row, typename Points>
inline double directionDeflection(const Row& e, const Points& K, double (&r)[3]) {
  const Vector3d& d = K.dir[e.dir];
  for (int c = 0; c < 3; ++c) r[c] = K.x[c][e.pb] - K.x[c][e.pa];
  return e.offset + ((d[0] * r[0] + d[1] * r[1] + d[2] * r[2]) - e.g_free);
}

/// The bodies' spatial forces (ground frame; torques about the CGs, which are the body origins;
/// index kNB collects the ground's, dropped), the dissipated and the input power.
struct Sums {
  double f[kNB + 1][3], tau[kNB + 1][3];
  double P_diss = 0.0, P_in = 0.0;
};

/// Row r's law at (g, gdot), its class (switching, damped) known at compile time: records g, gdot,
/// the engagement and the spring force in `ev`, adds the dissipated power, returns the force F
/// along d with the force groups (the audit's: they switch an element's forces and power).
template <bool Switching, bool Damped, typename Law>
inline double applyLaw(const Law& L, int r, double g, double gdot, double veps, Evaluation& ev, double& P_diss) {
  ev.g[r] = g;
  ev.gdot[r] = gdot;
  const bool engaged = !Switching || g < 0.0;
  ev.engaged[r] = engaged;
  const double Fs = engaged ? L.k * g : 0.0;
  ev.spring_force[r] = Fs;
  double F = L.spring_on ? Fs : 0.0;
  if constexpr (Damped) {
    const double Fd = L.c * gdot + (L.f0 != 0.0 ? L.f0 * std::tanh(gdot / veps) : 0.0);
    if (L.damper_on) {
      F += Fd;
      P_diss += Fd * gdot;
    }
  }
  return F;
}

/// Ground-axis rows of one class: d = sign e_k, so g and gdot are one component, the force -F d at
/// pB and F d at pA, their moments about the CGs arm x (f e_k) in the other two components.
template <bool Input, bool Switching, bool Damped, typename Row, typename Points>
void axisRows(const Row* e, const Row* end, const Points& K, const double* w_in, const double* wdot_in, double veps,
              Evaluation& ev, Sums& s) {
  for (; e != end; ++e) {
    const int k = e->axis;
    double g = axisDeflection(*e, K), gdot = e->sign * (K.v[k][e->pb] - K.v[k][e->pa]);
    double wdot = 0.0;
    if constexpr (Input) {
      wdot = e->input_sign * wdot_in[e->input];
      g -= e->input_sign * w_in[e->input];
      gdot -= wdot;
    }
    const double F = applyLaw<Switching, Damped>(e->law, e->row, g, gdot, veps, ev, s.P_diss);
    if (F == 0.0) continue;
    if constexpr (Input) s.P_in += F * -wdot;
    const double fk = -F * e->sign;
    s.f[e->b][k] += fk;
    s.tau[e->b][e->k1] += K.arm[e->k2][e->pb] * fk;
    s.tau[e->b][e->k2] -= K.arm[e->k1][e->pb] * fk;
    s.f[e->a][k] -= fk;
    s.tau[e->a][e->k1] -= K.arm[e->k2][e->pa] * fk;
    s.tau[e->a][e->k2] += K.arm[e->k1][e->pa] * fk;
  }
}

/// Body-fixed-direction rows of one class (PointPair::apply): -F d at pB, +F d at pA, the couple
/// -F d x r on D (d turns with D); gdot = d . (vB - vA) + (w_D x d) . r.
template <bool Switching, bool Damped, typename Row, typename Points>
void directionRows(const Row* e, const Row* end, const Points& K, double veps, Evaluation& ev, Sums& s) {
  for (; e != end; ++e) {
    double r[3];
    const double g = directionDeflection(*e, K, r);
    const Vector3d& d = K.dir[e->dir];
    const Vector3d& wd = K.w_x_dir[e->dir];
    const int a = e->a, b = e->b, pa = e->pa, pb = e->pb;
    const double gdot = (d[0] * (K.v[0][pb] - K.v[0][pa]) + d[1] * (K.v[1][pb] - K.v[1][pa]) +
                         d[2] * (K.v[2][pb] - K.v[2][pa])) +
                        (wd[0] * r[0] + wd[1] * r[1] + wd[2] * r[2]);
    const double F = applyLaw<Switching, Damped>(e->law, e->row, g, gdot, veps, ev, s.P_diss);
    if (F == 0.0) continue;
    const double f0 = -F * d[0], f1 = -F * d[1], f2 = -F * d[2];
    const double b0 = K.arm[0][pb], b1 = K.arm[1][pb], b2 = K.arm[2][pb];
    const double a0 = K.arm[0][pa], a1 = K.arm[1][pa], a2 = K.arm[2][pa];
    s.f[b][0] += f0;
    s.f[b][1] += f1;
    s.f[b][2] += f2;
    s.tau[b][0] += b1 * f2 - b2 * f1;
    s.tau[b][1] += b2 * f0 - b0 * f2;
    s.tau[b][2] += b0 * f1 - b1 * f0;
    s.f[a][0] -= f0;
    s.f[a][1] -= f1;
    s.f[a][2] -= f2;
    s.tau[a][0] -= a1 * f2 - a2 * f1;
    s.tau[a][1] -= a2 * f0 - a0 * f2;
    s.tau[a][2] -= a0 * f1 - a1 * f0;
    double* tD = s.tau[e->d];
    tD[0] += -F * (d[1] * r[2] - d[2] * r[1]);
    tD[1] += -F * (d[2] * r[0] - d[0] * r[2]);
    tD[2] += -F * (d[0] * r[1] - d[1] * r[0]);
  }
}

/// Every class's rows (class C: input C & 4, switching C & 2, damped C & 1; rows of class C from
/// begin[C] to begin[C + 1]).
template <typename ARow, typename DRow, typename Points, std::size_t... C>
void allRows(std::index_sequence<C...>, const ARow* ar, const int* ab, const DRow* dr, const int* db, const Points& K,
             const double* w_in, const double* wdot_in, double veps, Evaluation& ev, Sums& s) {
  (axisRows<(C & 4) != 0, (C & 2) != 0, (C & 1) != 0>(ar + ab[C], ar + ab[C + 1], K, w_in, wdot_in, veps, ev, s), ...);
  (directionRows<(C & 2) != 0, (C & 1) != 0>(dr + db[C], dr + db[C + 1], K, veps, ev, s), ...);
}
}  // namespace

// ------------------------------------------------------------------ dynamics

void CompiledModel::evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& qd, Evaluation& ev,
                             const RailInputs* frozen) const {
  ++evaluations_;
  ev.q = q.head<kN>();
  ev.qd = qd.head<kN>();
  double w_in[kNoInput + 1], wdot_in[kNoInput + 1];
  inputTable(frozen ? *frozen : track_.at(t), frozen != nullptr, w_in, wdot_in);
  Poses P;
  poses(ev.q, ev.qd, P);
  PointKinematics K;
  pointKinematics<true>(P, K);

  Sums S;
  for (int b = 0; b <= kNB; ++b)
    for (int c = 0; c < 3; ++c) S.f[b][c] = S.tau[b][c] = 0.0;
  for (int b = 0; b < kNB; ++b) {
    if (gravity_on_) S.f[b][2] = -bodies_[b].mass * gravity_in_per_s2_;
    ev.cg_z[b] = P.p[b][2];
  }
  auto& f = S.f;
  auto& tau = S.tau;
  // the point pairs class by class, each loop without the others' branches
  allRows(std::make_index_sequence<kClasses>{}, axis_rows_.data(), axis_class_begin_, direction_rows_.data(),
          direction_class_begin_, K, w_in, wdot_in, veps_, ev, S);
  for (int row : angular_rows_) {
    const Deflection& d = rows_[row];
    // theta = body-fixed X-Y-Z angles of R_TB (Simbody's convertRotationToBodyFixedXYZ); the
    // spring needs theta_c and row c of N(theta), thetadot = N w_rel (calcNForBodyXYZInParentFrame):
    //   row 0: (1, s0 s1 / c1, -c0 s1 / c1),  row 2: (0, -s0 / c1, c0 / c1)
    const Matrix3d& R_GT = P.R[d.pair.a];
    const Matrix3d R_TB = R_GT.transpose() * P.R[d.pair.b];
    const double s1 = R_TB(0, 2), c1 = std::sqrt(R_TB(0, 0) * R_TB(0, 0) + R_TB(0, 1) * R_TB(0, 1));
    const double s0 = -R_TB(1, 2) / c1, c0 = R_TB(2, 2) / c1;
    double g = 0.0;
    Vector3d n_T;   // dg/dw_rel in the truck frame
    if (d.angle_axis == 0) {   // pitch: g = theta_X
      g = std::atan2(-R_TB(1, 2), R_TB(2, 2));
      n_T = Vector3d(1.0, s0 * s1 / c1, -c0 * s1 / c1);
    } else {                   // yaw: g = -theta_Z
      g = -std::atan2(-R_TB(0, 1), R_TB(0, 0));
      n_T = -Vector3d(0.0, -s0 / c1, c0 / c1);
    }
    const double gdot = n_T.dot(R_GT.transpose() * (P.w[d.pair.b] - P.w[d.pair.a]));
    const RowLaw law{d.k, d.c, d.f0, d.switching, d.spring_on, d.damper_on};
    const double F = applyLaw<false, true>(law, row, g, gdot, veps_, ev, S.P_diss);
    if (F == 0.0) continue;
    const Vector3d tB = -F * (R_GT * n_T);   // tau_B = -M R_GT n_T on the bolster, the opposite on the truck
    for (int c = 0; c < 3; ++c) {
      tau[d.pair.b][c] += tB[c];
      tau[d.pair.a][c] -= tB[c];
    }
  }

  // Newton-Euler projected on the coordinates: M qdd = sum Jv^T (f - m av0) + Jw^T (tau - I aw0 - w x I w),
  // by blocks over the Jacobians' structural non-zeros (compiled/BlockProjection.h)
  blocks::MassBlocks M;
  M.clear();
  double T = 0.0;
  auto project = [&](auto body_index) {
    constexpr int b = decltype(body_index)::value;
    const generated::BodyKinematics& kin = P.kin[b];
    const Body& body = bodies_[b];
    const Matrix3d I = P.R[b] * body.inertia.asDiagonal() * P.R[b].transpose();
    const Vector3d Iw = I * P.w[b];
    const Vector3d fv = Vector3d(f[b][0], f[b][1], f[b][2]) - body.mass * Vector3d(kin.av0[0], kin.av0[1], kin.av0[2]);
    const Vector3d fw = Vector3d(tau[b][0], tau[b][1], tau[b][2]) - I * Vector3d(kin.aw0[0], kin.aw0[1], kin.aw0[2]) -
                        P.w[b].cross(Iw);
    T += 0.5 * (body.mass * P.v[b].squaredNorm() + P.w[b].dot(Iw));
    blocks::BodyProjection<b> p;   // every field set here or by addTo (I Jw): not zeroed first
    p.Jv = kin.Jv;
    p.Jw = kin.Jw;
    p.mass = body.mass;
    for (int r = 0; r < 3; ++r) {
      p.fv[r] = fv[r];
      p.fw[r] = fw[r];
      for (int c = 0; c < 3; ++c) p.I[r][c] = I(r, c);
    }
    p.addTo(M);
  };
  project(std::integral_constant<int, Car>{});
  project(std::integral_constant<int, BolsterFront>{});
  project(std::integral_constant<int, BolsterRear>{});
  project(std::integral_constant<int, TruckFront>{});
  project(std::integral_constant<int, TruckRear>{});
  project(std::integral_constant<int, Freight>{});
  static_assert(kNB == 6, "one projection per body");
  if (!blocks::solve(M, ev.qdd.data()))
    throw Error("compiled: the mass matrix is not positive definite at t = " + std::to_string(t) +
                " s (check the vehicle's masses and inertias)");

  // the car body's accelerations (channels): a = Jv qdd + Jv' qd, alpha = Jw qdd + Jw' qd
  {
    const generated::BodyKinematics& kin = P.kin[Car];
    double a[3] = {kin.av0[0], kin.av0[1], kin.av0[2]}, al[3] = {kin.aw0[0], kin.aw0[1], kin.aw0[2]};
    blocks::jacobianTimes<Car, false>(kin.Jv, ev.qdd.data(), a);
    blocks::jacobianTimes<Car, true>(kin.Jw, ev.qdd.data(), al);
    ev.car_a = Vector3d(a[0], a[1], a[2]);
    ev.car_alpha = Vector3d(al[0], al[1], al[2]);
    ev.car_w = P.w[Car];
    ev.car_R = P.R[Car];
  }
  ev.kinetic_energy_in_lb = T;
  ev.dissipated_power_in_lb_per_s = S.P_diss;
  ev.input_power_in_lb_per_s = S.P_in;
}

Eigen::Matrix<double, kN, kN> CompiledModel::massMatrix(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  // M = sum Jv^T m Jv + Jw^T I Jw, dense over all Jacobian entries (evaluate() takes the blocks and
  // the structural non-zeros; this is the plain reference, e.g. for the tests against Simbody)
  Poses P;
  for (auto& k : P.kin) k = generated::BodyKinematics{};   // the entries bodyKinematics leaves unwritten are 0
  const Vec qv = q.head<kN>(), zero = Vec::Zero();
  poses(qv, zero, P);
  Eigen::Matrix<double, kN, kN> M = Eigen::Matrix<double, kN, kN>::Zero();
  constexpr int C = generated::kMaxBodyCoordinates;
  for (int b = 0; b < kNB; ++b) {
    const Eigen::Map<const Eigen::Matrix<double, 3, C, Eigen::RowMajor>> Jv(P.kin[b].Jv), Jw(P.kin[b].Jw);
    const Matrix3d I = P.R[b] * bodies_[b].inertia.asDiagonal() * P.R[b].transpose();
    const int* idx = generated::kBodyCoordinates[b];
    for (int i = 0; i < generated::kBodyNumCoordinates[b]; ++i)
      for (int j = 0; j < generated::kBodyNumCoordinates[b]; ++j)
        M(idx[i], idx[j]) += bodies_[b].mass * Jv.col(i).dot(Jv.col(j)) + Jw.col(i).dot(I * Jw.col(j));
  }
  return M;
}

// ------------------------------------------------------------------ Engine interface

Eigen::VectorXd CompiledModel::stateAtRest(const Eigen::VectorXd& q) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(stateSize());
  y.head(kN) = q.head(kN);
  return y;
}

void CompiledModel::derivative(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
  Evaluation& ev = last_;
  evaluate(t, y.head(kN), y.segment(kN, kN), ev);
  last_t_ = t;
  last_y_ = y;
  last_valid_ = true;
  ydot.resize(stateSize());
  ydot.head(kN) = ev.qd;
  ydot.segment(kN, kN) = ev.qdd;
  ydot[2 * kN] = ev.dissipated_power_in_lb_per_s;
  ydot[2 * kN + 1] = ev.input_power_in_lb_per_s;
  if (!ydot.allFinite())
    throw Error("compiled: the state derivative is not finite at t = " + std::to_string(t) +
                " s (the run diverged)");
}

bool CompiledModel::isLastDerivativePoint(double t, const Eigen::VectorXd& y) const {
  // the integrator's last stage is its accepted step's end, where the run then asks for the
  // channels on the dense output: the same state to round-off (1e-13 relative)
  if (!last_valid_ || t != last_t_ || y.size() != last_y_.size()) return false;
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if (std::fabs(y[i] - last_y_[i]) > 1e-13 * std::max(1.0, std::fabs(y[i]))) return false;
  return true;
}

Eigen::VectorXd CompiledModel::accelerationsAt(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const RailInputs& frozen) {
  Evaluation ev;
  evaluate(0.0, q, qd, ev, &frozen);
  return ev.qdd;
}

Eigen::VectorXd CompiledModel::staticEquilibrium(const RailInputs& inputs) {
  // the generalized forces at rest with the inputs frozen, M qdd (no velocity terms at rest)
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(kN);
  Evaluation ev;
  auto residual = [&](const Eigen::VectorXd& q) {
    evaluate(0.0, q, zero, ev, &inputs);
    return Eigen::VectorXd(massMatrix(q) * ev.qdd);
  };
  return solver::solveStaticEquilibrium(residual, kN, 1e-9 * bodies_[Car].weight_lb, "compiled", coordinateNames(),
                                        likelyParametersFor);
}

void CompiledModel::witnesses(double t, const Eigen::VectorXd& y, Eigen::VectorXd& w) {
  w.resize(numWitnesses());
  if (isLastDerivativePoint(t, y)) {   // a step's end: its last stage's deflections
    for (int i = 0; i < numWitnesses(); ++i) w[i] = last_.g[witness_rows_[i]];
    return;
  }
  // the switching deflections alone (no velocities, forces or solve), as evaluate() measures them
  Poses P;
  const Vec q = y.head<kN>(), zero = Vec::Zero();
  poses(q, zero, P);
  PointKinematics K;
  pointKinematics<false>(P, K);
  double w_in[kNoInput + 1], wdot_in[kNoInput + 1];
  inputTable(track_.at(t), false, w_in, wdot_in);
  w.resize(numWitnesses());
  for (int i = 0; i < numWitnesses(); ++i) {
    const WitnessSlot& s = witness_slots_[i];
    if (s.axis) {
      const AxisRow& e = axis_rows_[s.index];
      w[i] = axisDeflection(e, K) - e.input_sign * w_in[e.input];
    } else {
      double r[3];
      w[i] = directionDeflection(direction_rows_[s.index], K, r);
    }
  }
}

double CompiledModel::potentialEnergy(const Evaluation& ev) const {
  // gravity's from the free CG heights, then the engaged springs' 1/2 k g^2 in row order
  double V = 0.0;
  for (int b = 0; b < kNB; ++b) V += bodies_[b].weight_lb * (ev.cg_z[b] - bodies_[b].cg_z_free_in);
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r)
    if (rows_[r].spring_on && ev.engaged[r]) V += 0.5 * rows_[r].k * ev.g[r] * ev.g[r];
  return V;
}

void CompiledModel::setForceGroupEnabled(const std::string& name, bool enabled) {
  const ForceGroup group = parseForceGroup(name);   // throws for an unknown name
  last_valid_ = false;
  if (group == ForceGroup::Gravity) {
    gravity_on_ = enabled;
    return;
  }
  const std::vector<std::string>& prefixes = multibodyElementPrefixes(group);   // as the Simbody engine's
  int matched = 0;
  for (std::size_t e = 0; e < element_names_.size(); ++e)
    for (const auto& p : prefixes)
      if (element_names_[e].rfind(p, 0) == 0) {
        element_on_[e] = enabled;
        ++matched;
      }
  if (matched == 0)
    throw Error(std::string("compiled: force group '") + forceGroupName(group) + "' matches no element");
  for (Deflection& d : rows_) {
    d.spring_on = element_on_[d.element] != 0;
    d.damper_on = element_on_[d.damper_element >= 0 ? d.damper_element : d.element] != 0;
  }
  buildPlan();
}

void CompiledModel::channels(double t, const Eigen::VectorXd& y, std::vector<double>& out) {
  const bool reuse = isLastDerivativePoint(t, y);   // a step's end: its last stage's evaluation
  if (!reuse) evaluate(t, y.head(kN), y.segment(kN, kN), sample_);
  const Evaluation& ev = reuse ? last_ : sample_;
  channels::ChannelInputs in;
  for (int i = 0; i < kN; ++i) in.q[i] = ev.q[i];
  for (int c = 0; c < channels::kChannelElements; ++c) {
    const ChannelSource& src = channel_rows_[c];
    if (src.b >= 0)   // a lateral spring pair
      in.elements[c] = channels::ElementState{0.5 * (ev.g[src.a] + ev.g[src.b]),
                                              ev.spring_force[src.a] + ev.spring_force[src.b], true};
    else
      in.elements[c] = channels::ElementState{ev.g[src.a], ev.spring_force[src.a], ev.engaged[src.a]};
  }
  in.travel_to_solid_in = travel_to_solid_in_;
  // T5000 points (exact): a = a_cg + alpha x r + w x (w x r); vertical at the ends, paper lateral (-X) above
  for (int k = 0; k < 6; ++k) {
    const Vector3d r = ev.car_R * t5000_points_[k];
    const Vector3d a = ev.car_a + ev.car_alpha.cross(r) + ev.car_w.cross(ev.car_w.cross(r));
    in.t5000_accel_in_per_s2[k] = k < 2 ? a[2] : -a[0];
  }
  channels::assemblePaperStateChannels(in, ev.qdd.data(), ev.kinetic_energy_in_lb, potentialEnergy(ev), y.data(),
                                       static_cast<std::size_t>(y.size()), freight_channels_, out);
}

}  // namespace railcar::compiled
