#pragma once
// L/V ratios of the criteria (docs/regimes.md "L/V"): |L| / V for a wheel or for a truck
// side (L and V summed over its two wheels), with V floored where it is near zero:
//   r = |L| / max(V, V_floor),   V_floor = floor_fraction x the static V.
// A wheel that unloads (V -> 0) while its lateral track spring still pushes would give an
// unbounded or undefined ratio; with the floor the ratio stays finite and grows with L, so
// such an instant scores high (never low) and the wheel-unloading criterion judges the
// unloading itself. Units: L and V in lb; r dimensionless.
// Throws railcar::Error for a size mismatch or a floor that is not finite and positive.
#include <vector>

namespace railcar::analysis {

std::vector<double> lateralToVertical(const std::vector<double>& lateral_lb, const std::vector<double>& vertical_lb,
                                      double vertical_floor_lb);

}  // namespace railcar::analysis
