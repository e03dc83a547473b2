#pragma once
// The closed form's stick-slip friction wedges (damping.model friction_wedge, docs/damping.md D7):
// the bristle law of model/StickSlipFriction.h with one state z (in) per wedge, the Simbody
// engine's law, limits and state layout:
//
//   y = [q; qd; dissipated; input work; z_0..z_15],
//   z_(2 (4 end + 2 side + fa))      the vertical wedge END_SIDE_FA, on element susp_END_SIDE_FA
//   z_(2 (4 end + 2 side + fa) + 1)  the lateral wedge,            on element lat_END_FA
// with end front|rear = 0|1, side left|right = 0|1, fa fwd|aft = 0|1 (the order in which
// SimbodyModel adds its StickSlipWedge elements and so allocates their Z). The closed form lumps
// the two side frames' lateral springs into one element lat_END_FA; its two lateral bristles see
// the same deflection, and each adds its own force (the pair's force is their sum).
// Limits: model/WedgeDamping.h wedgeElementLimits (the same function as the Simbody engine's).
// Energy: each bristle's stored energy is potential energy, its dissipated power F v - dV/dt.
// Units: in, in/s, lb, in lb, in lb/s.
#include <functional>
#include <string>
#include <vector>

#include "model/StickSlipFriction.h"
#include "model/VehicleParameters.h"

namespace railcar::closedform {

class WedgeStates {
 public:
  static constexpr int kWedges = 16;   // 8 vertical + 8 lateral

  /// No wedges (viscous or coulomb damping).
  WedgeStates() = default;
  /// The vehicle's 16 stick-slip wedges; `element_index` maps an element name to its index.
  WedgeStates(const VehicleParameters& v, const std::function<int(const std::string&)>& element_index);

  int count() const { return static_cast<int>(wedges_.size()); }
  int numWitnesses() const { return StickSlipLaw::kNumWitnesses * count(); }
  /// The element each wedge acts on (in state order).
  int element(int i) const { return wedges_[i].element; }

  struct Totals {
    double stored_energy_in_lb = 0.0;
    double dissipated_power_in_lb_per_s = 0.0;
  };
  /// At the bristle deflections z (count()) and the elements' deflections g and rates gdot:
  /// adds each wedge's force to force_lb[its element] where damper_on[element] (the audit's
  /// masks), writes zdot (count()), and returns the stored energy and dissipated power.
  Totals evaluate(const double* z, const double* g, const double* gdot, const bool* damper_on, double* force_lb,
                  double* zdot) const;
  /// The law's branch-switch witnesses (StickSlipLaw::witnesses), kNumWitnesses per wedge in state order.
  void witnesses(const double* z, const double* g, const double* gdot, double* w) const;

 private:
  struct Wedge {
    int element;
    StickSlipLimits limits;
  };
  StickSlipLaw law_;
  std::vector<Wedge> wedges_;
};

}  // namespace railcar::closedform
