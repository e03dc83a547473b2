#pragma once
// Gib clearance (paper KGIB delta5..delta8; VGIB5..VGIB8): the gibs on the bolster ends stop
// its lateral travel relative to the side frames after the clearance GIB.
//
// Law: clearance spring on the gap g = GIB + d . (p_1 - p_2) - g_free along the track's
// lateral direction d (paper +x, fixed in ground, as the lateral springs), between the
// bolster's center-plate point (0, 0, +r2 from its CG) and the truck CG, as the paper's
// SAF = x2 - x4. "left" closes when the bolster moves toward +x relative to the truck
// (g = GIB - SAF), "right" when it moves toward -x (g = GIB + SAF). Closed while g < 0:
// F = k g, V = 1/2 k g^2; open: 0. Units: in, lb, lb/in.
// Valid: k >= 0, GIB >= 0, finite; throws railcar::Error.
#include "simbody/Frames.h"
#include "simbody/forces/PointClearance.h"

namespace railcar::simbody {

class GibClearance : public PointClearance {
 public:
  enum class Side { Left, Right };
  GibClearance(const std::string& name, const SimTK::MobilizedBody& bolster,
               const SimTK::Vec3& point_on_bolster, const SimTK::MobilizedBody& truck,
               const SimTK::Vec3& point_on_truck, Side side, double clearance_in,
               double stiffness_lb_per_in)
      : PointClearance(name, clearance_in, stiffness_lb_per_in) {
    requireNonNegative("suspension.gib_clearance_in", clearance_in);
    requireNonNegative("suspension.gib_stiffness_lb_per_in", stiffness_lb_per_in);
    const auto& ground = bolster.getMatterSubsystem().getGround();
    if (side == Side::Left)   // g = GIB - (x_bolster - x_truck)
      pair_ = PointPair(bolster, point_on_bolster, truck, point_on_truck, ground, paperLateral());
    else                      // g = GIB + (x_bolster - x_truck)
      pair_ = PointPair(truck, point_on_truck, bolster, point_on_bolster, ground, paperLateral());
  }
};

}  // namespace railcar::simbody
