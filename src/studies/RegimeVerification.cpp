#include "studies/RegimeVerification.h"

#include <algorithm>
#include <tuple>

#include "core/Error.h"
#include "core/NumberText.h"
#include "studies/RegimeStudy.h"
#include "validation/Parallel.h"

namespace railcar::studies {

namespace {

/// A judged case of the study: (normalized margin, regime, speed index).
struct Pick {
  double margin = 0.0;
  std::size_t regime = 0, index = 0;
};

/// The position of criterion `id` in the regime's list (the order of CaseResult::criteria).
std::size_t criterionIndex(const Regime& g, const std::string& id) {
  return static_cast<std::size_t>(std::find(g.criteria.begin(), g.criteria.end(), id) - g.criteria.begin());
}

}  // namespace

RegimeVerification verifyStudy(const Suite& suite, const VehicleParameters& vehicle, const StudyResult& study,
                               const StudyOptions& reference, int cases) {
  if (cases < 1) throw ArgumentError("verify_cases", "must be >= 1, got " + std::to_string(cases));
  // the reference's plan: the same cases (regime by regime in speed order); an unknown engine fails here
  const StudyPlan plan = planStudy(suite, vehicle, reference);
  const std::vector<RegimeResult>& ref_regimes = plan.result.regimes;
  bool same = ref_regimes.size() == study.regimes.size();
  for (std::size_t gi = 0; same && gi < ref_regimes.size(); ++gi) {
    same = ref_regimes[gi].name == study.regimes[gi].name && ref_regimes[gi].cases.size() == study.regimes[gi].cases.size();
    for (std::size_t k = 0; same && k < ref_regimes[gi].cases.size(); ++k)
      same = ref_regimes[gi].cases[k].speed_mph == study.regimes[gi].cases[k].speed_mph;
  }
  if (!same) throw Error("verification: the study is not of suite '" + suite.name + "' (" + suite.source_file + ")");

  std::vector<Pick> picks;
  std::vector<std::size_t> first_case(study.regimes.size(), 0);   // plan index of each regime's first case
  for (std::size_t gi = 0, offset = 0; gi < study.regimes.size(); offset += study.regimes[gi].cases.size(), ++gi) {
    first_case[gi] = offset;
    for (std::size_t k = 0; k < study.regimes[gi].cases.size(); ++k)
      if (!study.regimes[gi].cases[k].governing.empty())
        picks.push_back({study.regimes[gi].cases[k].normalized_margin, gi, k});
  }
  std::stable_sort(picks.begin(), picks.end(), [](const Pick& a, const Pick& b) {
    return std::tie(a.margin, a.regime, a.index) < std::tie(b.margin, b.regime, b.index);
  });
  picks.resize(std::min<std::size_t>(picks.size(), static_cast<std::size_t>(cases)));

  std::vector<CaseResult> rerun(picks.size());
  validation::parallelFor(picks.size(), reference.jobs, [&](std::size_t k) {
    rerun[k] = runStudyCase(plan, first_case[picks[k].regime] + picks[k].index, suite, vehicle, reference,
                            /*keep_history=*/false).result;
  });

  RegimeVerification v;
  v.engine = plan.result.engine;
  for (std::size_t k = 0; k < picks.size(); ++k) {
    const Regime& g = suite.regimes[picks[k].regime];
    const CaseResult& mine = study.regimes[picks[k].regime].cases[picks[k].index];
    const std::size_t ci = criterionIndex(g, mine.governing);
    const CriterionResult& a = mine.criteria.at(ci);
    const CriterionResult& b = rerun[k].criteria.at(ci);
    VerifiedRegimeCase c;
    c.regime = g.name;
    c.speed_mph = mine.speed_mph;
    c.governing = analysis::verifiedMetric(mine.governing, a.value, b.value);
    c.unit = a.unit;
    c.normalized_margin = a.normalized_margin;
    c.reference_normalized_margin = b.normalized_margin;
    c.reference_governing = rerun[k].governing;
    c.pass = mine.pass;
    c.reference_pass = rerun[k].pass;
    if (!c.agrees()) ++v.verdict_flips;
    if (v.worst_criterion.empty() || c.governing.rel_diff > v.max_rel_diff) {
      v.max_rel_diff = c.governing.rel_diff;
      v.worst_regime = c.regime;
      v.worst_speed_mph = c.speed_mph;
      v.worst_criterion = c.governing.key;
    }
    v.cases.push_back(std::move(c));
  }
  return v;
}

nlohmann::json regimeVerificationJson(const RegimeVerification& v) {
  using analysis::VerificationKey;
  using K = VerificationKey;
  auto key = analysis::verificationKeyName;
  nlohmann::json cases = nlohmann::json::array();
  for (const VerifiedRegimeCase& c : v.cases) {
    nlohmann::json jc = {{key(K::Regime), c.regime}, {key(K::SpeedMph), c.speed_mph},
                         {key(K::Criterion), c.governing.key}, {key(K::Unit), c.unit}};
    jc.update(analysis::verifiedMetricJson(c.governing));
    jc[key(K::NormalizedMargin)] = c.normalized_margin;
    jc[key(K::ReferenceNormalizedMargin)] = c.reference_normalized_margin;
    jc[key(K::ReferenceGoverning)] = c.reference_governing.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.reference_governing);
    jc[key(K::Pass)] = c.pass;
    jc[key(K::ReferencePass)] = c.reference_pass;
    jc[key(K::Agrees)] = c.agrees();
    cases.push_back(jc);
  }
  const bool any = !v.cases.empty();
  return {{key(K::Engine), v.engine},
          {key(K::MaxRelDiff), v.max_rel_diff},
          {key(K::WorstRegime), any ? nlohmann::json(v.worst_regime) : nlohmann::json(nullptr)},
          {key(K::WorstSpeedMph), any ? nlohmann::json(v.worst_speed_mph) : nlohmann::json(nullptr)},
          {key(K::WorstMetric), any ? nlohmann::json(v.worst_criterion) : nlohmann::json(nullptr)},
          {key(K::VerdictsAgree), v.verdict_flips == 0},
          {key(K::VerdictFlips), v.verdict_flips},
          {key(K::Cases), cases}};
}

}  // namespace railcar::studies
