#pragma once
// Channel-by-channel comparison of two runs of the same scenario (e.g. the
// Simbody engine against the closed-form model): `railcar compare`.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "output/TimeSeries.h"

namespace railcar::analysis {

/// Differences of one channel, b - a, over the common samples.
struct ChannelDifference {
  std::string channel;
  double max_abs_diff = 0.0;        // max |b - a|, in the channel's unit
  double rms_diff = 0.0;            // sqrt(mean((b - a)^2))
  double peak_to_peak = 0.0;        // max - min of the reference run a
  double max_abs_diff_over_pp = 0.0;  // max_abs_diff / max(p-p of a, p-p of b) (0 when both are 0)
  double rms_diff_over_pp = 0.0;
  double time_of_max_diff_s = 0.0;
};

struct Comparison {
  std::string reference;            // label of run a (e.g. "closedform")
  std::string other;                // label of run b (e.g. "simbody")
  std::vector<ChannelDifference> channels;   // ranked: largest max_abs_diff_over_pp first
};

/// Compares every channel the two series share. Both must have the same sample
/// times (to 1e-9 s); throws railcar::Error otherwise. The normalization is the larger of
/// the two runs' peak-to-peak (a switch that closes in one run only scores 1), or 1e-6 of
/// the channel's magnitude for a channel that moves in neither (e.g. roll in a symmetric
/// bounce run), so constant channels never divide by zero.
Comparison compareSeries(const TimeSeries& a, const TimeSeries& b, const std::string& label_a,
                         const std::string& label_b);

/// compare.json: {"reference": ..., "other": ..., "channels": {NAME: {"max_abs_diff": ...,
/// "rms_diff": ..., "max_abs_diff_over_pp": ..., "rms_diff_over_pp": ..., "time_of_max_diff_s": ...,
/// "peak_to_peak": ...}}, "ranking": [NAME, ...]}
nlohmann::json comparisonJson(const Comparison& c);

/// compare.csv: one row per channel, ranked, units of the differences are the channel's.
std::string comparisonCsv(const Comparison& c);

/// The ranked table printed on the terminal (the `top` largest normalized differences).
std::string formatComparisonTable(const Comparison& c, std::size_t top);

}  // namespace railcar::analysis
