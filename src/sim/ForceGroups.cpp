#include "sim/ForceGroups.h"

#include "core/Error.h"

namespace railcar {

ForceGroup parseForceGroup(const std::string& name) {
  std::string expected;
  for (ForceGroup g : kForceGroups) {
    if (name == forceGroupName(g)) return g;
    expected += (expected.empty() ? "" : ", ") + std::string(forceGroupName(g));
  }
  throw Error("unknown force group '" + name + "' (expected: " + expected + ")");
}

const std::vector<std::string>& multibodyElementPrefixes(ForceGroup g) {
  static const std::vector<std::string> none, cp{"cp_"}, sb{"sb_"}, springs{"springs_"}, wedges{"wedge_"},
      lat{"lat_"}, gib{"gib_"}, track{"track_"}, tracklat{"tracklat_"}, yaw_pitch{"yaw_", "pitch_"},
      freight{"freight"}, coupler{"coupler"};
#pragma GCC diagnostic push
#pragma GCC diagnostic error "-Wswitch"   // every group has its elements here
  switch (g) {
    case ForceGroup::Gravity: return none;
    case ForceGroup::CenterPlates: return cp;
    case ForceGroup::SideBearings: return sb;
    case ForceGroup::SpringGroups: return springs;
    case ForceGroup::Wedges: return wedges;
    case ForceGroup::LateralSprings: return lat;
    case ForceGroup::Gibs: return gib;
    case ForceGroup::TrackVertical: return track;
    case ForceGroup::TrackLateral: return tracklat;
    case ForceGroup::YawPitchSprings: return yaw_pitch;
    case ForceGroup::FreightCushion: return freight;
    case ForceGroup::Coupler: return coupler;
  }
#pragma GCC diagnostic pop
  return none;
}

}  // namespace railcar
