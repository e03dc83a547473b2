#pragma once
// The standard output channels every engine produces, in CSV column order
// (after time_s). Units are in every name; docs/model.md "Output channels"
// defines each one. Sign conventions: forces are compression positive unless
// the name says otherwise; x is positive toward the left rail, z up.
#include <string>
#include <vector>

namespace railcar::channels {

// Generalized coordinates q1..q27 (angles in degrees), paper order.
inline const std::vector<std::string>& coordinateNames() {
  static const std::vector<std::string> names = {
      "carbody_lateral_in",        "carbody_longitudinal_in", "carbody_vertical_in",
      "carbody_roll_deg",          "carbody_pitch_deg",       "carbody_yaw_deg",
      "bolster_front_vertical_in", "bolster_front_roll_deg",  "bolster_front_pitch_deg",
      "bolster_front_yaw_deg",     "bolster_rear_vertical_in", "bolster_rear_roll_deg",
      "bolster_rear_pitch_deg",    "bolster_rear_yaw_deg",    "truck_front_lateral_in",
      "truck_front_vertical_in",   "truck_front_roll_deg",    "truck_front_pitch_deg",
      "truck_front_yaw_deg",       "truck_rear_lateral_in",   "truck_rear_vertical_in",
      "truck_rear_roll_deg",       "truck_rear_pitch_deg",    "truck_rear_yaw_deg",
      "freight_lateral_in",        "freight_longitudinal_in", "freight_vertical_in"};
  return names;
}

// Reactions and loads (CPLATE, DELGAP, CAL), spring compressions, switch states
// (1 = clearance closed / spring solid), accelerations (T5000, freight), energies.
inline const std::vector<std::string>& derivedNames() {
  static const std::vector<std::string> names = {
      // CPLATE: net vertical reaction of each center plate, compression positive, 0 while separated
      "centerplate_front_lb", "centerplate_rear_lb",
      // DELGAP: side-bearing reactions, compression positive
      "sidebearing_front_left_lb", "sidebearing_front_right_lb",
      "sidebearing_rear_left_lb", "sidebearing_rear_right_lb",
      // side-bearing clearances (in; negative while the bearing is compressed)
      "sidebearing_front_left_clearance_in", "sidebearing_front_right_clearance_in",
      "sidebearing_rear_left_clearance_in", "sidebearing_rear_right_clearance_in",
      // CAL: lateral force of the truck on the bolster (springs + gibs), positive toward +x (left)
      "bolster_front_lateral_lb", "bolster_rear_lateral_lb",
      // wheel loads (track spring forces), compression positive, 0 while lifted
      "wheel_front_lead_left_lb", "wheel_front_lead_right_lb",
      "wheel_front_trail_left_lb", "wheel_front_trail_right_lb",
      "wheel_rear_lead_left_lb", "wheel_rear_lead_right_lb",
      "wheel_rear_trail_left_lb", "wheel_rear_trail_right_lb",
      // CAL: two-wheel totals per truck side (the paper's "left front, total - 2 wheels")
      "wheels_front_left_lb", "wheels_front_right_lb", "wheels_rear_left_lb", "wheels_rear_right_lb",
      // spring-group compressions from the free length (listing DP35..DP80: RF, RR, LF, LR)
      "spring_front_right_compression_in", "spring_rear_right_compression_in",
      "spring_front_left_compression_in", "spring_rear_left_compression_in",
      // clearance switches delta1..delta12 (1 = engaged)
      "sidebearing_front_left_closed", "sidebearing_front_right_closed",      // delta1, delta2
      "sidebearing_rear_left_closed", "sidebearing_rear_right_closed",        // delta3, delta4
      "gib_front_left_closed", "gib_front_right_closed",                      // delta5, delta6
      "gib_rear_left_closed", "gib_rear_right_closed",                        // delta7, delta8
      "spring_front_left_solid", "spring_front_right_solid",                  // delta9, delta10
      "spring_rear_left_solid", "spring_rear_right_solid",                    // delta11, delta12
      // T5000 car-body accelerations at the ends (front = A end, +y), roof and floor, and at the CG
      "carbody_front_vertical_accel_g", "carbody_rear_vertical_accel_g",
      "carbody_front_roof_lateral_accel_g", "carbody_rear_roof_lateral_accel_g",
      "carbody_front_floor_lateral_accel_g", "carbody_rear_floor_lateral_accel_g",
      "carbody_cg_lateral_accel_g", "carbody_cg_vertical_accel_g",
      // freight element absolute accelerations
      "freight_lateral_accel_g", "freight_longitudinal_accel_g", "freight_vertical_accel_g",
      // energy bookkeeping (stored + dissipated - input work = constant)
      "energy_kinetic_in_lb", "energy_potential_in_lb", "energy_dissipated_in_lb",
      "energy_input_work_in_lb",
      // lateral track-spring force of each wheel (K21L..K28L): the force of the rail on the
      // wheel, positive toward +x (left); the L of the criteria's L/V (src/studies)
      "wheel_front_lead_left_lateral_lb", "wheel_front_lead_right_lateral_lb",
      "wheel_front_trail_left_lateral_lb", "wheel_front_trail_right_lateral_lb",
      "wheel_rear_lead_left_lateral_lb", "wheel_rear_lead_right_lateral_lb",
      "wheel_rear_trail_left_lateral_lb", "wheel_rear_trail_right_lateral_lb"};
  return names;
}

// The coordinates, then the derived channels (built once: the output path asks for it per sample).
inline const std::vector<std::string>& standardNames() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v = coordinateNames();
    v.insert(v.end(), derivedNames().begin(), derivedNames().end());
    return v;
  }();
  return all;
}

}  // namespace railcar::channels
