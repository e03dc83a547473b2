#pragma once
// The paper's 27 generalized coordinates q1..q27 as indices, in its order (docs/model.md; the
// names are output/Channels.h coordinateNames()): car body x, y, z, psi, phi, alpha; the two
// bolsters z, psi, phi, alpha; the two side-frame/wheel-set assemblies x, z, psi, phi, alpha; the
// freight element x, y, z. One table for every engine that indexes the paper's state.
namespace railcar::paper {

enum Q : int {
  X1 = 0, Y1, Z1, PSI1, PHI1, ALPHA1, Z2, PSI2, PHI2, ALPHA2, Z3, PSI3, PHI3, ALPHA3,
  X4, Z4, PSI4, PHI4, ALPHA4, X5, Z5, PSI5, PHI5, ALPHA5, X6, Y6, Z6,
  kNumCoordinates
};
static_assert(kNumCoordinates == 27, "the paper's model has 27 degrees of freedom");

}  // namespace railcar::paper
