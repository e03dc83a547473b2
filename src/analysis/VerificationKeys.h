#pragma once
// The one table of a study verification's keys: the "verification" block a study writes when its
// governing cases are rerun on a reference engine (`railcar sweep --verify-with`, sweep.json;
// `railcar regimes --verify-with`, results.json; docs/cli.md "Verification by a reference
// engine"). Both writers (analysis/SweepVerification.cpp, studies/RegimeVerification.cpp) name a
// key by its enumerator and compute a relative difference with relativeDifference(), so the two
// blocks read alike. The test VerificationKeys.DocumentedInCliMd checks that docs/cli.md names each.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace railcar::analysis {

enum class VerificationKey {
  Engine,                    // the verifying (reference) engine
  Cases,                     // the rerun cases, most critical first
  MaxRelDiff,                // the largest rel_diff over the cases
  WorstSpeedMph,             // the speed of that largest difference
  WorstMetric,               // the metric (sweep) or criterion (regimes) of it
  SpeedMph,                  // a case's speed
  Metrics,                   // a sweep case's headline metrics
  Value,                     // the study engine's value
  Reference,                 // the reference engine's value
  RelDiff,                   // |value - reference| / max(|reference|, 1e-12)
  Branch,                    // a --direction sweep's case: "up" or "down"
  Regime,                    // a regime case: the regime's name
  Criterion,                 // a regime case: the governing criterion (on the study engine)
  Unit,                      // a regime case: the criterion's unit
  NormalizedMargin,          // a regime case: margin / limit on the study engine
  ReferenceNormalizedMargin, // ... of the same criterion on the reference engine
  ReferenceGoverning,        // the reference engine's own governing criterion of the case
  Pass,                      // the case's verdict on the study engine
  ReferencePass,             // the case's verdict on the reference engine
  Agrees,                    // pass == reference_pass
  VerdictsAgree,             // every verified case agrees
  VerdictFlips,              // the number of cases whose verdict differs
  WorstRegime                // the regime of the largest difference
};

struct VerificationKeyInfo {
  VerificationKey key;
  const char* name;      // the JSON key
  const char* meaning;   // one line (docs/cli.md has the definitions)
};

/// Every key, in the enum's order.
const std::vector<VerificationKeyInfo>& verificationKeyTable();
/// The JSON key of `key`.
const char* verificationKeyName(VerificationKey key);

/// |value - reference| / max(|reference|, 1e-12): the relative difference every verification reports.
double relativeDifference(double value, double reference);

/// One compared quantity of one rerun case.
struct VerifiedMetric {
  std::string key;              // a SweepRow key (e.g. "max_roll_pp_deg") or a criterion id
  double value = 0.0;           // the study's engine
  double reference = 0.0;       // the verifying engine
  double rel_diff = 0.0;        // relativeDifference(value, reference)
};
/// {key, value, reference, relativeDifference(value, reference)}.
VerifiedMetric verifiedMetric(const std::string& key, double value, double reference);
/// {"value", "reference", "rel_diff"}.
nlohmann::json verifiedMetricJson(const VerifiedMetric& m);

}  // namespace railcar::analysis
