#include "analysis/VerificationKeys.h"

#include <algorithm>
#include <cmath>

namespace railcar::analysis {

const std::vector<VerificationKeyInfo>& verificationKeyTable() {
  using K = VerificationKey;
  static const std::vector<VerificationKeyInfo> t = {
      {K::Engine, "engine", "the verifying (reference) engine"},
      {K::Cases, "cases", "the rerun cases, most critical first"},
      {K::MaxRelDiff, "max_rel_diff", "the largest rel_diff over the rerun cases"},
      {K::WorstSpeedMph, "worst_speed_mph", "the speed of the largest rel_diff"},
      {K::WorstMetric, "worst_metric", "the metric or criterion of the largest rel_diff"},
      {K::SpeedMph, "speed_mph", "the case's speed"},
      {K::Metrics, "metrics", "a sweep case's headline metrics"},
      {K::Value, "value", "the study engine's value"},
      {K::Reference, "reference", "the reference engine's value"},
      {K::RelDiff, "rel_diff", "|value - reference| / max(|reference|, 1e-12)"},
      {K::Branch, "branch", "a branch sweep's case (SweepDirection up, down, both): up or down"},
      {K::Regime, "regime", "a regime case: the regime's name"},
      {K::Criterion, "criterion", "a regime case: its governing criterion on the study engine"},
      {K::Unit, "unit", "the criterion's unit"},
      {K::NormalizedMargin, "normalized_margin", "the criterion's margin / limit on the study engine"},
      {K::ReferenceNormalizedMargin, "reference_normalized_margin", "the same criterion's on the reference engine"},
      {K::ReferenceGoverning, "reference_governing_criterion", "the case's governing criterion on the reference engine"},
      {K::Pass, "pass", "the case's verdict on the study engine"},
      {K::ReferencePass, "reference_pass", "the case's verdict on the reference engine"},
      {K::Agrees, "agrees", "pass == reference_pass"},
      {K::VerdictsAgree, "verdicts_agree", "every rerun case's verdict agrees"},
      {K::VerdictFlips, "verdict_flips", "the number of rerun cases whose verdict differs"},
      {K::WorstRegime, "worst_regime", "the regime of the largest rel_diff"},
  };
  return t;
}

const char* verificationKeyName(VerificationKey key) {
  return verificationKeyTable()[static_cast<std::size_t>(key)].name;
}

double relativeDifference(double value, double reference) {
  return std::fabs(value - reference) / std::max(std::fabs(reference), 1e-12);
}

VerifiedMetric verifiedMetric(const std::string& key, double value, double reference) {
  return VerifiedMetric{key, value, reference, relativeDifference(value, reference)};
}

nlohmann::json verifiedMetricJson(const VerifiedMetric& m) {
  using K = VerificationKey;
  return {{verificationKeyName(K::Value), m.value},
          {verificationKeyName(K::Reference), m.reference},
          {verificationKeyName(K::RelDiff), m.rel_diff}};
}

}  // namespace railcar::analysis
