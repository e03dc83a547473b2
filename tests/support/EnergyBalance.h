#pragma once
// The energy bookkeeping of a run with the standard channels (docs/model.md "Energy
// bookkeeping"): stored + dissipated - input work must stay at its initial value.
#include <algorithm>
#include <cmath>
#include <vector>

#include "output/TimeSeries.h"

namespace railcar::test_support {

inline double maxAbs(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m = std::max(m, std::fabs(v));
  return m;
}

struct EnergyBalance {
  double worst_imbalance_in_lb;   // max |E + V + D - W - (E0 + V0)|
  double dissipated_in_lb;        // max |D|, the scale of the balance
  double input_work_in_lb;        // max |W|
};

inline EnergyBalance energyBalance(const TimeSeries& s) {
  const auto& E = s.column("energy_kinetic_in_lb");
  const auto& V = s.column("energy_potential_in_lb");
  const auto& D = s.column("energy_dissipated_in_lb");
  const auto& W = s.column("energy_input_work_in_lb");
  double worst = 0.0;
  for (std::size_t i = 0; i < E.size(); ++i)
    worst = std::max(worst, std::fabs(E[i] + V[i] + D[i] - W[i] - (E[0] + V[0])));
  return {worst, maxAbs(D), maxAbs(W)};
}

}  // namespace railcar::test_support
