#include "closedform/WedgeStates.h"

#include "model/WedgeDamping.h"

namespace railcar::closedform {

WedgeStates::WedgeStates(const VehicleParameters& v, const std::function<int(const std::string&)>& element_index)
    : law_{v.damping.stick_slip_stiffness_lb_per_in, v.damping.stick_slip_damping_lb_s_per_in,
           v.damping.stick_slip_breakaway_fraction} {
  const WedgeElementLimits L = wedgeElementLimits(v);
  const StickSlipLimits vertical{L.vertical.up_lb, L.vertical.down_lb, L.vertical_per_in.up_lb,
                                 L.vertical_per_in.down_lb};
  const StickSlipLimits lateral{L.lateral_lb, L.lateral_lb, 0.0, 0.0};
  for (const char* end : {"front", "rear"})
    for (const char* side : {"left", "right"})
      for (const char* fa : {"fwd", "aft"}) {
        wedges_.push_back({element_index(std::string("susp_") + end + "_" + side + "_" + fa), vertical});
        wedges_.push_back({element_index(std::string("lat_") + end + "_" + fa), lateral});
      }
}

WedgeStates::Totals WedgeStates::evaluate(const double* z, const double* g, const double* gdot,
                                          const bool* damper_on, double* force_lb, double* zdot) const {
  Totals t;
  for (int i = 0; i < count(); ++i) {
    const int k = wedges_[i].element;
    const StickSlipLaw::Result r = law_.evaluate(z[i], g[k], gdot[k], wedges_[i].limits);
    zdot[i] = r.zdot;
    if (!damper_on[k]) continue;
    force_lb[k] += r.force_lb;
    t.stored_energy_in_lb += r.stored_energy_in_lb;
    t.dissipated_power_in_lb_per_s += r.dissipated_power_in_lb_per_s;
  }
  return t;
}

void WedgeStates::witnesses(const double* z, const double* g, const double* gdot, double* w) const {
  for (int i = 0; i < count(); ++i) {
    const int k = wedges_[i].element;
    law_.witnesses(z[i], g[k], gdot[k], wedges_[i].limits, w + StickSlipLaw::kNumWitnesses * i);
  }
}

}  // namespace railcar::closedform
