#pragma once
// The one table of the run summary's keys (summary.json, docs/outputs.md): a contract between
// the writer (computeSummary, output/Summary.h; summarizeRun) and its readers (the sweep's rows,
// analysis/Sweep.cpp; the studies; Python). Readers name a key by its enumerator, so a misspelt
// key does not compile; the writer's keys are checked against the table as the summary is built
// (checkSummaryKeys: a key missing from the table, or a table key not written, throws at once,
// naming it). The test SummaryKeys.DocumentedInOutputsMd checks that docs/outputs.md names each.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace railcar {

enum class SummaryKey {
  MaxRollPpDeg,
  TimeOfMaxRollS,
  MaxRollConsecutivePpDeg,
  MaxCenterplateFrontLb,
  MaxCenterplateRearLb,
  MaxWheelsFrontLeftLb,
  MaxWheelLoadLb,
  MaxBolsterFrontLateralLb,
  CenterplateFrontResponseCycles,
  CenterplateFrontResponseCyclesUnfiltered,
  CenterplateRearResponseCycles,
  CenterplateRearResponseCyclesUnfiltered,
  FirstCenterplateFrontSeparationS,
  FirstCenterplateRearSeparationS,
  FirstCenterplateSeparationS,
  FirstWheelLiftS,
  WheelLiftDurationsS,
  WheelLiftIntervalsS,
  WheelLiftIntervalsUnfilteredS,
  SpringBottomingEvents,
  SpringBottomingEventsUnfiltered,
  IntervalBetweenBottomingsS,
  FreightLateralPpG,
  TimeOfMaxFreightLateralPpS,
  FreightLateralConsecutivePpG,
  FreightVerticalPpG,
  TimeOfMaxFreightVerticalPpS,
  FreightVerticalConsecutivePpG,
  FreightLongitudinalPpG,
  TimeOfMaxFreightLongitudinalPpS,
  FreightLongitudinalConsecutivePpG,
  CarbodyCgLateralPpG,
  TimeOfMaxCarbodyCgLateralPpS,
  CarbodyCgLateralConsecutivePpG,
  CarbodyCgVerticalPpG,
  TimeOfMaxCarbodyCgVerticalPpS,
  CarbodyCgVerticalConsecutivePpG,
  SteadyState
};

struct SummaryKeyInfo {
  SummaryKey key;
  const char* name;      // the JSON key
  const char* unit;      // "1" for a count, "" for a structure
  const char* meaning;   // one line; the definition in full is docs/outputs.md and the summary's "definitions"
};

/// Every key, in the enum's order.
const std::vector<SummaryKeyInfo>& summaryKeyTable();
/// The JSON key of `key`.
const char* summaryKeyName(SummaryKey key);

/// summary[key] as a number, `if_null` where the run did not see the event (null). Throws
/// railcar::Error "summary: missing key NAME" if the summary has no such key.
double summaryNumber(const nlohmann::json& summary, SummaryKey key, double if_null = 0.0);
/// summary[key]; throws railcar::Error as summaryNumber().
const nlohmann::json& summaryValue(const nlohmann::json& summary, SummaryKey key);

/// Throws railcar::Error naming the key if `summary` (computeSummary's, or summarizeRun's) holds a
/// top-level key the table lacks, or lacks one of the table's (steady_state only if
/// `steady_state`); "definitions" and "run" are the documents' own.
void checkSummaryKeys(const nlohmann::json& summary, bool steady_state = false);

}  // namespace railcar
