#pragma once
// Side bearing (paper K5 delta1, K6 delta2, K11 delta3, K12 delta4; V5, V6, V11, V12): a
// stiff pad on the bolster at lateral +-g1 under a pad of the car body, with a clearance.
//
// Law: clearance spring on the gap g = GAP + n . (p_car - p_bolster) - g_free, p_car =
// (+-g1, +-d1, -r1) from the car-body CG, p_bolster = (+-g1, 0, +r2) from the bolster CG
// (coincident at the free length, where the gap is GAP). n is the track's vertical (fixed
// in ground, no couple), for the reason given in CenterPlate.h. Closed while g < 0:
// F = k g (compressive), V = 1/2 k g^2; open: F = 0, V = 0. F and V are continuous at
// contact. Units: in, lb, lb/in. GAP is the free-length gap (docs/model.md [choice 2]).
// Valid: k >= 0, GAP >= 0, finite. Throws railcar::Error naming the element and parameter.
#include "simbody/Frames.h"
#include "simbody/forces/PointClearance.h"

namespace railcar::simbody {

class SideBearing : public PointClearance {
 public:
  SideBearing(const std::string& name, const SimTK::MobilizedBody& carbody,
              const SimTK::Vec3& pad_on_carbody, const SimTK::MobilizedBody& bolster,
              const SimTK::Vec3& pad_on_bolster, double free_gap_in, double stiffness_lb_per_in)
      : PointClearance(name, free_gap_in, stiffness_lb_per_in) {
    requireNonNegative("side_bearing free-length gap (in)", free_gap_in);
    requireNonNegative("side_bearing.stiffness_lb_per_in", stiffness_lb_per_in);
    pair_ = PointPair(bolster, pad_on_bolster, carbody, pad_on_carbody, bolster.getMatterSubsystem().getGround(),
                      SimTK::UnitVec3(0, 0, 1));
  }
};

}  // namespace railcar::simbody
