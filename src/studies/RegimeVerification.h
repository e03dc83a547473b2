#pragma once
// A regime study's governing cases rerun on a reference engine (`railcar regimes --verify-with
// simbody`, issue 16): the study runs on a fast engine (the compiled engine, the closed form), and
// the cases that decide it, those of smallest normalized margin, are run again on the reference,
// judged by the same criteria, and their governing criterion and verdict compared. A case whose
// verdict differs between the engines is a verdict flip: the study's verdict then depends on the
// engine (`railcar regimes` exits 3). The block's keys are the one table of
// analysis/VerificationKeys.h, shared with the sweep's verification.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/VerificationKeys.h"

namespace railcar {
struct VehicleParameters;
}

namespace railcar::studies {

struct Suite;
struct StudyResult;
struct StudyOptions;

/// One rerun case: its governing criterion (on the study's engine) on both engines, and both verdicts.
struct VerifiedRegimeCase {
  std::string regime;
  double speed_mph = 0.0;
  analysis::VerifiedMetric governing;       // key: the criterion id; value, reference, rel_diff
  std::string unit;                         // the criterion's unit
  double normalized_margin = 0.0;           // of the governing criterion, study engine
  double reference_normalized_margin = 0.0; // of the same criterion, reference engine
  std::string reference_governing;          // the reference engine's own governing criterion of the case
  bool pass = true;                         // the case's verdict (every judged criterion), study engine
  bool reference_pass = true;               // the same on the reference engine
  bool agrees() const { return pass == reference_pass; }
};

struct RegimeVerification {
  std::string engine;                       // the verifying engine
  std::vector<VerifiedRegimeCase> cases;    // ascending normalized margin on the study's engine
  double max_rel_diff = 0.0;                // over the cases' governing criteria
  std::string worst_regime, worst_criterion;
  double worst_speed_mph = 0.0;
  int verdict_flips = 0;                    // cases whose verdict differs between the engines
};

/// Reruns the `cases` judged cases of `study` of smallest normalized margin (ties: in case order,
/// regime by regime in speed order; every judged case if there are fewer) on `reference.engine`
/// (its settings, integrator and `jobs` threads), judges them with the suite's criteria and
/// compares. `study` must be the study of `suite` on `vehicle`. Throws railcar::ArgumentError
/// (argument "verify_cases") for cases < 1, railcar::Error for an unknown engine, a study that is
/// not of the suite, or a failing rerun (naming the regime file and speed).
RegimeVerification verifyStudy(const Suite& suite, const VehicleParameters& vehicle, const StudyResult& study,
                               const StudyOptions& reference, int cases);

/// results.json "verification": {"engine", "max_rel_diff", "worst_regime", "worst_speed_mph",
/// "worst_metric", "verdicts_agree", "verdict_flips", "cases": [{"regime", "speed_mph", "criterion",
/// "unit", "value", "reference", "rel_diff", "normalized_margin", "reference_normalized_margin",
/// "reference_governing_criterion", "pass", "reference_pass", "agrees"}]} (docs/regimes.md).
nlohmann::json regimeVerificationJson(const RegimeVerification& v);

}  // namespace railcar::studies
