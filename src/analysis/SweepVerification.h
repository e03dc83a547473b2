#pragma once
// A sweep's worst cases rerun on a reference engine (issue 16 section 3: `railcar sweep
// --verify-with simbody`): a study runs on a fast engine (the exact compiled engine,
// docs/compiled.md), and the cases that decide it, the speeds with the largest critical metric
// (max_roll_pp_deg on the rocking track, max_centerplate_lb on the bounce case, the settled
// amplitude in steady-state mode), are run again on the reference and their headline metrics
// compared. The block's keys are the one table of analysis/VerificationKeys.h.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/Sweep.h"
#include "analysis/VerificationKeys.h"

namespace railcar::analysis {

struct VerifiedCase {
  double speed_mph = 0.0;
  std::string branch;           // "up" or "down" for a --direction sweep; "" for independent runs
  std::vector<VerifiedMetric> metrics;
};

struct SweepVerification {
  std::string engine;           // the verifying engine
  std::vector<VerifiedCase> cases;   // in descending order of the critical metric
  double max_rel_diff = 0.0;
  double worst_speed_mph = 0.0;
  std::string worst_metric;
};

/// Reruns the `cases` runs of `sweep` with the largest critical metric (sweep.critical_metric)
/// on `options.engine` (the other options as the sweep's; `options.jobs` threads) and compares the
/// headline metrics. An independent sweep's case is rerun from the static equilibrium; a
/// --direction sweep's (`cases` runs of largest critical metric over both branches) from the state
/// the sweep's own run started from (the previous speed's final state on the sweep's engine,
/// SweepResult::up_start / down_start), ending on whole cycles as in the branch: a check of that
/// run, not of the branch's history. Throws railcar::ArgumentError for cases < 1, railcar::Error
/// if a rerun fails (e.g. a start state of another size than the reference engine's).
SweepVerification verifySweep(const VehicleParameters& vehicle, const Scenario& scenario, const SweepResult& sweep,
                              const SweepOptions& options, int cases);

/// {"engine", "max_rel_diff", "worst_speed_mph", "worst_metric",
///  "cases": [{"speed_mph", ["branch",] "metrics": {KEY: {"value", "reference", "rel_diff"}}}]}
nlohmann::json verificationJson(const SweepVerification& v);
/// The table printed on the terminal.
std::string formatVerificationTable(const SweepVerification& v, const std::string& sweep_engine);

}  // namespace railcar::analysis
