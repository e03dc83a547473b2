#pragma once
// One service-worthiness criterion (docs/regimes.md "Criteria"): a quantity of
// CriterionQuantity.h, how it is evaluated, its limit and where the limit comes from; and its
// evaluation on one run. Read from a criteria file (studies/SuiteFiles.h).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "studies/CriterionQuantity.h"

namespace railcar::studies {

struct Criterion {
  std::string id;                           // key in the criteria file, e.g. wheel_unloading
  std::string quantity;                     // a criterionQuantities() name
  Evaluation evaluation = Evaluation::Peak;
  double window_s = 0.0;                    // window_minimum/maximum (required); peak_to_peak (0: the run's period)
  std::optional<double> limit;              // empty: reported, not judged ("limit: none")
  double v_floor_fraction = 0.0;            // L/V quantities: floor of V as a fraction of the static V
  std::string source;                       // citation of the limit
  std::string description;
};

/// The evaluation of a criterion on one run.
struct CriterionResult {
  std::string id;
  double value = 0.0;                       // worst over the components, in `unit`
  std::string unit;
  std::string component;                    // the component that gave it
  double time_s = 0.0;                      // when (peak time, or start of the window / interval)
  std::optional<double> limit;
  bool lower_limit = false;                 // the value must be at least the limit
  double margin = 0.0;                      // limit - value (upper) or value - limit (lower), in `unit`; 0 if no limit
  /// margin / |limit| (margin itself for a zero limit): how criteria of different units are
  /// ranked for the governing one; 0 if no limit
  double normalized_margin = 0.0;
  bool judged = false;                      // has a limit
  bool pass = true;                         // margin >= 0 (true when not judged)
};

/// Evaluates `criterion` on a run's dense samples. `pp_window_s`: the run's peak-to-peak window
/// (one excitation period, or 1 s; RunResult::summary_options) for peak_to_peak without a
/// window. Throws railcar::Error naming the criterion on a failure of the evaluation (e.g. a
/// window longer than the run).
CriterionResult evaluateCriterion(const Criterion& criterion, const TimeSeries& dense,
                                  const StaticReference& reference, double pp_window_s);

/// {"id", "quantity", "evaluation", "value", "unit", "component", "time_s", "limit" (null when
/// not judged), "limit_type" ("upper" | "lower"), "margin", "pass" (null when not judged)}.
nlohmann::json criterionResultJson(const CriterionResult& r, const Criterion& c);

}  // namespace railcar::studies
