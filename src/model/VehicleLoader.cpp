#include "model/VehicleLoader.h"

#include "core/YamlReader.h"

namespace railcar {

namespace {

using yaml::YamlMap;

constexpr const char* kSchema = "railcar-vehicle-1";

// Units as shown in messages.
constexpr const char* kLb = "lb";
constexpr const char* kIn = "in";
constexpr const char* kInertia = "lb*in*s^2";
constexpr const char* kStiffness = "lb/in";
constexpr const char* kRotationalStiffness = "in*lb/rad";
constexpr const char* kDampingCoefficient = "lb*s/in";

// Geometry: every length, offset and radius is a distance whose direction is
// fixed by the key's name (above, below, from, lateral, ...), so it must be > 0;
// a zero arm would also remove the stiffness it carries (singular modes).

CarBodyParameters readCarBody(YamlMap& m) {
  CarBodyParameters c{};
  c.weight_lb = m.positive("weight_lb", kLb);
  c.roll_inertia_lb_in_s2 = m.positive("roll_inertia_lb_in_s2", kInertia);
  c.pitch_inertia_lb_in_s2 = m.positive("pitch_inertia_lb_in_s2", kInertia);
  c.yaw_inertia_lb_in_s2 = m.positive("yaw_inertia_lb_in_s2", kInertia);
  c.cg_above_centerplate_in = m.positive("cg_above_centerplate_in", kIn);
  c.cg_above_rail_in = m.positive("cg_above_rail_in", kIn);
  return c;
}

BolsterParameters readBolster(YamlMap& m) {
  BolsterParameters b{};
  b.weight_lb = m.positive("weight_lb", kLb);
  b.roll_inertia_lb_in_s2 = m.positive("roll_inertia_lb_in_s2", kInertia);
  b.pitch_inertia_lb_in_s2 = m.positive("pitch_inertia_lb_in_s2", kInertia);
  b.yaw_inertia_lb_in_s2 = m.positive("yaw_inertia_lb_in_s2", kInertia);
  b.centerplate_above_cg_in = m.positive("centerplate_above_cg_in", kIn);
  b.spring_longitudinal_offset_in = m.positive("spring_longitudinal_offset_in", kIn);
  b.spring_lateral_offset_in = m.positive("spring_lateral_offset_in", kIn);
  return b;
}

TruckParameters readTruck(YamlMap& m) {
  TruckParameters t{};
  t.weight_lb = m.positive("weight_lb", kLb);
  t.roll_inertia_lb_in_s2 = m.positive("roll_inertia_lb_in_s2", kInertia);
  t.pitch_inertia_lb_in_s2 = m.positive("pitch_inertia_lb_in_s2", kInertia);
  t.yaw_inertia_lb_in_s2 = m.positive("yaw_inertia_lb_in_s2", kInertia);
  t.spring_seat_above_cg_in = m.positive("spring_seat_above_cg_in", kIn);
  t.spring_longitudinal_offset_in = m.positive("spring_longitudinal_offset_in", kIn);
  t.axle_spacing_in = m.positive("axle_spacing_in", kIn);
  t.cg_above_rail_in = m.positive("cg_above_rail_in", kIn);
  t.track_spring_lateral_offset_in = m.positive("track_spring_lateral_offset_in", kIn);
  return t;
}

CenterPlateParameters readCenterPlate(YamlMap& m) {
  CenterPlateParameters c{};
  c.radius_in = m.positive("radius_in", kIn);
  c.stiffness_lb_per_in = m.positive("stiffness_lb_per_in", kStiffness);
  c.contact = m.choice<ContactLaw>(
      "contact", {{"two_sided", ContactLaw::TwoSided}, {"compression_only", ContactLaw::CompressionOnly}});
  return c;
}

SideBearingParameters readSideBearing(YamlMap& m) {
  SideBearingParameters s{};
  s.lateral_offset_in = m.positive("lateral_offset_in", kIn);
  s.static_clearance_in = m.nonNegative("static_clearance_in", kIn);  // 0: bearings in contact
  s.stiffness_lb_per_in = m.positive("stiffness_lb_per_in", kStiffness);
  return s;
}

SuspensionParameters readSuspension(YamlMap& m) {
  SuspensionParameters s{};
  s.vertical_stiffness_lb_per_in = m.positive("vertical_stiffness_lb_per_in", kStiffness);
  s.lateral_stiffness_lb_per_in = m.positive("lateral_stiffness_lb_per_in", kStiffness);
  s.travel_to_solid_in = m.positive("travel_to_solid_in", kIn);  // 0 would mean springs already solid
  s.bottoming_stiffness_lb_per_in = m.positive("bottoming_stiffness_lb_per_in", kStiffness);
  s.gib_clearance_in = m.nonNegative("gib_clearance_in", kIn);  // 0: gibs in contact
  s.gib_stiffness_lb_per_in = m.positive("gib_stiffness_lb_per_in", kStiffness);
  s.yaw_stiffness_in_lb_per_rad = m.positive("yaw_stiffness_in_lb_per_rad", kRotationalStiffness);
  s.pitch_stiffness_in_lb_per_rad = m.positive("pitch_stiffness_in_lb_per_rad", kRotationalStiffness);
  return s;
}

/// f of C-1: a positive number in Hz, or `rail_joint_passing`, stored as 0.0
/// ("use V/RL of the run", VehicleParameters.h).
double readEquivalentFrequency(YamlMap& m) {
  const std::string key = "equivalent_frequency_hz";
  const std::optional<YAML::Node> node = m.value(key);
  if (!node) return 0.0;
  if (node->IsScalar() && node->Scalar() == "rail_joint_passing") return 0.0;
  const std::optional<double> frequency = yaml::parseNumber(*node);
  if (frequency && yaml::satisfies(*frequency, yaml::Bound::Positive)) return *frequency;
  m.reportError(key, "expected a positive number (Hz) or rail_joint_passing, got " +
                         yaml::describe(*node));
  return 0.0;
}

DampingParameters readDamping(YamlMap& m) {
  DampingParameters d{};
  d.model = m.choice<DampingModel>(
      "model", {{"viscous", DampingModel::Viscous}, {"coulomb", DampingModel::Coulomb}});
  d.wedge_friction_force_lb = m.positive("wedge_friction_force_lb", kLb);
  d.equivalent_amplitude_in = m.positive("equivalent_amplitude_in", kIn);  // divides in C = 4F/(pi w A)
  d.equivalent_frequency_hz = readEquivalentFrequency(m);
  d.lateral_to_vertical_ratio = m.nonNegative("lateral_to_vertical_ratio", "");
  // Divides in tanh(v/v_eps).
  d.coulomb_regularization_velocity_in_per_s =
      m.positive("coulomb_regularization_velocity_in_per_s", "in/s");
  return d;
}

TrackParameters readTrack(YamlMap& m) {
  TrackParameters t{};
  t.vertical_stiffness_lb_per_in = m.positive("vertical_stiffness_lb_per_in", kStiffness);
  t.lateral_stiffness_lb_per_in = m.positive("lateral_stiffness_lb_per_in", kStiffness);
  t.rail_length_in = m.positive("rail_length_in", kIn);
  t.truck_center_distance_in = m.positive("truck_center_distance_in", kIn);
  t.wheel_contact = m.choice<ContactLaw>(
      "wheel_contact", {{"two_sided", ContactLaw::TwoSided}, {"compression_only", ContactLaw::CompressionOnly}});
  return t;
}

FreightParameters readFreight(YamlMap& m) {
  FreightParameters f{};
  f.weight_lb = m.positive("weight_lb", kLb);
  f.cushion_stiffness_lb_per_in = m.positive("cushion_stiffness_lb_per_in", kStiffness);
  f.cushion_damping_lb_s_per_in = m.nonNegative("cushion_damping_lb_s_per_in", kDampingCoefficient);
  return f;
}

CouplerParameters readCoupler(YamlMap& m) {
  CouplerParameters c{};  // 0 and 0: no coupler (listing KC=0., CC=0.)
  c.stiffness_lb_per_in = m.nonNegative("stiffness_lb_per_in", kStiffness);
  c.damping_lb_s_per_in = m.nonNegative("damping_lb_s_per_in", kDampingCoefficient);
  return c;
}

OutputPointParameters readOutputPoints(YamlMap& m) {
  OutputPointParameters o{};
  o.roof_above_cg_in = m.positive("roof_above_cg_in", kIn);
  o.floor_below_cg_in = m.positive("floor_below_cg_in", kIn);
  o.end_from_cg_in = m.positive("end_from_cg_in", kIn);
  return o;
}

/// Relations between values that no single range can express.
void checkGeometry(const VehicleParameters& p) {
  if (!(p.track.truck_center_distance_in > p.truck.axle_spacing_in))
    throw InputError(p.source_file, "track.truck_center_distance_in",
                     "expected a number > truck.axle_spacing_in = " +
                         yaml::formatNumber(p.truck.axle_spacing_in) +
                         " (the trucks would overlap), got " +
                         yaml::formatNumber(p.track.truck_center_distance_in));
  if (!(p.side_bearing.lateral_offset_in > p.centerplate.radius_in))
    throw InputError(p.source_file, "side_bearing.lateral_offset_in",
                     "expected a number > centerplate.radius_in = " +
                         yaml::formatNumber(p.centerplate.radius_in) +
                         " (the side bearings would be inside the center plate), got " +
                         yaml::formatNumber(p.side_bearing.lateral_offset_in));
}

}  // namespace

VehicleParameters loadVehicle(const std::string& path) {
  YamlMap root = YamlMap::document(yaml::loadYamlFile(path), path);
  root.requireSchema(kSchema);
  VehicleParameters p{};
  p.source_file = path;
  p.name = root.string("name");
  p.gravity_in_per_s2 = root.positive("gravity_in_per_s2", "in/s^2");
  p.carbody = root.section("carbody", readCarBody);
  p.bolster = root.section("bolster", readBolster);
  p.truck = root.section("truck", readTruck);
  p.centerplate = root.section("centerplate", readCenterPlate);
  p.side_bearing = root.section("side_bearing", readSideBearing);
  p.suspension = root.section("suspension", readSuspension);
  p.damping = root.section("damping", readDamping);
  p.track = root.section("track", readTrack);
  p.freight = root.section("freight", readFreight);
  p.coupler = root.section("coupler", readCoupler);
  p.output_points = root.section("output_points", readOutputPoints);
  root.finish();
  checkGeometry(p);
  return p;
}

}  // namespace railcar
