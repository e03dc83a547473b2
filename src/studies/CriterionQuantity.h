#pragma once
// The quantities a service-worthiness criterion can judge (docs/regimes.md "Quantities"):
// one table, the contract of the criteria files' `quantity:` key. Each quantity is a set of
// component signals (one per wheel, truck side, spring group, ...) computed from a run's
// dense samples (RunResult::dense, with criterionChannels() recorded) and the static
// equilibrium on level track (StaticReference); a criterion evaluates each component and
// keeps the worst.
#include <map>
#include <string>
#include <vector>

#include "output/TimeSeries.h"

namespace railcar::studies {

/// How a component signal is reduced to one number (docs/regimes.md "Evaluations").
enum class Evaluation {
  Peak,            // max |x| (extrema refined between samples)
  Maximum,         // max x (refined)
  Minimum,         // min x (refined)
  PeakToPeak,      // largest max - min within any window (window_s, or the run's one excitation period)
  WindowMinimum,   // the lowest level held for a whole window of window_s (analysis/SustainedLevel.h)
  WindowMaximum,   // the highest level held for a whole window of window_s
  LongestInterval  // the longest interval in which the signal is at or below 0, s
};

/// The criteria files' keywords: peak, maximum, minimum, peak_to_peak, window_minimum,
/// window_maximum, longest_interval.
const std::vector<std::pair<std::string, Evaluation>>& evaluationKeywords();
std::string evaluationName(Evaluation e);
/// Minimum and WindowMinimum judge against a lower limit (the value must be at least the
/// limit); every other evaluation against an upper limit.
bool isLowerLimit(Evaluation e);
/// Whether the evaluation needs a window (WindowMinimum, WindowMaximum: window_s > 0 required).
bool needsWindow(Evaluation e);

struct QuantityDefinition {
  std::string name;                         // the criteria files' `quantity:` value
  std::string unit;                         // of the evaluated value (LongestInterval: s)
  std::string description;
  std::vector<Evaluation> evaluations;      // the evaluations that make sense for it
  bool needs_vertical_floor = false;        // L/V: needs `v_floor_fraction`
};

/// Every quantity, in the order docs/regimes.md lists them.
const std::vector<QuantityDefinition>& criterionQuantities();
/// The definition of `name`, or nullptr.
const QuantityDefinition* findQuantity(const std::string& name);
/// Names of all quantities ("a, b, ..." in messages).
std::vector<std::string> quantityNames();

/// The channels the quantities read: a run's RunControl::extra_dense_channels.
const std::vector<std::string>& criterionChannels();

/// The static equilibrium on level track of the same engine, vehicle and freight: the values
/// of criterionChannels() there, and the spring travel to solid TL (in). Loads must be
/// positive (a car that does not stand on all wheels cannot be judged).
struct StaticReference {
  std::map<std::string, double> values;
  double travel_to_solid_in = 0.0;
};

struct ComponentSignal {
  std::string component;                    // e.g. "front_lead_left", "rear_right", "front"
  std::vector<double> x;                    // on the dense samples' times
};

/// The component signals of `quantity` from the dense samples. `vertical_floor_fraction`:
/// the L/V floor as a fraction of the static V (quantities with needs_vertical_floor).
/// Throws railcar::Error for an unknown quantity, a missing channel, or a static load that
/// is not positive.
std::vector<ComponentSignal> quantitySignals(const std::string& quantity, const TimeSeries& dense,
                                             const StaticReference& reference, double vertical_floor_fraction);

}  // namespace railcar::studies
