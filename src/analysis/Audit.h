#pragma once
// Acceleration-level cross-check of two engines (`railcar audit`), in the spirit of
// Drake's acrobot benchmark test: at random states near the static equilibrium, the
// same physical state is set in both engines and their generalized accelerations are
// compared degree of freedom by degree of freedom; each difference is attributed to
// the force groups of sim/ForceGroups.h by switching one group off at a time (the
// generalized forces add, so each group's share of the accelerations is exact), the
// rest to the inertia and velocity terms (mass matrix, gyroscopic terms).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/Engine.h"

namespace railcar::analysis {

struct AuditOptions {
  int states = 10;             // random states (besides the static equilibrium)
  double amplitude = 1e-6;     // perturbation of every q (in or rad) and qdot (in/s or rad/s)
  unsigned seed = 1;
  /// Compare only the part of the responses that is odd in the perturbation,
  /// (a(q0 + dq, dqd) - a(q0 - dq, -dqd)) / 2: the second-order terms cancel, so what is
  /// left is the first-order (linearized) difference plus third-order terms.
  bool first_order = false;
};

struct GroupShare {
  std::string group;           // a force group, or "inertia_and_velocity_terms"
  double rel_diff = 0.0;       // max over states of |its share of the difference| / scale
};

struct DofAudit {
  std::string dof;             // e.g. "carbody_roll" (q4)
  double rel_diff = 0.0;       // max |qdd_other - qdd_reference| / max |qdd_reference|
  double scale = 0.0;          // max |qdd_reference| over the states (in/s^2 or rad/s^2)
  std::vector<GroupShare> top_elements;   // largest shares first (at most 3)
};

struct AuditResult {
  std::string reference, other;
  AuditOptions options;
  double max_rel_diff = 0.0;
  /// Largest |qdd| of each engine at its own static equilibrium (should be ~0).
  double reference_static_accel = 0.0, other_static_accel = 0.0;
  std::vector<DofAudit> per_dof;
};

/// Both engines must be built for the same vehicle and scenario. Each is evaluated
/// about its own static equilibrium on level track, and the accelerations are the
/// responses to the perturbation (the equilibrium's own residual accelerations are
/// subtracted; with options.first_order, the odd part of the responses).
AuditResult runAudit(Engine& reference, Engine& other, const AuditOptions& options);

/// {"max_rel_diff": ..., "per_dof": [{"dof": NAME, "rel_diff": ..., "scale": ...,
/// "top_elements": [{"group": ..., "rel_diff": ...}, ...]}, ...], "reference", "other",
/// "states", "amplitude", "seed", "first_order", "reference_static_accel", "other_static_accel"}
nlohmann::json auditJson(const AuditResult& r);
std::string formatAuditTable(const AuditResult& r);

}  // namespace railcar::analysis
