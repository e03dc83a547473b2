#pragma once
// Whether every value of an array is finite, in one branch-free sum that vectorizes: 0 x a
// finite value is 0, 0 x an infinity or a NaN is NaN, so the sum of the products is finite iff
// every value is. For the hot paths (each derivative, each step, each sample), where a loop of
// std::isfinite with an early exit does not vectorize; the caller names the bad value only after
// this says there is one.
#include <cmath>
#include <cstddef>

namespace railcar {

inline bool allFinite(const double* x, std::size_t n) {
  double zero = 0.0;
  for (std::size_t i = 0; i < n; ++i) zero += 0.0 * x[i];
  return std::isfinite(zero);
}

}  // namespace railcar
