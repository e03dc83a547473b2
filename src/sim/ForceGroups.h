#pragma once
// The force groups the acceleration audit attributes differences to, named alike in
// every engine (docs/crosscheck.md): each group is a kind of element of docs/model.md.
#include <string>
#include <vector>

namespace railcar {

inline const std::vector<std::string>& forceGroups() {
  static const std::vector<std::string> groups = {
      "center_plates",    // cp_*: K1, K2, K7, K8
      "side_bearings",    // sb_*: K5, K6, K11, K12 with GAP
      "spring_groups",    // vertical suspension springs K13..K20 and their bottoming KBOM
      "wedges",           // friction-wedge damping, vertical C13..C20 and lateral C13L..C20L
      "lateral_springs",  // K13L..K20L
      "gibs",             // KGIB with GIB
      "track_vertical",   // K21..K28
      "track_lateral",    // K21L..K28L
      "yaw_pitch_springs",  // KT24, KT35, KP24, KP35
      "freight_cushion",  // KF, CF
      "coupler",          // KC, CC
      "gravity"};         // the weights m_i g
  return groups;
}

}  // namespace railcar
