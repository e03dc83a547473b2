#include "analysis/LateralToVertical.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace railcar::analysis {

std::vector<double> lateralToVertical(const std::vector<double>& lateral_lb, const std::vector<double>& vertical_lb,
                                      double vertical_floor_lb) {
  RAILCAR_CHECK(lateral_lb.size() == vertical_lb.size(), "L/V", "L and V differ in length");
  RAILCAR_CHECK(std::isfinite(vertical_floor_lb) && vertical_floor_lb > 0.0, "L/V",
                "the floor of V must be finite and positive");
  std::vector<double> r(lateral_lb.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    r[i] = std::fabs(lateral_lb[i]) / std::max(vertical_lb[i], vertical_floor_lb);
  return r;
}

}  // namespace railcar::analysis
