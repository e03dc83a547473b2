#pragma once
// The level a signal holds for a whole window: "minimum over a moving window of stated
// length" as the wheel-unloading and L/V criteria of a service-worthiness analysis mean it
// (docs/regimes.md "Evaluations"). A dip below a limit counts only if it lasts the window:
//   sustainedMinimum = min over t of ( max of x over [t, t + W] ),
//   sustainedMaximum = max over t of ( min of x over [t, t + W] ),
// for the piecewise-linear signal through the samples (t strictly increasing, any spacing).
// E.g. a load that dips to 5% for 40 ms has a 50-ms sustained minimum above the dip (the
// window always reaches outside it); a 60-ms dip gives 5%.
//
// Computed as the smallest level v whose set {x <= v} (intervalsBelow, linear interpolation
// at the crossings) holds an interval at least W long; that length grows with v, so v is
// found by bisection to 1e-12 of the signal's range. Throws railcar::Error for a size
// mismatch, fewer than two samples, a window that is negative or not finite, or a window
// longer than the record (the message names both lengths).
#include <vector>

namespace railcar::analysis {

struct SustainedLevel {
  double value = 0.0;    // the level held for the whole window
  double start_s = 0.0;  // start of the first interval of at least the window's length at that level
  double end_s = 0.0;    // its end
};

/// min over windows of length window_s of the window's maximum (window_s = 0: the minimum).
SustainedLevel sustainedMinimum(const std::vector<double>& t, const std::vector<double>& x, double window_s);
/// max over windows of length window_s of the window's minimum (window_s = 0: the maximum).
SustainedLevel sustainedMaximum(const std::vector<double>& t, const std::vector<double>& x, double window_s);

}  // namespace railcar::analysis
