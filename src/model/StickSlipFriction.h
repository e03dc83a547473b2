#pragma once
// The stick-slip friction law of the wedge element (docs/damping.md D4): an elasto-plastic
// bristle model (Dupont, Hayward, Armstrong, Altpeter, IEEE TAC 47(5), 2002), with one state,
// the bristle deflection z (in), per friction contact.
//
//   z_ss = F_lim(z) / k_b      slip deflection for the limit of z's direction (lb, >= 0)
//   |z| < z_ss:  zdot = v (1 - alpha(z, v) |z| / z_ss),    F = k_b z + c_b zdot
//   alpha = 0                  if v z <= 0 or |z| <= beta z_ss (stick: zdot = v)
//         = 1/2 + 1/2 sin(pi (|z| - (1+beta) z_ss/2) / ((1-beta) z_ss))   for beta z_ss < |z| < z_ss
//   |z| >= z_ss: F = sign(z) k_b z_ss + c_b zdot_e (slip at the limit),
//                zdot = zdot_e - sign(z) (|z| - z_ss) / tau,  zdot_e = v if v z < 0 else 0
// where v is the rate of the wedge's deflection (in/s). Below beta F_lim the contact is purely
// elastic: a constant load below the limit produces no drift at all (true stick); at the limit
// the contact slides with F = F_lim. No sign function of v: no chatter at velocity reversals.
// The second branch is reached only when the limit falls under the bristle's force (a
// variable-damped wedge whose spring unloads): the force follows the limit at once, and the
// excess deflection relaxes with the time constant tau = 1 ms (bounded stiffness, whatever
// the limit; the ideal law's relaxation rate |v| / z_ss grows without bound as F_lim -> 0).
// Stored energy V = 1/2 k_b min(|z|, z_ss)^2; dissipated power F v - dV/dt, with
// dV/dt = k_b z zdot (first branch) or k_b z_ss dz_ss/dt = z_ss dF_lim/dt (second).
// The limit of a wedge (StickSlipLimits): F_lim = up0 + up_per_in max(-g, 0) for z >= 0 (an
// upstroke, extension), down0 + down_per_in max(-g, 0) for z < 0, g the wedge's deflection (in).
// Branch switches (witnesses(), docs/numerics.md "Event location"): zdot's formula changes where
// the loading slip branch (alpha > 0: v z > 0 and |z| > beta z_ss) is entered or left, and where
// |z| reaches z_ss; both engines locate these as events. (z's own sign switches the limit, which
// enters only through z_ss where |z| > beta z_ss: at z = 0 the law is smooth, no event.)
// Units: in, in/s, lb, lb/in, lb s/in, s. Valid: k_b > 0, c_b >= 0, 0 < beta < 1.
#include <algorithm>
#include <cmath>

namespace railcar {

/// The friction limit of one wedge as a function of its bristle's direction and its deflection g.
struct StickSlipLimits {
  double up_lb = 0.0, down_lb = 0.0;                    // at zero compression
  double up_lb_per_in = 0.0, down_lb_per_in = 0.0;      // per inch of compression (-g)

  /// The limit (lb) for the bristle deflection z (z >= 0: upstroke) at deflection g (in).
  double limit(double z, double g) const {
    const double c = std::max(-g, 0.0);
    return z >= 0.0 ? up_lb + up_lb_per_in * c : down_lb + down_lb_per_in * c;
  }
  /// Its rate along the motion (lb/s) at the deflection rate gdot (in/s).
  double limitRate(double z, double g, double gdot) const {
    if (-g <= 0.0) return 0.0;
    return -(z >= 0.0 ? up_lb_per_in : down_lb_per_in) * gdot;
  }
};

struct StickSlipLaw {
  double stiffness_lb_per_in = 1.0e5;     // k_b
  double damping_lb_s_per_in = 0.0;       // c_b
  double breakaway_fraction = 0.95;       // beta
  static constexpr double kRelaxationTime_s = 1.0e-3;   // tau (docs/damping.md D5)

  struct Result {
    double zdot = 0.0;                    // in/s
    double force_lb = 0.0;                // > 0 resists extension
    double stored_energy_in_lb = 0.0;
    double dissipated_power_in_lb_per_s = 0.0;
  };

  /// At deflection z (in), sliding rate v (in/s), the limit of z's direction `limit_lb` and
  /// its rate `limit_rate_lb_per_s` (dF_lim/dt along the motion; 0 for a constant limit).
  Result evaluate(double z, double v, double limit_lb, double limit_rate_lb_per_s) const {
    Result r;
    const double k = stiffness_lb_per_in, lim = std::max(limit_lb, 0.0), zss = lim / k, a = std::abs(z);
    if (a < zss) {
      r.zdot = v * (1.0 - alpha(a, v * z > 0.0, zss) * a / zss);
      r.force_lb = k * z + damping_lb_s_per_in * r.zdot;
      r.stored_energy_in_lb = 0.5 * k * z * z;
      r.dissipated_power_in_lb_per_s = r.force_lb * v - k * z * r.zdot;
    } else {
      const double s = z > 0.0 ? 1.0 : z < 0.0 ? -1.0 : 0.0;
      const double zdot_e = v * z < 0.0 ? v : 0.0;
      r.zdot = zdot_e - s * (a - zss) / kRelaxationTime_s;
      r.force_lb = s * lim + damping_lb_s_per_in * zdot_e;
      r.stored_energy_in_lb = 0.5 * k * zss * zss;
      r.dissipated_power_in_lb_per_s = r.force_lb * v - (lim > 0.0 ? zss * limit_rate_lb_per_s : 0.0);
    }
    return r;
  }

  /// The law on a wedge of limits L at deflection g (in), rate gdot (= v, in/s).
  Result evaluate(double z, double g, double gdot, const StickSlipLimits& L) const {
    return evaluate(z, gdot, L.limit(z, g), L.limitRate(z, g, gdot));
  }

  /// The branch switches as witnesses (sign changes, w < 0 against w >= 0), kNumWitnesses of them:
  ///   w[0] = min(v z, |z| - beta z_ss)   >= 0 exactly on the loading slip branch (alpha > 0)
  ///   w[1] = |z| - z_ss                   >= 0 on the limit branch
  /// With no limit (z_ss = 0: a variable-damped spring past its free length) there is no loading
  /// branch and w[0] = -1: z sits at 0 there (a sliding surface), where a v z witness would chatter.
  static constexpr int kNumWitnesses = 2;
  void witnesses(double z, double g, double gdot, const StickSlipLimits& L, double* w) const {
    const double zss = std::max(L.limit(z, g), 0.0) / stiffness_lb_per_in, a = std::abs(z);
    w[0] = zss > 0.0 ? std::min(gdot * z, a - breakaway_fraction * zss) : -1.0;
    w[1] = a - zss;
  }

  /// alpha for |z| = a, `loading` (v z > 0), slip deflection zss > a.
  double alpha(double a, bool loading, double zss) const {
    if (!loading) return 0.0;
    const double zba = breakaway_fraction * zss;
    if (a <= zba) return 0.0;
    constexpr double kPi = 3.14159265358979323846;
    return 0.5 + 0.5 * std::sin(kPi * (a - 0.5 * (zss + zba)) / (zss - zba));
  }
};

}  // namespace railcar
