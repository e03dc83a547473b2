#pragma once
// A sweep's worst cases rerun on a reference engine (issue 16 section 3: `railcar sweep
// --verify-with simbody`): a study runs on a fast engine (the exact compiled engine,
// docs/compiled.md), and the cases that decide it, the speeds with the largest critical metric
// (max_roll_pp_deg on the rocking track, max_centerplate_lb on the bounce case), are run again on
// the reference and their headline metrics compared.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/Sweep.h"

namespace railcar::analysis {

/// One headline metric of one rerun case.
struct VerifiedMetric {
  std::string key;              // a SweepRow key, e.g. "max_roll_pp_deg"
  double value = 0.0;           // the sweep's engine
  double reference = 0.0;       // the verifying engine
  double rel_diff = 0.0;        // |value - reference| / max(|reference|, 1e-12)
};

struct VerifiedCase {
  double speed_mph = 0.0;
  std::vector<VerifiedMetric> metrics;
};

struct SweepVerification {
  std::string engine;           // the verifying engine
  std::vector<VerifiedCase> cases;   // in descending order of the critical metric
  double max_rel_diff = 0.0;
  double worst_speed_mph = 0.0;
  std::string worst_metric;
};

/// Reruns the `cases` speeds of `sweep` with the largest critical metric (sweep.critical_metric)
/// on `options.engine` (the other options as the sweep's) and compares the headline metrics.
/// Independent sweeps only (a branch's runs depend on the previous speed's state); throws
/// railcar::Error otherwise or for cases < 1.
SweepVerification verifySweep(const VehicleParameters& vehicle, const Scenario& scenario, const SweepResult& sweep,
                              const SweepOptions& options, int cases);

/// {"engine", "max_rel_diff", "worst_speed_mph", "worst_metric",
///  "cases": [{"speed_mph", "metrics": {KEY: {"value", "reference", "rel_diff"}}}]}
nlohmann::json verificationJson(const SweepVerification& v);
/// The table printed on the terminal.
std::string formatVerificationTable(const SweepVerification& v, const std::string& sweep_engine);

}  // namespace railcar::analysis
