#pragma once
// The one place where the paper's frame and Simbody's meet (docs/simbody.md).
//
// The paper's frame is x left, y forward, z up (docs/model.md [choice 8]): left-handed.
// Simbody's ground frame is X = -x (right), Y = y (forward), Z = z (up), right-handed,
// with Z = 0 at the top of the rails, Y = 0 midway between the truck centers and X = 0 on
// the track centerline. Each body's angles are rotations about Simbody's axes with
//     theta_X = phi (pitch),  theta_Y = -psi (roll),  theta_Z = -alpha (yaw),
// in the body-fixed X-Y-Z sequence of Simbody's Gimbal for the bolsters and trucks, and in
// the body-fixed Z-Y-X sequence (yaw, roll, pitch) for the car body (SimbodyModel.h),
// so that the paper's small-angle statements hold: a point at lateral +a (left) moves down
// by a psi, a point at height +h moves left by h psi, a point at +d forward moves up by
// d phi and left by -d alpha (docs/model.md "Coordinates and sign conventions").
#include <SimTKcommon.h>

namespace railcar::simbody {

/// Paper vector (x left, y forward, z up) -> Simbody vector (X right, Y, Z).
inline SimTK::Vec3 fromPaper(double x, double y, double z) { return SimTK::Vec3(-x, y, z); }
inline SimTK::Vec3 fromPaper(const SimTK::Vec3& p) { return SimTK::Vec3(-p[0], p[1], p[2]); }
/// Simbody vector -> paper vector (the map is its own inverse).
inline SimTK::Vec3 toPaper(const SimTK::Vec3& v) { return SimTK::Vec3(-v[0], v[1], v[2]); }

/// Paper angles (psi roll, phi pitch, alpha yaw) -> Simbody body-fixed XYZ angles.
inline SimTK::Vec3 anglesFromPaper(double psi, double phi, double alpha) {
  return SimTK::Vec3(phi, -psi, -alpha);
}
/// Simbody body-fixed XYZ angles -> paper (psi, phi, alpha).
inline SimTK::Vec3 anglesToPaper(const SimTK::Vec3& theta) {
  return SimTK::Vec3(-theta[1], theta[0], -theta[2]);
}
inline SimTK::Rotation rotationFromXYZ(const SimTK::Vec3& theta) {
  return SimTK::Rotation(SimTK::BodyRotationSequence, theta[0], SimTK::XAxis, theta[1],
                         SimTK::YAxis, theta[2], SimTK::ZAxis);
}

/// The paper's lateral (+x, left) direction in Simbody's ground frame.
inline SimTK::UnitVec3 paperLateral() { return SimTK::UnitVec3(-1, 0, 0); }

}  // namespace railcar::simbody
