#pragma once
// The force groups the acceleration audit attributes differences to, named alike in
// every engine (docs/crosscheck.md): each group is a kind of element of docs/model.md.
//
// A group is a ForceGroup (typed: a misspelt group does not compile, and each engine maps the
// groups to its elements in a switch compiled with -Werror=switch, so a group an engine misses
// does not compile either); its name, the string of audit.json and `railcar audit`, comes from
// the one table below. Engine::setForceGroupEnabled takes the name and goes through
// parseForceGroup(), which fails with the list of names; an engine throws too if a group's
// element-name prefixes match none of its elements (the engines' element tables out of step).
#include <array>
#include <string>
#include <vector>

namespace railcar {

enum class ForceGroup {
  CenterPlates,     // cp_*: K1, K2, K7, K8
  SideBearings,     // sb_*: K5, K6, K11, K12 with GAP
  SpringGroups,     // vertical suspension springs K13..K20 and their bottoming KBOM
  Wedges,           // friction-wedge damping, vertical C13..C20 and lateral C13L..C20L
  LateralSprings,   // K13L..K20L
  Gibs,             // KGIB with GIB
  TrackVertical,    // K21..K28
  TrackLateral,     // K21L..K28L
  YawPitchSprings,  // KT24, KT35, KP24, KP35
  FreightCushion,   // KF, CF
  Coupler,          // KC, CC
  Gravity,          // the weights m_i g
};

/// Every group, in the order of audit.json.
inline constexpr std::array<ForceGroup, 12> kForceGroups = {
    ForceGroup::CenterPlates,   ForceGroup::SideBearings,    ForceGroup::SpringGroups,   ForceGroup::Wedges,
    ForceGroup::LateralSprings, ForceGroup::Gibs,            ForceGroup::TrackVertical,  ForceGroup::TrackLateral,
    ForceGroup::YawPitchSprings, ForceGroup::FreightCushion, ForceGroup::Coupler,        ForceGroup::Gravity};

/// The group's name in outputs ("center_plates", ...).
constexpr const char* forceGroupName(ForceGroup g) {
  switch (g) {
    case ForceGroup::CenterPlates: return "center_plates";
    case ForceGroup::SideBearings: return "side_bearings";
    case ForceGroup::SpringGroups: return "spring_groups";
    case ForceGroup::Wedges: return "wedges";
    case ForceGroup::LateralSprings: return "lateral_springs";
    case ForceGroup::Gibs: return "gibs";
    case ForceGroup::TrackVertical: return "track_vertical";
    case ForceGroup::TrackLateral: return "track_lateral";
    case ForceGroup::YawPitchSprings: return "yaw_pitch_springs";
    case ForceGroup::FreightCushion: return "freight_cushion";
    case ForceGroup::Coupler: return "coupler";
    case ForceGroup::Gravity: return "gravity";
  }
  return "";
}

/// Names of kForceGroups, in its order.
inline const std::vector<std::string>& forceGroups() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (ForceGroup g : kForceGroups) n.push_back(forceGroupName(g));
    return n;
  }();
  return names;
}

/// The group named `name`; throws railcar::Error "unknown force group 'NAME' (expected: ...)".
ForceGroup parseForceGroup(const std::string& name);

/// The element-name prefixes of a group in the engines built from the Simbody model's element
/// table (src/simbody/SimbodyModel.cpp, src/compiled/CompiledModel.cpp: one element "cp_front" per
/// plate, "springs_*" per spring group with its bottoming, "wedge_*" vertical and lateral, ...);
/// empty for Gravity, which is no element.
const std::vector<std::string>& multibodyElementPrefixes(ForceGroup g);

}  // namespace railcar
